// Extrinsics as a user pastes them into a robot: a YAML file of T_base_sensor per sensor (xyz,
// quaternion, roll/pitch/yaw, parent and child frame), a URDF robot and tf2 static publishers.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace granary::core {

// How far from the base frame a sensor may be, per coordinate (docs/limits.md).
constexpr double kMaxSensorOffsetM = 1000.0;

struct NamedExtrinsic {
  std::string sensor;  // the child frame
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();
};

// The robot's frame when nothing names it: the ROS REP 105 name.
inline const std::string kDefaultBaseFrame = "base_link";

struct Extrinsics {
  std::string base_frame = kDefaultBaseFrame;
  std::vector<NamedExtrinsic> sensors;

  const NamedExtrinsic* find(const std::string& sensor) const;
};

// Writes `comment` as a header, then base_frame and per sensor parent_frame, child_frame, xyz_m,
// quaternion_xyzw and rpy_deg (ROS convention: roll about x, pitch about y, yaw about z, applied
// as R = Rz(yaw) Ry(pitch) Rx(roll)).
void write_extrinsics_yaml(const std::string& path, const Extrinsics& extrinsics, const std::string& comment);

// Reads what write_extrinsics_yaml writes. Per sensor xyz_m and either quaternion_xyzw or rpy_deg
// (both: they must agree within 0.01 deg). Throws ConfigError naming the file and field.
Extrinsics read_extrinsics_yaml(const std::string& path);
Extrinsics parse_extrinsics_yaml(const std::string& yaml_text, const std::string& source_name);

// A complete URDF document: a <robot> with a link for the base frame and one per sensor, and a
// fixed joint from the base to each sensor. Numbers round-trip exactly.
std::string urdf_robot(const Extrinsics& extrinsics, const std::string& robot_name = "granary_extrinsics");

// One `static_transform_publisher` command per sensor, first in the ROS 2 (Humble and later)
// flag form, then in the ROS 1 positional form, each block under a `#` comment line.
std::string static_transform_commands(const Extrinsics& extrinsics);

}  // namespace granary::core
