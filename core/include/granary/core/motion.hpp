// Robot motion during a sweep: a constant twist of the base (velocity in the base frame, yaw rate
// about base z), the distortion it leaves in a scan whose points are each in the sensor frame of
// their own firing time, and the deskew step that removes it.
#pragma once

#include <Eigen/Geometry>

#include "granary/core/lidar_point.hpp"

namespace granary::core {

struct BaseMotion {
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  // in the base frame, turning with it
  double yaw_rate_radps = 0.0;

  bool moving() const { return velocity_mps.squaredNorm() > 0.0 || yaw_rate_radps != 0.0; }
  // The base at time t (s) in the base frame at t = 0.
  Eigen::Isometry3d T_base0_base(double t_s) const;
};

// Re-expresses every point (in the sensor frame at its `time`) in the sensor frame at `t_ref_s`,
// under the constant-twist model: the motion-compensation step of a LiDAR odometry front end.
Scan deskew(const Scan& scan, const BaseMotion& motion, const Eigen::Isometry3d& T_base_sensor, double t_ref_s = 0.0);

}  // namespace granary::core
