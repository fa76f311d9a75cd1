#include "granary/eval/cloud_registration.hpp"

#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <sstream>

#include "granary/core/cloud_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/eval/report.hpp"
#include "granary/eval/top_view.hpp"
#include "granary/core/pose.hpp"
#include "report_text.hpp"

namespace granary::eval {
namespace {

namespace fs = std::filesystem;

using detail::number_or_null;
using detail::padded;

}  // namespace

CloudInput parse_cloud_argument(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size()) {
    throw core::ConfigError("--cloud", 0, "", "expected NAME=FILE.pcd|ply, got '" + arg + "'");
  }
  return {arg.substr(0, eq), arg.substr(eq + 1)};
}

const registration::SensorCloud& CloudRegistrationOutcome::sensor(const std::string& name) const {
  for (const auto& s : sensors) {
    if (s.name == name) return s;
  }
  throw std::out_of_range("no cloud named '" + name + "'");
}

CloudRegistrationOutcome register_clouds(const std::vector<CloudInput>& clouds, const std::optional<Extrinsics>& initial,
                                         const std::string& initial_source, const PipelineConfig& config,
                                         const PointToPlaneSettings& evaluation, const core::BaseMotion& motion) {
  if (clouds.size() < 2) throw core::ConfigError("--cloud", 0, "", "expected at least two clouds NAME=FILE");
  if (!initial && clouds.size() != 2) {
    throw core::ConfigError("--init", 0, "", "expected coarse extrinsics for more than two clouds (only a pair may start at identity)");
  }
  CloudRegistrationOutcome out;
  out.config = config;
  out.motion = motion;
  out.initial.base_frame = initial ? initial->base_frame : clouds.front().name;
  for (const auto& c : clouds) {
    for (const auto& s : out.sensors) {
      if (s.name == c.name) throw core::ConfigError("--cloud", 0, "", "expected unique sensor names, got '" + c.name + "' twice");
    }
    Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();
    if (initial) {
      const NamedExtrinsic* e = initial->find(c.name);
      if (e == nullptr) throw core::ConfigError(initial_source, 0, "sensors." + c.name, "expected the extrinsic of cloud '" + c.name + "'");
      T_base_sensor = e->T_base_sensor;
    }
    registration::Cloud::Ptr cloud;
    if (!motion.moving()) {
      cloud = core::load_cloud(c.path);
    } else {  // as a LiDAR odometry front end would: every point at the scan's start
      const core::Scan deskewed = core::deskew(core::load_timed_scan(c.path), motion, T_base_sensor);
      cloud = pcl::make_shared<registration::Cloud>();
      cloud->reserve(deskewed.size());
      for (const auto& p : deskewed) cloud->push_back(registration::Point(p.x, p.y, p.z));
    }
    out.sensors.push_back({c.name, cloud, T_base_sensor});
    out.initial.sensors.push_back({c.name, T_base_sensor});
  }
  std::vector<std::string> names;
  for (const auto& s : out.sensors) names.push_back(s.name);
  for (const auto& [name, box] : config.settings.crop_boxes_base) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw core::ConfigError(config.source, 0, "crop_boxes", "expected boxes keyed by the clouds' names, got '" + name + "'");
    }
  }
  const std::string& ref = config.settings.reference;
  if (ref != registration::kReferenceAuto && ref != registration::kReferenceByDensity &&
      std::find(names.begin(), names.end(), ref) == names.end()) {
    throw core::ConfigError(config.source, 0, "reference", "expected auto, by-density or one of the clouds' names, got '" + ref + "'");
  }

  out.star = registration::register_star(out.sensors, config.settings);
  for (std::size_t i = 0; i < out.star.registrations.size(); ++i) {
    const auto& reg = out.star.registrations[i];
    const registration::PreparedPair* pair = nullptr;
    for (const auto& p : out.star.pairs) {
      if (p.source == reg.source && p.target == reg.target) pair = &p;
    }
    out.point_to_plane.push_back(pair_point_to_plane_error(*pair, reg.result.T_target_source, evaluation));
  }
  out.estimated.base_frame = out.initial.base_frame;
  out.estimated.sensors.push_back({out.star.reference.sensor, out.sensor(out.star.reference.sensor).T_base_sensor_init});
  for (const auto& reg : out.star.registrations) {
    if (reg.method == config.primary_method) out.estimated.sensors.push_back({reg.source, reg.T_base_source});
  }
  std::vector<NamedCloud> named;
  std::map<std::string, Eigen::Isometry3d> T_base_est;
  for (const auto& s : out.sensors) named.push_back({s.name, s.cloud});
  for (const auto& e : out.estimated.sensors) T_base_est[e.sensor] = e.T_base_sensor;
  out.evaluation_settings.voxel_leaf_m = config.settings.voxel_leaf_m;
  out.evaluation_settings.point_to_plane = evaluation;
  out.evaluation = evaluate_clouds(named, T_base_est, out.star.reference.sensor, nullptr, out.evaluation_settings);
  return out;
}

nlohmann::json cloud_report_json(const CloudRegistrationOutcome& o) {
  nlohmann::json j;
  j["mode"] = "real clouds (no truth)";
  j["reference"] = o.star.reference.sensor;
  j["reference_rule"] = o.star.reference.rule;
  j["reference_reason"] = o.star.reference.reason;
  j["primary_method"] = registration::to_string(o.config.primary_method);
  j["crop"] = registration::to_string(o.config.settings.crop);
  j["deskew"] = nlohmann::json();  // null: the scans were registered as given
  if (o.motion.moving()) {
    const Eigen::Vector3d& v = o.motion.velocity_mps;
    j["deskew"] = {{"velocity_mps", {v.x(), v.y(), v.z()}}, {"yaw_rate_deg_s", core::rad_to_deg(o.motion.yaw_rate_radps)}};
  }
  j["base_frame"] = o.initial.base_frame;
  j["sensors"] = nlohmann::json::array();
  for (const auto& s : o.sensors) {
    j["sensors"].push_back({{"name", s.name}, {"points", s.cloud->size()}, {"T_base_sensor_init", pose_json(s.T_base_sensor_init)}});
  }
  add_topology_json(o.star, j);
  j["evaluation"] = cloud_evaluation_json(o.evaluation, o.evaluation_settings);
  j["results"] = nlohmann::json::array();
  for (std::size_t i = 0; i < o.star.registrations.size(); ++i) {
    const auto& reg = o.star.registrations[i];
    const auto& p2pl = o.point_to_plane[i];
    j["results"].push_back({{"sensor", reg.source},
                            {"target", reg.target},
                            {"method", registration::to_string(reg.method)},
                            {"converged", reg.result.converged},
                            {"status", reg.result.status},
                            {"iterations", reg.result.iterations},
                            {"time_ms", reg.result.time_ms},
                            {"source_points", reg.source_points},
                            {"target_points", reg.target_points},
                            {"fitness_m2", number_or_null(reg.result.fitness_m2)},
                            {"inlier_rmse_m", number_or_null(reg.result.inlier_rmse_m)},
                            {"inlier_ratio", reg.result.inlier_ratio},
                            {"T_target_source_est", pose_json(reg.T_target_source)},
                            {"T_base_sensor_est", pose_json(reg.T_base_source)}});
    detail::put_point_to_plane(j["results"].back(), p2pl);
  }
  return j;
}

std::string cloud_table(const CloudRegistrationOutcome& o) {
  std::ostringstream out;
  out << "granary: " << o.sensors.size() << " clouds, reference '" << o.star.reference.sensor << "' ("
      << o.star.reference.rule << ": " << o.star.reference.reason << ")\n";
  const std::size_t name_w = 20;
  const std::string cells = " P2Pl err (m)  Time (ms)  RMSE (m)  Inliers";
  out << "\n" << std::string(name_w, ' ');
  for (const auto& e : o.star.edges) out << " | " << padded(e.source + " -> " + e.target, cells.size() - 1);
  out << "\n" << padded("Method", name_w);
  for (std::size_t i = 0; i < o.star.edges.size(); ++i) out << " |" << cells;
  out << "\n" << std::string(name_w + o.star.edges.size() * (cells.size() + 2), '-') << "\n";
  bool any_failed = false;
  for (auto method : o.config.settings.methods) {
    out << padded(registration::display_name(method), name_w);
    for (const auto& e : o.star.edges) {
      for (std::size_t i = 0; i < o.star.registrations.size(); ++i) {
        const auto& reg = o.star.registrations[i];
        if (reg.source != e.source || reg.method != method) continue;
        const bool ok = reg.result.converged;
        any_failed |= !ok;
        out << " | " << detail::fixed_cell(o.point_to_plane[i].symmetric.mean_m, 12, 4) << (ok ? ' ' : '*') << detail::fixed_cell(reg.result.time_ms, 10, 1)
            << detail::fixed_cell(reg.result.inlier_rmse_m, 10, 4) << detail::fixed_cell(reg.result.inlier_ratio, 9, 2);
      }
    }
    out << "\n";
  }
  if (any_failed) out << "\n* not converged (see report.json: status).\n";
  return out.str();
}

void write_cloud_outputs(const CloudRegistrationOutcome& o, const std::string& dir) {
  fs::create_directories(dir);
  const fs::path d(dir);
  detail::write_text_file((d / "report.json").string(), cloud_report_json(o).dump(2) + "\n");
  detail::write_text_file((d / "report.md").string(),
                          cloud_evaluation_markdown(o.evaluation, (d / "extrinsics_est.yaml").string()));
  write_extrinsics_yaml((d / "extrinsics_est.yaml").string(), o.estimated,
                        "granary register: estimated T_base_sensor by " + registration::to_string(o.config.primary_method) +
                            "; the reference '" + o.star.reference.sensor + "' keeps its initial extrinsic");
  detail::write_text_file((d / "extrinsics_est.urdf").string(), urdf_joints(o.estimated));
  detail::write_text_file((d / "extrinsics_est_static_tf.txt").string(), static_transform_commands(o.estimated));
  pcl::PointCloud<pcl::PointXYZRGB> merged;
  for (std::size_t i = 0; i < o.sensors.size(); ++i) {
    const auto& s = o.sensors[i];
    const NamedExtrinsic* e = o.estimated.find(s.name);
    const auto cloud_base = registration::transformed(*s.cloud, e ? e->T_base_sensor : s.T_base_sensor_init);
    const std::vector<int> c = sensor_colour(static_cast<int>(i));  // the colours of the top views
    for (const auto& p : *cloud_base) {
      pcl::PointXYZRGB q(static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]), static_cast<std::uint8_t>(c[2]));
      q.x = p.x;
      q.y = p.y;
      q.z = p.z;
      merged.push_back(q);
    }
  }
  if (pcl::io::savePLYFileBinary((d / "merged.ply").string(), merged) < 0) {
    throw std::runtime_error((d / "merged.ply").string() + ": cannot write");
  }
}

}  // namespace granary::eval
