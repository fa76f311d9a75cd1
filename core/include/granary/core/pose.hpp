// Rigid transforms as Eigen::Isometry3d, built from and read as xyz + roll/pitch/yaw.
// Roll, pitch, yaw are the ROS (REP-103) fixed-axis angles: R = Rz(yaw) * Ry(pitch) * Rx(roll).
#pragma once

#include <Eigen/Geometry>

#include "granary/core/units.hpp"

namespace granary::core {

Eigen::Isometry3d make_pose(const Eigen::Vector3d& xyz_m, const Eigen::Vector3d& rpy_rad);
// Roll, pitch, yaw in radians; pitch in [-pi/2, pi/2].
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& rotation);
// The angle of a rotation, in radians, in [0, pi].
double rotation_angle(const Eigen::Matrix3d& rotation);

}  // namespace granary::core
