#include "granary/registration/se3.hpp"

#include <cmath>

#include "granary/core/so3.hpp"

namespace granary::registration {

Eigen::Matrix3d so3_exp(const Eigen::Vector3d& omega_rad) {
  const double angle = omega_rad.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity() + hat(omega_rad);
  return Eigen::AngleAxisd(angle, omega_rad / angle).toRotationMatrix();
}

Eigen::Isometry3d se3_exp(const Vector6d& delta) {
  const Eigen::Vector3d omega = delta.head<3>();
  const Eigen::Vector3d v = delta.tail<3>();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = so3_exp(omega);
  T.translation() = core::so3_left_jacobian(omega) * v;
  return T;
}

}  // namespace granary::registration
