#include "granary/sim/rig.hpp"

#include <stdexcept>

#include "granary/core/pose.hpp"
#include "granary/sim/lidar_catalogue.hpp"
#include "granary/sim/random.hpp"

namespace granary::sim {

const SensorMount& Rig::sensor(const std::string& name) const {
  for (const auto& s : sensors) {
    if (s.name == name) return s;
  }
  throw std::out_of_range("no sensor named '" + name + "' on the rig");
}

bool Rig::has(const std::string& name) const {
  for (const auto& s : sensors) {
    if (s.name == name) return true;
  }
  return false;
}

Rig default_rig() {
  Rig rig;
  SensorMount top{"top", *lidar_model_by_name("vlp16"), core::make_pose({0.0, 0.0, 1.9}, {0.0, 0.0, 0.0}), {}};
  SensorMount front{"front",
                    *lidar_model_by_name("livox_mid70"),
                    core::make_pose({0.7, 0.0, 1.0}, {0.0, core::deg_to_rad(5.0), 0.0}),
                    {}};
  SensorMount rear{"rear", *lidar_model_by_name("vlp16"), core::make_pose({-0.7, 0.0, 1.2}, {0.0, 0.0, core::kPi}), {}};
  rear.window = {core::deg_to_rad(-110.0), core::deg_to_rad(110.0)};
  rig.sensors = {top, front, rear};
  return rig;
}

Eigen::Isometry3d perturb(const Eigen::Isometry3d& T_base_sensor, const PerturbationSettings& settings,
                          std::uint64_t seed, const std::string& sensor_name) {
  const std::uint64_t stream = core::derive_seed(seed, core::stream_id("perturb/" + sensor_name));
  Eigen::Vector3d omega;
  Eigen::Vector3d tau;
  for (int k = 0; k < 3; ++k) {
    omega[k] = settings.rotation_sigma_rad * core::standard_normal(stream, k);
    tau[k] = settings.translation_sigma_m * core::standard_normal(stream, 3 + k);
  }
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  if (omega.norm() > 0.0) delta.linear() = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
  delta.translation() = tau;
  return T_base_sensor * delta;
}

}  // namespace granary::sim
