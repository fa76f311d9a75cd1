#include "granary/experiment/report.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "granary/core/atomic_file.hpp"
#include "granary/core/cloud_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/config_reader.hpp"
#include "granary/core/pose.hpp"
#include "granary/experiment/rig_errors.hpp"
#include "granary/experiment/top_view.hpp"
#include "granary/sim/lidar_simulator.hpp"
#include "report_text.hpp"

namespace granary::experiment {
namespace {

using detail::number_or_null;
using detail::padded;

nlohmann::json vector_json(const Eigen::Vector3d& v) {
  return {number_or_null(v.x()), number_or_null(v.y()), number_or_null(v.z())};
}

}  // namespace

nlohmann::json pose_json(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d rpy = core::rpy_of(T.linear()) * (180.0 / core::kPi);
  return {{"xyz_m", {T.translation().x(), T.translation().y(), T.translation().z()}},
          {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}},
          {"rpy_deg", {rpy.x(), rpy.y(), rpy.z()}}};
}

nlohmann::json planes_json(const std::vector<metrics::PlaneConsistency>& planes) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : planes) {
    const auto plane = [](const metrics::FittedPlane& f) {
      return nlohmann::json{{"normal", vector_json(f.normal)},
                            {"offset_m", number_or_null(f.offset)},
                            {"inliers", f.inliers},
                            {"centroid_m", vector_json(f.centroid)}};
    };
    out.push_back({{"label", p.label},
                   {"found_by", p.found_by},
                   {"truth_plane_id", p.truth_plane_id >= 0 ? nlohmann::json(p.truth_plane_id) : nlohmann::json()},
                   {"normal_angle_error_deg", number_or_null(core::rad_to_deg(p.normal_angle_rad))},
                   {"source_to_target_distance_m", number_or_null(p.source_to_target_distance_m)},
                   {"target_to_source_distance_m", number_or_null(p.target_to_source_distance_m)},
                   {"source_truth_normal_error_deg", number_or_null(core::rad_to_deg(p.source_truth_angle_rad))},
                   {"source_truth_offset_m", number_or_null(p.source_truth_offset_m)},
                   {"target_truth_normal_error_deg", number_or_null(core::rad_to_deg(p.target_truth_angle_rad))},
                   {"target_truth_offset_m", number_or_null(p.target_truth_offset_m)},
                   {"source_plane", plane(p.source)},
                   {"target_plane", plane(p.target)}});
  }
  return out;
}

nlohmann::json map_quality_json(const metrics::MapQuality& q) {
  return {{"mean_map_entropy", number_or_null(q.mean_map_entropy)},
          {"mean_plane_variance_m2", number_or_null(q.mean_plane_variance_m2)},
          {"map_points", q.map_points},
          {"scored_points", q.scored_points},
          {"sparse_points", q.sparse_points}};
}

nlohmann::json map_quality_settings_json(const metrics::MapQualitySettings& s) {
  return {{"radius_m", s.radius_m},
          {"voxel_leaf_m", s.voxel_leaf_m},
          {"min_neighbors", s.min_neighbors},
          {"max_query_points", s.max_query_points}};
}

nlohmann::json accuracy_bound_json(const metrics::AccuracyBound& b) {
  nlohmann::json j;
  j["valid"] = b.valid;
  j["reason"] = b.reason;
  j["samples"] = b.samples;
  j["lever_arm_m"] = number_or_null(b.lever_arm_m);
  if (b.valid) {
    j["rotation_std_deg"] = vector_json(b.rotation_std_rad * (180.0 / core::kPi));
    j["translation_std_m"] = vector_json(b.translation_std_m);
  } else {
    j["rotation_std_deg"] = nullptr;
    j["translation_std_m"] = nullptr;
  }
  j["scaled_information_eigenvalues"] =
      std::vector<double>(b.scaled_eigenvalues.data(), b.scaled_eigenvalues.data() + 6);
  j["weak_directions"] = nlohmann::json::array();
  for (const auto& w : b.weak_directions) {
    j["weak_directions"].push_back({{"axis", w.axis},
                                    {"information_ratio", w.information_ratio},
                                    {"direction", std::vector<double>(w.direction.data(), w.direction.data() + 6)},
                                    {"message", w.message}});
  }
  return j;
}

nlohmann::json bound_ratio_json(const metrics::PoseError& e, const metrics::AccuracyBound& b) {
  if (!b.valid) return nullptr;
  return {{"rotation", number_or_null(e.rotation_rad / b.rotation_std_rad.norm())},
          {"translation", number_or_null(e.translation_m / b.translation_std_m.norm())},
          {"rpy", vector_json(e.rpy_rad.cwiseAbs().cwiseQuotient(b.rotation_std_rad))},
          {"xyz", vector_json(e.xyz_m.cwiseAbs().cwiseQuotient(b.translation_std_m))}};
}

void add_topology_json(const registration::StarResult& star, nlohmann::json& j) {
  j["overlaps"] = nlohmann::json::array();
  for (const auto& ov : star.overlaps) {
    j["overlaps"].push_back({{"a", ov.a},
                             {"b", ov.b},
                             {"a_seen_by_b", ov.a_seen_by_b},
                             {"b_seen_by_a", ov.b_seen_by_a},
                             {"ratio", ov.ratio()}});
  }
  j["tree"] = nlohmann::json::array();
  for (const auto& e : star.edges) {
    j["tree"].push_back({{"sensor", e.source}, {"target", e.target}, {"overlap_ratio", e.overlap_ratio}});
  }
}

namespace {

// Each pair's accuracy bound and planar consistency.
// A metric that was not computed has no section at all: absent, never zero.
void add_pairs_json(const ExperimentOutcome& o, nlohmann::json& j) {
  const bool bound = o.evaluation.accuracy_bound;
  const bool planes = o.evaluation.planar_consistency;
  if (bound) j["accuracy_bound"] = nlohmann::json::array();
  if (planes) j["planar_consistency"] = nlohmann::json::array();
  for (const auto& p : o.pairs) {
    nlohmann::json b = accuracy_bound_json(p.bound);
    b["sensor"] = p.source;
    b["target"] = p.target;
    b["pair_kind"] = p.pair_kind;
    b["frame"] = p.source;
    if (bound) j["accuracy_bound"].push_back(b);
    if (planes)
      j["planar_consistency"].push_back({{"sensor", p.source},
                                         {"target", p.target},
                                         {"pair_kind", p.pair_kind},
                                         {"method", registration::to_string(o.config.primary_method)},
                                         {"frame", p.target},
                                         {"truth_planes", planes_json(p.planes_truth)},
                                         {"ransac_planes", planes_json(p.planes_ransac)}});
  }
}

// Map quality under each set of extrinsics.
void add_maps_json(const ExperimentOutcome& o, nlohmann::json& j) {
  if (!o.evaluation.map_quality) return;
  j["map_quality"] = map_quality_settings_json(o.config.map_quality);
  j["map_quality"]["maps"] = nlohmann::json::array();
  for (const auto& m : o.maps) {
    nlohmann::json q = map_quality_json(m.quality);
    q["extrinsics"] = m.extrinsics;
    j["map_quality"]["maps"].push_back(q);
  }
}

void add_sensors_json(const ExperimentOutcome& o, nlohmann::json& j) {
  j["sensors"] = nlohmann::json::array();
  for (const auto& s : o.sensors) {
    j["sensors"].push_back({{"name", s.mount.name},
                            {"model", s.mount.model.name},
                            {"density", sim::to_string(s.mount.model.density)},
                            {"points", s.scan.size()},
                            {"T_base_sensor_gt", pose_json(s.mount.T_base_sensor)},
                            {"T_base_sensor_init", pose_json(s.T_base_sensor_init)}});
  }
}

// What the truth-free verdict rests on; null for a result rejected before it was judged.
nlohmann::json convergence_json(const registration::RegistrationResult& result) {
  if (!result.evidence) return nullptr;
  const registration::ConvergenceEvidence& e = *result.evidence;
  return {{"prior_chi2", number_or_null(e.prior_chi2)},
          {"plane_inlier_ratio", number_or_null(e.plane_inlier_ratio)},
          {"plane_residual_median_m", number_or_null(e.plane_residual_median_m)},
          {"plane_scored_points", e.plane_scored_points},
          {"refine_rotation_deg", number_or_null(core::rad_to_deg(e.refine_rotation_rad))},
          {"refine_translation_m", number_or_null(e.refine_translation_m)}};
}

// One registration's row of report.json: its errors against truth, its point-to-plane error
// and its pair's bound ratio.
nlohmann::json result_json(const ExperimentOutcome& o, const ResultRow& row) {
  const auto& reg = row.registration;
  const metrics::AccuracyBound* bound = nullptr;
  for (const auto& p : o.pairs) {
    if (p.source == reg.source) bound = &p.bound;
  }
  nlohmann::json r = {
      {"sensor", reg.source},
      {"target", reg.target},
      {"pair_kind", row.pair_kind},
      {"method", registration::to_string(reg.method)},
      {"success", row.success},
      {"converged", reg.result.converged},
      {"verdict", registration::to_string(reg.result.verdict)},
      {"status", reg.result.status},
      {"convergence", convergence_json(reg.result)},
      {"iterations", reg.result.iterations},
      {"rotation_error_deg", number_or_null(row.error.rotation_deg())},
      {"translation_error_m", number_or_null(row.error.translation_m)},
      {"initial_rotation_error_deg", number_or_null(row.initial_error.rotation_deg())},
      {"initial_translation_error_m", number_or_null(row.initial_error.translation_m)},
      {"rotation_error_rpy_deg", vector_json(row.error.rpy_deg())},
      {"translation_error_xyz_m", vector_json(row.error.xyz_m)},
      {"time_ms", reg.result.time_ms},
      {"source_points", reg.source_points},
      {"target_points", reg.target_points},
      {"fitness_m2", number_or_null(reg.result.fitness_m2)},
      {"inlier_ratio", reg.result.inlier_ratio},
      {"T_target_source_est", pose_json(reg.T_target_source)},
      {"T_target_source_gt", pose_json(row.T_target_source_gt)},
      {"T_base_sensor_est", pose_json(reg.T_base_source)},
  };
  if (o.evaluation.accuracy_bound)
    r["bound_ratio"] = bound != nullptr ? bound_ratio_json(row.error, *bound) : nlohmann::json();
  if (o.evaluation.point_to_plane) {
    detail::put_point_to_plane(r, row.point_to_plane);
    detail::put_point_to_plane_floor(r, row.point_to_plane, row.truth_point_to_plane);
  }
  if (row.fixed_point) {
    const metrics::PoseError& d = row.fixed_point->drift;
    r["fixed_point"] = {{"converged", row.fixed_point->result.converged},
                        {"iterations", row.fixed_point->result.iterations},
                        {"drift_rotation_deg", number_or_null(d.rotation_deg())},
                        {"drift_translation_m", number_or_null(d.translation_m)},
                        {"drift_rpy_deg", vector_json(d.rpy_deg())},
                        {"drift_xyz_m", vector_json(d.xyz_m)}};
  }
  if (reg.target != reg.reference) {  // registered through an intermediate: also against the reference
    r["reference_rotation_error_deg"] = number_or_null(row.reference_error.rotation_deg());
    r["reference_translation_error_m"] = number_or_null(row.reference_error.translation_m);
  }
  return r;
}

}  // namespace

nlohmann::json report_json(const ExperimentOutcome& o) {
  nlohmann::json j;
  j["experiment"] = o.config.name;
  j["experiment_file"] = o.config.source;
  j["seed"] = o.config.seed;
  j["reference"] = o.star.reference.sensor;
  j["reference_rule"] = o.star.reference.rule;
  j["reference_reason"] = o.star.reference.reason;
  j["crop"] = registration::to_string(o.config.pipeline.crop);
  add_topology_json(o.star, j);
  j["primary_method"] = registration::to_string(o.config.primary_method);
  j["simulation_ms"] = o.simulation_ms;
  add_sensors_json(o, j);
  j["evaluation_ms"] = o.evaluation_ms;
  j["warnings"] = o.warnings;
  j["results"] = nlohmann::json::array();
  for (const auto& row : o.rows) j["results"].push_back(result_json(o, row));
  j["rig_errors"] = rig_errors_json(rig_errors(o));
  add_pairs_json(o, j);
  add_maps_json(o, j);
  return j;
}

std::string paper_table(const ExperimentOutcome& o) {
  std::ostringstream out;
  out << "granary: experiment '" << o.config.name << "', seed " << o.config.seed << ", reference '"
      << o.star.reference.sensor << "' (" << o.star.reference.rule << ": " << o.star.reference.reason << ")\n";
  // Column groups: one per registered pair, in star order.
  std::vector<std::pair<std::string, std::string>> groups;
  for (const auto& p : o.star.pairs) {
    std::string kind;
    for (const auto& row : o.rows) {
      if (row.registration.source == p.source) kind = row.pair_kind;
    }
    groups.emplace_back(p.source, kind + ": " + p.source + " -> " + p.target);
  }
  const std::size_t name_w = 20;
  const std::string cells = " P2Pl 1-way (m)  Time (ms)  Rot (deg)  Trans (m)";
  out << "\n" << std::string(name_w, ' ');
  for (const auto& g : groups) out << " | " << padded(g.second, cells.size() - 1);
  out << "\n" << padded("Method", name_w);
  for (std::size_t i = 0; i < groups.size(); ++i) out << " |" << cells;
  out << "\n" << std::string(name_w + groups.size() * (cells.size() + 2), '-') << "\n";
  bool any_failed = false;
  for (auto method : o.config.pipeline.methods) {
    out << padded(registration::display_name(method), name_w);
    for (const auto& g : groups) {
      const ResultRow* row = nullptr;
      for (const auto& r : o.rows) {
        if (r.registration.source == g.first && r.registration.method == method) row = &r;
      }
      out << " | ";
      if (row == nullptr) {
        out << std::string(cells.size() - 1, ' ');
        continue;
      }
      const bool ok = row->registration.result.converged;
      any_failed |= !ok;
      out << detail::fixed_cell(row->point_to_plane.source_to_target.mean_m, 14, 4) << (ok ? ' ' : '*')
          << detail::fixed_cell(row->registration.result.time_ms, 10, 1)
          << detail::fixed_cell(row->error.rotation_deg(), 11, 3)
          << detail::fixed_cell(row->error.translation_m, 11, 4);
    }
    out << "\n";
  }
  out << "\nP2Pl 1-way: the paper's point-to-plane error (source on target). Rot / Trans: error of "
         "T_target_source against truth. ";
  if (any_failed) out << "* not flagged converged (see report.json: verdict, status).";
  out << "\n";
  return out.str();
}

void write_outputs(const ExperimentOutcome& o, const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(fs::path(dir) / "clouds");
  // The completion marker goes first and comes back last: a run that fails between leaves none.
  fs::remove(fs::path(dir) / "report.json");
  core::OutputFiles files(dir);
  core::write_file_atomically(files.path("report.md"), report_markdown(o));
  for (const auto& [file, extrinsics] : {std::pair<std::string, std::string>{"top_view_before.png", "initial"},
                                         {"top_view_after.png", registration::to_string(o.config.primary_method)}}) {
    const MergedCloud merged = merged_cloud(o, extrinsics);
    write_top_view_png(files.path(file), *merged.cloud, merged.sensor_index);
  }
  core::Extrinsics gt;
  core::Extrinsics init;
  core::Extrinsics est;
  gt.base_frame = init.base_frame = est.base_frame = core::kDefaultBaseFrame;
  for (const auto& s : o.sensors) {
    core::write_scan_pcd(files.path("clouds/" + s.mount.name + ".pcd"), s.scan);
    gt.sensors.push_back({s.mount.name, s.mount.T_base_sensor});
    init.sensors.push_back({s.mount.name, s.T_base_sensor_init});
    if (s.mount.name == o.star.reference.sensor) est.sensors.push_back({s.mount.name, s.T_base_sensor_init});
    for (const auto& row : o.rows) {
      if (row.registration.source == s.mount.name && row.registration.method == o.config.primary_method) {
        est.sensors.push_back({s.mount.name, row.registration.T_base_source});
      }
    }
  }
  core::write_extrinsics_yaml(files.path("extrinsics_gt.yaml"), gt, "granary: true T_base_sensor of the simulated rig");
  core::write_extrinsics_yaml(files.path("extrinsics_init.yaml"), init,
                        "granary: initial T_base_sensor (truth perturbed: the mechanical measurement)");
  core::write_extrinsics_yaml(files.path("extrinsics_est.yaml"), est,
                        "granary: estimated T_base_sensor by " + registration::to_string(o.config.primary_method) +
                            "; the reference '" + o.star.reference.sensor + "' keeps its initial extrinsic");
  core::write_file_atomically(files.path("extrinsics_est.urdf"), core::urdf_robot(est));
  core::write_file_atomically(files.path("extrinsics_est_static_tf.txt"), core::static_transform_commands(est));
  nlohmann::json report = report_json(o);
  report["complete"] = true;
  core::write_file_atomically(files.path("report.json"), report.dump(2) + "\n");
  files.commit();
}

}  // namespace granary::experiment
