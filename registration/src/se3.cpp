#include "granary/registration/se3.hpp"

#include <cmath>

namespace granary::registration {

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

Eigen::Matrix3d so3_exp(const Eigen::Vector3d& omega_rad) {
  const double angle = omega_rad.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity() + hat(omega_rad);
  return Eigen::AngleAxisd(angle, omega_rad / angle).toRotationMatrix();
}

Eigen::Isometry3d se3_exp(const Vector6d& delta) {
  const Eigen::Vector3d omega = delta.head<3>();
  const Eigen::Vector3d v = delta.tail<3>();
  const double angle = omega.norm();
  const Eigen::Matrix3d W = hat(omega);
  // The left Jacobian of SO(3); its series below 1e-6 rad avoids 0/0.
  Eigen::Matrix3d V = Eigen::Matrix3d::Identity() + 0.5 * W + W * W / 6.0;
  if (angle >= 1e-6) {
    const double a2 = angle * angle;
    V = Eigen::Matrix3d::Identity() + (1.0 - std::cos(angle)) / a2 * W +
        (angle - std::sin(angle)) / (a2 * angle) * W * W;
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = so3_exp(omega);
  T.translation() = V * v;
  return T;
}

}  // namespace granary::registration
