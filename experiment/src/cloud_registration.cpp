#include "granary/experiment/cloud_registration.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "granary/core/cloud_file.hpp"
#include "granary/core/config_error.hpp"
#include "pipeline_yaml.hpp"
#include "prepared_pair.hpp"

namespace granary::experiment {
namespace {

// The cloud of one input, deskewed when the robot moved (as a LiDAR odometry front end would:
// every point at the scan's start, through the sensor's initial extrinsic).
registration::Cloud::Ptr load_sensor_cloud(const CloudInput& input, const core::BaseMotion& motion,
                                           const Eigen::Isometry3d& T_base_sensor) {
  if (!motion.moving()) return core::load_cloud(input.path);
  const core::Scan deskewed = core::deskew(core::load_timed_scan(input.path), motion, T_base_sensor);
  auto cloud = pcl::make_shared<registration::Cloud>();
  cloud->reserve(deskewed.size());
  for (const auto& p : deskewed) cloud->push_back(registration::Point(p.x, p.y, p.z));
  return cloud;
}

// Every input loaded with its initial extrinsic, names checked.
void load_sensors(const std::vector<CloudInput>& clouds, const core::Extrinsics& initial, const std::string& initial_source,
                  CloudRegistrationOutcome& out) {
  out.initial.base_frame = initial.base_frame;
  for (const auto& c : clouds) {
    for (const auto& s : out.sensors) {
      if (s.name == c.name)
        throw core::ConfigError("--cloud", 0, "", "expected unique sensor names, got '" + c.name + "' twice");
    }
    if (c.name == initial.base_frame) {
      throw core::ConfigError("--cloud", 0, "",
                              "expected a sensor name other than the base frame '" + c.name +
                                  "' (a frame cannot be its own parent; see --base-frame)");
    }
    const core::NamedExtrinsic* e = initial.find(c.name);
    if (e == nullptr) {
      throw core::ConfigError(initial_source, 0, "sensors." + c.name,
                              "expected the extrinsic of cloud '" + c.name + "'");
    }
    const Eigen::Isometry3d T_base_sensor = e->T_base_sensor;
    out.sensors.push_back({c.name, load_sensor_cloud(c, out.motion, T_base_sensor), T_base_sensor});
    out.initial.sensors.push_back({c.name, T_base_sensor});
  }
}

// What can be measured without truth: each result's point-to-plane error, and the planar
// consistency and map quality of the primary method's estimate.
void score_clouds(const PipelineConfig& config, const metrics::PointToPlaneSettings& evaluation,
                  CloudRegistrationOutcome& out) {
  for (const auto& reg : out.star.registrations) {
    out.point_to_plane.push_back(metrics::pair_point_to_plane_error(detail::prepared_pair(out.star, reg),
                                                                    reg.T_target_base_source_base, evaluation));
  }
  out.estimated.base_frame = out.initial.base_frame;
  out.estimated.sensors.push_back(
      {out.star.reference.sensor, out.sensor(out.star.reference.sensor).T_base_sensor_init});
  for (const auto& reg : out.star.registrations) {
    if (reg.method == config.primary_method) out.estimated.sensors.push_back({reg.source, reg.T_base_source});
  }
  std::vector<metrics::NamedCloud> named;
  std::map<std::string, Eigen::Isometry3d> T_base_est;
  for (const auto& s : out.sensors) named.push_back({s.name, s.cloud});
  for (const auto& e : out.estimated.sensors) T_base_est[e.sensor] = e.T_base_sensor;
  out.evaluation_settings.voxel_leaf_m = config.settings.voxel_leaf_m;
  out.evaluation_settings.point_to_plane = evaluation;
  out.evaluation =
      metrics::evaluate_clouds(named, T_base_est, out.star.reference.sensor, nullptr, out.evaluation_settings);
}

}  // namespace

const registration::SensorCloud& CloudRegistrationOutcome::sensor(const std::string& name) const {
  for (const auto& s : sensors) {
    if (s.name == name) return s;
  }
  throw std::out_of_range("no cloud named '" + name + "'");
}

core::Extrinsics identity_start(const std::vector<CloudInput>& clouds, const std::string& base_frame) {
  if (clouds.size() != 2) {
    throw core::ConfigError("--init", 0, "",
                            "expected coarse extrinsics for more than two clouds (only a pair may start at identity)");
  }
  core::Extrinsics x;
  x.base_frame = base_frame;
  for (const auto& c : clouds) x.sensors.push_back({c.name, Eigen::Isometry3d::Identity()});
  return x;
}

CloudRegistrationOutcome register_clouds(const std::vector<CloudInput>& clouds, const core::Extrinsics& initial,
                                         const std::string& initial_source, const PipelineConfig& config,
                                         const metrics::PointToPlaneSettings& evaluation,
                                         const core::BaseMotion& motion, const core::ProgressFn& progress) {
  if (clouds.size() < 2) throw core::ConfigError("--cloud", 0, "", "expected at least two clouds NAME=FILE");
  CloudRegistrationOutcome out;
  out.config = config;
  out.motion = motion;
  load_sensors(clouds, initial, initial_source, out);
  std::vector<std::string> names;
  for (const auto& s : out.sensors) names.push_back(s.name);
  if (const auto e = detail::unknown_sensor_name(config.settings, names, "cloud")) {
    throw core::ConfigError(config.source, 0, e->field, e->expected);
  }
  out.star = registration::register_star(out.sensors, config.settings, progress);
  score_clouds(config, evaluation, out);
  return out;
}

}  // namespace granary::experiment
