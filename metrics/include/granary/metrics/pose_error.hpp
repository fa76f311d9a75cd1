// The pose error of an estimate against truth (docs/conventions.md):
// E = T_gt^-1 * T_est, expressed in the frame of the truth's child; rotation error = angle of E's
// rotation, translation error = norm of E's translation, and per axis E's roll/pitch/yaw
// (REP-103 fixed axes, R = Rz(yaw) Ry(pitch) Rx(roll)) and E's x/y/z.
#pragma once

#include <Eigen/Geometry>

namespace granary::metrics {

struct PoseError {
  double rotation_rad = 0.0;
  double translation_m = 0.0;
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();  // roll, pitch, yaw of E, signed
  Eigen::Vector3d xyz_m = Eigen::Vector3d::Zero();    // translation of E, signed
  double rotation_deg() const;
  Eigen::Vector3d rpy_deg() const;
};

PoseError pose_error(const Eigen::Isometry3d& T_gt, const Eigen::Isometry3d& T_est);

}  // namespace granary::metrics
