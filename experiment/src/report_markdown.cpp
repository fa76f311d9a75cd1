// report.md: the paper's result tables (Wu et al. 2026) for one experiment, with the truth and the
// accuracy bound beside them.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "granary/core/number_text.hpp"
#include "granary/core/pose.hpp"
#include "granary/experiment/report.hpp"
#include "granary/experiment/rig_errors.hpp"
#include "granary/experiment/top_view.hpp"

namespace granary::experiment {
namespace {

std::string num(double v, int precision) { return core::fixed_text(v, precision); }

std::string sci(double v) {
  if (!std::isfinite(v)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

std::string triple(const Eigen::Vector3d& v, int precision) {
  return num(v.x(), precision) + " / " + num(v.y(), precision) + " / " + num(v.z(), precision);
}

std::string capitalised(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

const ResultRow* find_row(const ExperimentOutcome& o, const std::string& source, registration::Method m) {
  for (const auto& r : o.rows) {
    if (r.registration.source == source && r.registration.method == m) return &r;
  }
  return nullptr;
}

// A methods x pairs table: `cells` headers per pair, and per method and pair the cells of its row
// (" a | b |"), blank cells where the method has no result for the pair.
template <class Cells>
void method_table(std::ostringstream& out, const ExperimentOutcome& o, const std::vector<std::string>& headers,
                  Cells&& cells) {
  out << "| Method |";
  for (const auto& p : o.pairs) {
    for (std::size_t h = 0; h < headers.size(); ++h) {
      out << " " << (h == 0 ? p.pair_kind + " (" + p.source + " -> " + p.target + "): " : "") << headers[h] << " |";
    }
  }
  out << "\n|---|";
  for (std::size_t i = 0; i < o.pairs.size() * headers.size(); ++i) out << "---|";
  out << "\n";
  for (auto method : o.config.pipeline.methods) {
    out << "| " << registration::display_name(method) << " |";
    for (const auto& p : o.pairs) {
      const ResultRow* r = find_row(o, p.source, method);
      if (r != nullptr)
        out << cells(*r);
      else
        for (std::size_t h = 0; h < headers.size(); ++h) out << " |";
    }
    out << "\n";
  }
}

void plane_table(std::ostringstream& out, const ExperimentOutcome& o, bool truth) {
  out << "| Registration pair | Plane | Normal-Angle Error (°) | Average Point-to-Plane Distance (m) |";
  if (truth) out << " Source fit vs truth (° / m) | Target fit vs truth (° / m) |";
  out << "\n|---|---|---|---|" << (truth ? "---|---|" : "") << "\n";
  int index = 0;
  bool any = false;
  for (const auto& p : o.pairs) {
    for (const auto& plane : truth ? p.planes_truth : p.planes_ransac) {
      any = true;
      out << "| " << p.pair_kind << ": " << p.source << " -> " << p.target << " | Plane " << ++index << " ("
          << capitalised(plane.label) << ") | " << num(core::rad_to_deg(plane.normal_angle_rad), 5) << " | "
          << num(plane.source_to_target_distance_m, 4) << " |";
      if (truth) {
        out << " " << num(core::rad_to_deg(plane.source_truth_angle_rad), 4) << " / "
            << num(plane.source_truth_offset_m, 4) << " | " << num(core::rad_to_deg(plane.target_truth_angle_rad), 4)
            << " / " << num(plane.target_truth_offset_m, 4) << " |";
      }
      out << "\n";
    }
  }
  if (!any) out << "| (none) | no plane seen by both sensors | | |" << (truth ? " | |" : "") << "\n";
}

// The title, the run's seed, reference and files, and its warnings.
void title_section(std::ostringstream& out, const ExperimentOutcome& o) {
  const std::string primary = registration::display_name(o.config.primary_method);
  out << "# granary report: experiment `" << o.config.name << "`\n\n"
      << "Seed " << o.config.seed << ", reference `" << o.star.reference.sensor << "` (" << o.star.reference.reason
      << "), primary method " << primary << ", experiment file `" << o.config.source
      << "`. Every number is also in `report.json` "
      << "(schema and definitions: docs/report.md, docs/metrics.md).\n\n";

  if (!o.warnings.empty()) {
    out << "## Warnings\n\n";
    for (const auto& w : o.warnings) out << "- " << w << "\n";
    out << "\n";
  }
}

// Table 1 of the paper: methods x pair kind.
void point_to_plane_section(std::ostringstream& out, const ExperimentOutcome& o) {
  out << "## Point-to-plane error and time (the paper's first table)\n\n";
  out << "One-way (the paper's): mean distance of the source's points to the local plane (k = "
      << o.config.point_to_plane.k
      << ") of the target; symmetric: the average of that and target-on-source (docs/metrics.md). Points "
         "farther than "
      << num(o.config.point_to_plane.max_neighbor_distance_m, 2)
      << " m from the other cloud are not scored. A `*` marks a result not flagged converged.\n\n";
  method_table(out, o, {"One-way (m, the paper's)", "Symmetric (m)", "Time (ms)"}, [](const ResultRow& r) {
    return " " + num(r.point_to_plane.source_to_target.mean_m, 4) + (r.registration.result.converged ? "" : "*") +
           " | " + num(r.point_to_plane.symmetric.mean_m, 4) + " | " + num(r.registration.result.time_ms, 3) + " |";
  });
  out << "\nThe metric's floor: the same points and settings scored with the source moved by the truth "
         "(one-way / symmetric, m):";
  for (const auto& p : o.pairs) {
    for (const auto& r : o.rows) {
      if (r.registration.source != p.source || r.registration.method != o.config.pipeline.methods.front()) continue;
      out << " " << p.pair_kind << " " << num(r.truth_point_to_plane.source_to_target.mean_m, 4) << " / "
          << num(r.truth_point_to_plane.symmetric.mean_m, 4) << ";";
    }
  }
  out << " each method's excess over it (m):\n\n";
  method_table(out, o, {"one-way excess", "symmetric excess"}, [](const ResultRow& r) {
    return " " + num(r.point_to_plane.source_to_target.mean_m - r.truth_point_to_plane.source_to_target.mean_m, 4) +
           " | " + num(r.point_to_plane.symmetric.mean_m - r.truth_point_to_plane.symmetric.mean_m, 4) + " |";
  });
  out << "\nThe distribution of the symmetric distances (median / RMSE, m):\n\n";
  method_table(out, o, {"median", "RMSE", "scored points"}, [](const ResultRow& r) {
    return " " + num(r.point_to_plane.symmetric.median_m, 4) + " | " + num(r.point_to_plane.symmetric.rmse_m, 4) +
           " | " + std::to_string(r.point_to_plane.symmetric.scored_points) + " |";
  });
}

// Table 2 of the paper: planes x pair.
void planar_consistency_section(std::ostringstream& out, const ExperimentOutcome& o) {
  const std::string primary = registration::display_name(o.config.primary_method);
  out << "\n## Cross-LiDAR planar consistency (the paper's second table)\n\n"
      << "Planes seen by both sensors, each fitted by RANSAC in each sensor's cloud after " << primary
      << " registration (both in the target's frame). Planes picked by the simulation's truth plane ids, "
      << "one per class; each fit is also scored against the true plane:\n\n";
  plane_table(out, o, true);
  out << "\nThe same, truth-free: planes extracted from the target by RANSAC (largest first), the source's "
         "points on each surface fitted again:\n\n";
  plane_table(out, o, false);
}

// Each result's pose error against truth.
void truth_section(std::ostringstream& out, const ExperimentOutcome& o) {
  out << "\n## Pose error against truth\n\n"
      << "E = T_gt^-1 * T_est of T_target_source, in the source's frame (docs/conventions.md).\n\n"
      << "Success: rotation error at most " << num(core::rad_to_deg(o.config.success.max_rotation_rad), 2)
      << " deg and translation error at most " << num(o.config.success.max_translation_m, 3)
      << " m. Converged: the truth-free verdict (docs/metrics.md#convergence-verdict).\n\n"
      << "| Pair | Method | Success | Converged | Rotation (deg) | Roll / pitch / yaw (deg) | Translation (m) | x / y "
         "/ z (m) | "
         "Initial rotation (deg) | Initial translation (m) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : o.rows) {
    out << "| " << r.pair_kind << ": " << r.registration.source << " -> " << r.registration.target << " | "
        << registration::display_name(r.registration.method) << " | " << (r.success ? "yes" : "no") << " | "
        << (r.registration.result.converged
                ? "yes"
                : registration::to_string(r.registration.result.verdict) + " (" + r.registration.result.status + ")")
        << " | " << num(r.error.rotation_deg(), 4) << " | " << triple(r.error.rpy_deg(), 4) << " | "
        << num(r.error.translation_m, 4) << " | " << triple(r.error.xyz_m, 4) << " | "
        << num(r.initial_error.rotation_deg(), 3) << " | " << num(r.initial_error.translation_m, 4) << " |\n";
  }
}

// Every method started at the truth: how far it walks is its objective's bias, not its start.
void fixed_point_section(std::ostringstream& out, const ExperimentOutcome& o) {
  if (!o.evaluation.fixed_point) return;
  out << "\n## Fixed-point test\n\n"
      << "Every method started exactly at the truth of its pair, on the same clouds: where it stops is its "
         "drift (docs/registration.md#the-fixed-point-test).\n\n"
      << "| Pair | Method | Rotation (deg) | Roll / pitch / yaw (deg) | Translation (m) | x / y / z (m) |\n"
      << "|---|---|---|---|---|---|\n";
  for (const auto& r : o.rows) {
    if (!r.fixed_point) continue;
    const metrics::PoseError& d = r.fixed_point->drift;
    out << "| " << r.pair_kind << ": " << r.registration.source << " -> " << r.registration.target << " | "
        << registration::display_name(r.registration.method) << " | " << num(d.rotation_deg(), 4) << " | "
        << triple(d.rpy_deg(), 4) << " | " << num(d.translation_m, 4) << " | " << triple(d.xyz_m, 4) << " |\n";
  }
}

// The Cramér-Rao bound of each pair.
void bound_section(std::ostringstream& out, const ExperimentOutcome& o) {
  out << "\n## Accuracy bound (Cramér-Rao, point-to-plane)\n\n"
      << "The smallest per-axis standard deviation any unbiased estimator of T_target_source can reach from the "
         "source's returns on known planes among the points the pair's crop kept, with the sensor's range noise "
         "(docs/metrics.md#accuracy-bound).\n\n"
      << "| Pair | Samples | σ roll / pitch / yaw (deg) | σ x / y / z (m) | Weak directions |\n|---|---|---|---|---|\n";
  for (const auto& p : o.pairs) {
    std::string weak;
    for (const auto& w : p.bound.weak_directions) weak += (weak.empty() ? "" : "; ") + w.message;
    if (weak.empty()) weak = "none";
    out << "| " << p.pair_kind << ": " << p.source << " -> " << p.target << " | " << p.bound.samples << " | ";
    if (p.bound.valid) {
      out << triple(p.bound.rotation_std_rad * (180.0 / core::kPi), 5) << " | " << triple(p.bound.translation_std_m, 5);
    } else {
      out << "n/a (" << p.bound.reason << ") | n/a";
    }
    out << " | " << weak << " |\n";
  }
}

// Each method's error over its pair's bound.
void bound_ratio_section(std::ostringstream& out, const ExperimentOutcome& o) {
  out << "\nEach method's error over the bound (|error| / ‖σ‖ for the whole rotation and translation):\n\n"
      << "| Method |";
  for (const auto& p : o.pairs) out << " " << p.pair_kind << " rotation | translation |";
  out << "\n|---|";
  for (std::size_t i = 0; i < o.pairs.size(); ++i) out << "---|---|";
  out << "\n";
  for (auto method : o.config.pipeline.methods) {
    out << "| " << registration::display_name(method) << " |";
    for (const auto& p : o.pairs) {
      const ResultRow* r = find_row(o, p.source, method);
      if (r == nullptr || !p.bound.valid) {
        out << " n/a | n/a |";
        continue;
      }
      out << " " << sci(r->error.rotation_rad / p.bound.rotation_std_rad.norm()) << " | "
          << sci(r->error.translation_m / p.bound.translation_std_m.norm()) << " |";
    }
    out << "\n";
  }
}

// Truth-free map quality of the merged cloud.
void map_quality_section(std::ostringstream& out, const ExperimentOutcome& o) {
  out << "\n## Map quality of the merged cloud (truth-free)\n\n"
      << "Mean Map Entropy and Mean Plane Variance (Razlaw et al. 2015) of the reference plus every source under "
         "each set of extrinsics, after a "
      << num(o.config.map_quality.voxel_leaf_m, 2) << " m voxel grid, radius " << num(o.config.map_quality.radius_m, 2)
      << " m; lower is crisper.\n\n"
      << "| Extrinsics | Mean Map Entropy | Mean Plane Variance (m²) | Map points | Scored points "
         "|\n|---|---|---|---|---|\n";
  for (const auto& m : o.maps) {
    out << "| " << m.extrinsics << " | " << num(m.quality.mean_map_entropy, 4) << " | "
        << sci(m.quality.mean_plane_variance_m2) << " | " << m.quality.map_points << " | " << m.quality.scored_points
        << " |\n";
  }
}

// The two top views, with each sensor's colour.
void top_views_section(std::ostringstream& out, const ExperimentOutcome& o) {
  const std::string primary = registration::display_name(o.config.primary_method);
  out << "\n## Top views\n\nThe merged clouds from above (reference frame, points below "
      << "3 m), one colour per sensor:";
  for (std::size_t i = 0; i < o.sensors.size(); ++i) {
    const auto c = sensor_colour_name(static_cast<int>(i));
    out << (i == 0 ? " " : ", ") << "`" << o.sensors[i].mount.name << "` " << c;
  }
  out << ".\n\n| Before (initial extrinsics) | After (" << primary << ") |\n|---|---|\n"
      << "| ![before](top_view_before.png) | ![after](top_view_after.png) |\n";
}

// Every sensor against truth in the reference's frame, composed along the tree: the errors a
// chain of registrations adds up to (the truth table has each pair's own).
void rig_section(std::ostringstream& out, const ExperimentOutcome& o) {
  const std::string& reference = o.star.reference.sensor;
  out << "\n## The rig against truth, in the reference's frame\n\n"
      << "The error of each estimated T_" << reference
      << "_sensor, composed along the tree over the registrations counted (report.json's rig_errors has every "
         "frame).\n\n"
      << "| Method | Sensor | Registrations | Success | Rotation (deg) | Translation (m) |\n"
      << "|---|---|---|---|---|---|\n";
  for (const auto& e : rig_errors(o)) {
    if (e.frame != reference) continue;
    std::string name = e.method;
    for (auto m : o.config.pipeline.methods) {
      if (registration::to_string(m) == e.method) name = registration::display_name(m);
    }
    out << "| " << name << " | " << e.sensor << " | " << e.pairs << " | " << (e.success ? "yes" : "no") << " | "
        << num(e.error.rotation_deg(), 4) << " | " << num(e.error.translation_m, 4) << " |\n";
  }
}

}  // namespace

std::string report_markdown(const ExperimentOutcome& o) {
  std::ostringstream out;
  title_section(out, o);
  point_to_plane_section(out, o);
  planar_consistency_section(out, o);
  truth_section(out, o);
  rig_section(out, o);
  fixed_point_section(out, o);
  bound_section(out, o);
  bound_ratio_section(out, o);
  map_quality_section(out, o);
  top_views_section(out, o);
  return out.str();
}

}  // namespace granary::experiment
