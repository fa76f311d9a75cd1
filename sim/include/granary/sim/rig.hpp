// A rig: LiDARs mounted on the robot base frame (REP-103: x forward, y left, z up) with their
// true extrinsics T_base_sensor, and the seeded perturbation that stands for a mechanical
// measurement of them.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "granary/core/units.hpp"
#include "granary/sim/lidar_model.hpp"

namespace granary::sim {

struct SensorMount {
  std::string name;  // also the sensor's frame name
  LidarModel model;
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();  // truth
  AzimuthWindow window;  // the part of the sweep not blocked by the robot body
};

struct Rig {
  std::vector<SensorMount> sensors;

  // Throws std::out_of_range naming the sensor if it is not on the rig.
  const SensorMount& sensor(const std::string& name) const;
  bool has(const std::string& name) const;
};

// The paper's rig: a sparse 360-degree VLP-16 on top ("top") that overlaps both others, a dense
// Livox forward LiDAR ("front") and a sparse VLP-16 at the rear ("rear") whose forward sweep is
// blocked by the robot body.
Rig default_rig();

// Per-axis Gaussian errors of a mechanical measurement, applied in the sensor frame:
// T_init = T_gt * [Exp(omega), tau], omega ~ N(0, sigma_r^2 I), tau ~ N(0, sigma_t^2 I).
struct PerturbationSettings {
  double rotation_sigma_rad = 2.0 * core::kPi / 180.0;  // 2 deg, the default experiment's
  double translation_sigma_m = 0.05;
};

// Deterministic in (seed, sensor name): the same trial seed perturbs each sensor the same way,
// whatever else is on the rig.
Eigen::Isometry3d perturb(const Eigen::Isometry3d& T_base_sensor, const PerturbationSettings& settings,
                          std::uint64_t seed, const std::string& sensor_name);

}  // namespace granary::sim
