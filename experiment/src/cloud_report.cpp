#include "granary/experiment/cloud_report.hpp"
#include <cmath>
#include <sstream>

#include "granary/core/number_text.hpp"
#include "granary/core/pose.hpp"
#include "granary/experiment/report.hpp"
#include "granary/metrics/cloud_evaluation.hpp"
#include "report_text.hpp"

namespace granary::experiment {
namespace {

using detail::number_or_null;

std::string num(double v, int precision) { return core::fixed_text(v, precision); }

}  // namespace

nlohmann::json cloud_evaluation_json(const metrics::CloudEvaluation& e,
                                     const metrics::CloudEvaluationSettings& settings) {
  nlohmann::json j;
  j["reference"] = e.reference;
  j["truth_given"] = e.map_truth.has_value();
  j["results"] = nlohmann::json::array();
  j["planar_consistency"] = nlohmann::json::array();
  for (const auto& s : e.sensors) {
    nlohmann::json r = {{"sensor", s.sensor},
                        {"target", s.target},
                        {"method", "given"},
                        {"source_points", s.point_to_plane.source_to_target.source_points},
                        {"T_target_source_est", pose_json(s.T_target_source_est)}};
    detail::put_point_to_plane(r, s.point_to_plane);
    if (s.error) {
      const Eigen::Vector3d rpy = s.error->rpy_deg();
      r["rotation_error_deg"] = number_or_null(s.error->rotation_deg());
      r["translation_error_m"] = number_or_null(s.error->translation_m);
      r["rotation_error_rpy_deg"] = {rpy.x(), rpy.y(), rpy.z()};
      r["translation_error_xyz_m"] = {s.error->xyz_m.x(), s.error->xyz_m.y(), s.error->xyz_m.z()};
      r["T_target_source_gt"] = pose_json(*s.T_target_source_gt);
    }
    j["results"].push_back(r);
    j["planar_consistency"].push_back(
        {{"sensor", s.sensor}, {"target", s.target}, {"frame", s.target}, {"ransac_planes", planes_json(s.planes)}});
  }
  j["map_quality"] = map_quality_settings_json(settings.map_quality);
  j["map_quality"]["maps"] = nlohmann::json::array();
  nlohmann::json est = map_quality_json(e.map_estimated);
  est["extrinsics"] = "given";
  j["map_quality"]["maps"].push_back(est);
  if (e.map_truth) {
    nlohmann::json t = map_quality_json(*e.map_truth);
    t["extrinsics"] = "truth";
    j["map_quality"]["maps"].push_back(t);
  }
  return j;
}

std::string cloud_evaluation_markdown(const metrics::CloudEvaluation& e, const std::string& extrinsics_file,
                                      const std::string& title) {
  std::ostringstream out;
  out << "# " << title << "\n\nExtrinsics `" << extrinsics_file << "`, reference `" << e.reference
      << "`. Definitions: docs/metrics.md.\n\n## Point-to-plane error\n\n"
      << "| Pair | Mean (m) | Median (m) | RMSE (m) | Scored points |";
  const bool truth = e.map_truth.has_value();
  if (truth) out << " Rotation (deg) | Translation (m) |";
  out << "\n|---|---|---|---|---|" << (truth ? "---|---|" : "") << "\n";
  for (const auto& s : e.sensors) {
    out << "| " << s.sensor << " -> " << s.target << " | " << num(s.point_to_plane.symmetric.mean_m, 4) << " | "
        << num(s.point_to_plane.symmetric.median_m, 4) << " | " << num(s.point_to_plane.symmetric.rmse_m, 4) << " | "
        << s.point_to_plane.symmetric.scored_points << " |";
    if (truth && s.error)
      out << " " << num(s.error->rotation_deg(), 4) << " | " << num(s.error->translation_m, 4) << " |";
    out << "\n";
  }
  out << "\n## Cross-LiDAR planar consistency (RANSAC planes)\n\n"
      << "| Registration pair | Plane | Normal-Angle Error (°) | Average Point-to-Plane Distance (m) "
         "|\n|---|---|---|---|\n";
  int index = 0;
  for (const auto& s : e.sensors) {
    if (s.planes.empty()) out << "| " << s.sensor << " -> " << s.target << " | no plane seen by both | | |\n";
    for (const auto& p : s.planes) {
      std::string label = p.label;
      if (!label.empty()) label[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(label[0])));
      out << "| " << s.sensor << " -> " << s.target << " | Plane " << ++index << " (" << label << ") | "
          << num(core::rad_to_deg(p.normal_angle_rad), 5) << " | " << num(p.source_to_target_distance_m, 4) << " |\n";
    }
  }
  out << "\n## Map quality of the merged cloud\n\n| Extrinsics | Mean Map Entropy | Mean Plane Variance (m²) | Map "
         "points |\n"
      << "|---|---|---|---|\n| given | " << num(e.map_estimated.mean_map_entropy, 4) << " | "
      << num(e.map_estimated.mean_plane_variance_m2, 6) << " | " << e.map_estimated.map_points << " |\n";
  if (e.map_truth) {
    out << "| truth | " << num(e.map_truth->mean_map_entropy, 4) << " | " << num(e.map_truth->mean_plane_variance_m2, 6)
        << " | " << e.map_truth->map_points << " |\n";
  }
  out << "\n## Top view\n\n![merged cloud](top_view.png)\n";
  return out.str();
}

}  // namespace granary::experiment
