#include "granary/experiment/cloud_registration.hpp"

#include <pcl/io/ply_io.h>

#include <cstdint>
#include <filesystem>
#include <sstream>

#include "granary/core/atomic_file.hpp"
#include "granary/core/pose.hpp"
#include "granary/experiment/cloud_report.hpp"
#include "granary/experiment/report.hpp"
#include "granary/experiment/top_view.hpp"
#include "report_text.hpp"

namespace granary::experiment {
namespace {

namespace fs = std::filesystem;

using detail::number_or_null;
using detail::padded;

}  // namespace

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
    j["deskew"] = {{"velocity_mps", {v.x(), v.y(), v.z()}},
                   {"yaw_rate_deg_s", core::rad_to_deg(o.motion.yaw_rate_radps)}};
  }
  j["base_frame"] = o.initial.base_frame;
  j["sensors"] = nlohmann::json::array();
  for (const auto& s : o.sensors) {
    j["sensors"].push_back(
        {{"name", s.name}, {"points", s.cloud->size()}, {"T_base_sensor_init", pose_json(s.T_base_sensor_init)}});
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
                            {"verdict", registration::to_string(reg.result.verdict)},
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
        out << " | " << detail::fixed_cell(o.point_to_plane[i].symmetric.mean_m, 12, 4) << (ok ? ' ' : '*')
            << detail::fixed_cell(reg.result.time_ms, 10, 1) << detail::fixed_cell(reg.result.inlier_rmse_m, 10, 4)
            << detail::fixed_cell(reg.result.inlier_ratio, 9, 2);
      }
    }
    out << "\n";
  }
  if (any_failed) out << "\n* not converged (see report.json: status).\n";
  return out.str();
}

void write_cloud_outputs(const CloudRegistrationOutcome& o, const std::string& dir) {
  fs::create_directories(dir);
  // The completion marker goes first and comes back last: a run that fails between leaves none.
  fs::remove(fs::path(dir) / "report.json");
  core::OutputFiles files(dir);
  const std::string extrinsics_path = files.path("extrinsics_est.yaml");
  core::write_file_atomically(files.path("report.md"),
                              cloud_evaluation_markdown(o.evaluation, extrinsics_path, "granary register"));
  core::write_extrinsics_yaml(extrinsics_path, o.estimated,
                        "granary register: estimated T_base_sensor by " +
                            registration::to_string(o.config.primary_method) + "; the reference '" +
                            o.star.reference.sensor + "' keeps its initial extrinsic");
  core::write_file_atomically(files.path("extrinsics_est.urdf"), core::urdf_robot(o.estimated));
  core::write_file_atomically(files.path("extrinsics_est_static_tf.txt"), core::static_transform_commands(o.estimated));
  const std::string top_view_path = files.path("top_view.png");
  write_top_view_png(top_view_path, *o.evaluation.merged, o.evaluation.merged_sensor_index);
  pcl::PointCloud<pcl::PointXYZRGB> merged;
  for (std::size_t i = 0; i < o.sensors.size(); ++i) {
    const auto& s = o.sensors[i];
    const core::NamedExtrinsic* e = o.estimated.find(s.name);
    const auto cloud_base = registration::transformed(*s.cloud, e ? e->T_base_sensor : s.T_base_sensor_init);
    const std::vector<int> c = sensor_colour(static_cast<int>(i));  // the colours of the top views
    for (const auto& p : *cloud_base) {
      pcl::PointXYZRGB q(static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
                         static_cast<std::uint8_t>(c[2]));
      q.x = p.x;
      q.y = p.y;
      q.z = p.z;
      merged.push_back(q);
    }
  }
  const std::string ply_path = files.path("merged.ply");
  core::write_file_atomically(ply_path, [&](const std::string& temp) {
    int rc = -1;
    try {
      rc = pcl::io::savePLYFileBinary(temp, merged);
    } catch (const std::exception&) {  // PCL's message names the temporary file
    }
    if (rc < 0) throw std::runtime_error(ply_path + ": cannot write (is the disk full?)");
  });
  nlohmann::json report = cloud_report_json(o);
  report["complete"] = true;
  core::write_file_atomically(files.path("report.json"), report.dump(2) + "\n");
  files.commit();
}

}  // namespace granary::experiment
