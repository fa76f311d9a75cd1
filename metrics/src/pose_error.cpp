#include "granary/metrics/pose_error.hpp"

#include "granary/core/pose.hpp"

namespace granary::metrics {

double PoseError::rotation_deg() const { return core::rad_to_deg(rotation_rad); }
Eigen::Vector3d PoseError::rpy_deg() const { return rpy_rad * (180.0 / core::kPi); }

PoseError pose_error(const Eigen::Isometry3d& T_gt, const Eigen::Isometry3d& T_est) {
  const Eigen::Isometry3d E = T_gt.inverse() * T_est;
  PoseError out;
  out.rotation_rad = core::rotation_angle(E.linear());
  out.translation_m = E.translation().norm();
  out.rpy_rad = core::rpy_of(E.linear());
  out.xyz_m = E.translation();
  return out;
}

}  // namespace granary::metrics
