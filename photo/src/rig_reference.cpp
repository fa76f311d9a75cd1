#include "granary/photo/rig_reference.hpp"

#include <algorithm>
#include <cmath>

#include "granary/core/config_error.hpp"
#include "granary/core/pose.hpp"
#include "granary/core/random.hpp"
#include "granary/sim/lidar_simulator.hpp"

namespace granary::photo {

void RigReferenceSettings::validate() const {
  if (merged_with.sensors.empty()) return;
  std::string names;
  for (const auto& mount : rig.sensors) names += (names.empty() ? "" : ", ") + mount.name;
  for (const auto& mount : rig.sensors) {
    if (merged_with.find(mount.name) == nullptr)
      throw core::ConfigError(extrinsics_source, 0, "sensors." + mount.name,
                              "expected an extrinsic for every sensor of the rig (" + names + ")");
  }
}

std::vector<Eigen::Isometry3d> rig_stations(const NetworkSettings& network) {
  std::vector<Eigen::Isometry3d> stations;
  if (network.preset == NetworkPreset::kUav) {
    // The mobile mapper's run: the robot drives the hall's axis on the grain.
    for (double x : {-18.0, -9.0, 0.0, 9.0, 18.0}) stations.push_back(core::make_pose({x, 0.0, 0.0}, {0.0, 0.0, 0.0}));
    return stations;
  }
  // On the cameras' (north) side of the target, on the grain (z = 0), each facing the target so
  // that the dense forward LiDAR covers it.
  const Eigen::Vector3d t = network.target_m;
  for (double dx : {-2.5, 2.5}) {
    const Eigen::Vector3d base(t.x() + dx, t.y() + 5.5, 0.0);
    const double yaw = std::atan2(t.y() - base.y(), t.x() - base.x());
    stations.push_back(core::make_pose(base, {0.0, 0.0, yaw}));
  }
  return stations;
}

std::vector<Eigen::Vector3d> simulate_rig_reference(const RigReferenceSettings& settings,
                                                    const sim::RayCaster& caster, const scenes::Scene& scene) {
  settings.validate();
  std::vector<Eigen::Vector3d> cloud;
  for (std::size_t k = 0; k < settings.T_world_base.size(); ++k) {
    const Eigen::Isometry3d& T_world_base = settings.T_world_base[k];
    for (const auto& mount : settings.rig.sensors) {
      sim::ScanRequest request;
      request.model = mount.model;
      request.window = mount.window;
      request.T_world_sensor = T_world_base * mount.T_base_sensor;  // the scan is of the true mount
      request.T_base_sensor = mount.T_base_sensor;
      request.noise_seed =
          core::derive_seed(core::derive_seed(settings.seed, k), core::stream_id("photo.rig/" + mount.name));
      const core::Scan scan = sim::simulate_scan(caster, scene, request);
      const core::NamedExtrinsic* used = settings.merged_with.find(mount.name);
      // ... and is merged through the extrinsic being judged.
      const Eigen::Isometry3d T_world_sensor = T_world_base * (used ? used->T_base_sensor : mount.T_base_sensor);
      for (const auto& p : scan.points) cloud.push_back(T_world_sensor * Eigen::Vector3d(p.x, p.y, p.z));
    }
  }
  return cloud;
}

double rig_range_sigma_m(const sim::Rig& rig, double range_m) {
  double sigma = 0.0;
  for (const auto& mount : rig.sensors) {
    const auto& p = mount.model.physics;
    sigma = std::max(sigma, p.range_noise_sigma_m + p.range_noise_per_m * range_m);
  }
  return sigma;
}

}  // namespace granary::photo
