#include "granary/core/motion.hpp"

#include <cmath>

namespace granary::core {

Eigen::Isometry3d BaseMotion::T_base0_base(double t) const {
  const double w = yaw_rate_radps;
  const double theta = w * t;
  // Integral over [0, t] of Rz(w s) v ds, with its w -> 0 limit.
  double a;  // sin(theta) / w
  double b;  // (1 - cos(theta)) / w
  if (std::abs(theta) < 1e-6) {
    a = t * (1.0 - theta * theta / 6.0);
    b = t * theta / 2.0;
  } else {
    a = std::sin(theta) / w;
    b = (1.0 - std::cos(theta)) / w;
  }
  const Eigen::Vector3d& v = velocity_mps;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(a * v.x() - b * v.y(), b * v.x() + a * v.y(), v.z() * t);
  return T;
}

Scan deskew(const Scan& scan, const BaseMotion& motion, const Eigen::Isometry3d& T_base_sensor, double t_ref_s) {
  Scan out = scan;
  if (!motion.moving()) return out;
  const Eigen::Isometry3d T_sensor_base = T_base_sensor.inverse();
  const Eigen::Isometry3d T_ref_base0 = motion.T_base0_base(t_ref_s).inverse();
  for (auto& p : out) {
    const Eigen::Isometry3d T_ref_t = T_sensor_base * T_ref_base0 * motion.T_base0_base(p.time) * T_base_sensor;
    p.getVector3fMap() = (T_ref_t * p.getVector3fMap().cast<double>()).cast<float>();
  }
  return out;
}

}  // namespace granary::core
