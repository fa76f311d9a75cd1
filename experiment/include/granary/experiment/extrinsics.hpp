// Extrinsics as a user pastes them into a robot: a YAML file of T_base_sensor per sensor (xyz,
// quaternion, roll/pitch/yaw, parent and child frame), URDF joints and tf2 static publishers.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace granary::experiment {

struct NamedExtrinsic {
  std::string sensor;  // the child frame
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();
};

struct Extrinsics {
  std::string base_frame = "base_link";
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

// One <joint type="fixed"> per sensor, for a robot's URDF.
std::string urdf_joints(const Extrinsics& extrinsics);

// One `ros2 run tf2_ros static_transform_publisher` command per sensor (ROS 2 Humble+ flags).
std::string static_transform_commands(const Extrinsics& extrinsics);

}  // namespace granary::experiment
