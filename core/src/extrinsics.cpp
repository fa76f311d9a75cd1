#include "granary/core/extrinsics.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include "granary/core/atomic_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/config_reader.hpp"
#include "granary/core/pose.hpp"
#include "granary/core/yaml_text.hpp"

namespace granary::core {
namespace {

// The shortest text that reads back to the same double (at most 17 significant digits), so a
// write-read round trip is exact; never "-0", which some parsers keep as a distinct value.
std::string number(double v) {
  if (v == 0.0) v = 0.0;
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

std::vector<std::string> numbers(std::initializer_list<double> values) {
  std::vector<std::string> out;
  for (double v : values) out.push_back(number(v));
  return out;
}

// Frame names go into XML attributes as they are; escape what would end the attribute.
std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

const NamedExtrinsic* Extrinsics::find(const std::string& sensor) const {
  for (const auto& e : sensors) {
    if (e.sensor == sensor) return &e;
  }
  return nullptr;
}

void write_extrinsics_yaml(const std::string& path, const Extrinsics& extrinsics, const std::string& comment) {
  YAML::Emitter y;
  y << YAML::Comment(comment) << YAML::Newline;
  y << YAML::BeginMap;
  y << YAML::Key << "base_frame" << YAML::Value << extrinsics.base_frame;
  y << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
  for (const auto& e : extrinsics.sensors) {
    const Eigen::Quaterniond q(e.T_base_sensor.linear());
    const Eigen::Vector3d t = e.T_base_sensor.translation();
    const Eigen::Vector3d rpy = core::rpy_of(e.T_base_sensor.linear()) * (180.0 / core::kPi);
    y << YAML::Key << e.sensor << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "parent_frame" << YAML::Value << extrinsics.base_frame;
    y << YAML::Key << "child_frame" << YAML::Value << e.sensor;
    y << YAML::Key << "xyz_m" << YAML::Value << YAML::Flow << numbers({t.x(), t.y(), t.z()});
    y << YAML::Key << "quaternion_xyzw" << YAML::Value << YAML::Flow << numbers({q.x(), q.y(), q.z(), q.w()});
    y << YAML::Key << "rpy_deg" << YAML::Value << YAML::Flow << numbers({rpy.x(), rpy.y(), rpy.z()});
    y << YAML::EndMap;
  }
  y << YAML::EndMap << YAML::EndMap;
  core::write_file_atomically(path, std::string(y.c_str()) + "\n");
}

Extrinsics parse_extrinsics_yaml(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = core::parse_yaml(yaml_text, source);
  if (!root || !root.IsMap()) throw core::ConfigError(source, 0, "", "expected a map with base_frame and sensors");
  Extrinsics x;
  try {
    core::MapReader top(source, root, "");
    x.base_frame = top.text("base_frame", x.base_frame);
    if (!top.has("sensors")) top.fail("sensors", "expected a map of sensor name -> extrinsic");
    core::MapReader sensors = core::child_map(top, "sensors");
    const YAML::Node list = top.node("sensors");
    for (const auto& kv : list) {
      const std::string name = kv.first.Scalar();
      core::MapReader s = core::child_map(sensors, name);
      NamedExtrinsic e;
      e.sensor = s.text("child_frame", name);
      if (e.sensor != name) s.fail("child_frame", "expected the sensor's name '" + name + "', got '" + e.sensor + "'");
      if (name == x.base_frame) {
        s.fail("child_frame",
               "expected a sensor name other than the base frame '" + name + "' (a frame cannot be its own parent)");
      }
      const std::string parent = s.text("parent_frame", x.base_frame);
      if (parent != x.base_frame) {
        s.fail("parent_frame", "expected the base frame '" + x.base_frame + "', got '" + parent + "'");
      }
      if (!s.has("xyz_m")) s.fail("xyz_m", "expected [x, y, z] in metres");
      const Eigen::Vector3d t = s.vec3("xyz_m", Eigen::Vector3d::Zero());
      if (t.cwiseAbs().maxCoeff() > kMaxSensorOffsetM) {
        s.fail("xyz_m", "expected coordinates within " + std::to_string(static_cast<long long>(kMaxSensorOffsetM)) +
                            " m of the base (docs/limits.md)");
      }
      const bool has_q = s.has("quaternion_xyzw");
      const bool has_rpy = s.has("rpy_deg");
      if (!has_q && !has_rpy) s.fail("quaternion_xyzw", "expected quaternion_xyzw [x, y, z, w] or rpy_deg");
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      if (has_q) {
        const YAML::Node qn = s.node("quaternion_xyzw");
        if (!qn.IsSequence() || qn.size() != 4) s.fail("quaternion_xyzw", "expected four numbers [x, y, z, w]");
        double c[4];
        for (int i = 0; i < 4; ++i) {
          try {
            c[i] = qn[i].as<double>();
          } catch (const YAML::Exception&) {
            s.fail("quaternion_xyzw", "expected four numbers [x, y, z, w]");
          }
        }
        const Eigen::Quaterniond q(c[3], c[0], c[1], c[2]);
        if (!(std::abs(q.norm() - 1.0) < 1e-3)) {
          s.fail("quaternion_xyzw", "expected a unit quaternion, got norm " + number(q.norm()));
        }
        R = q.normalized().toRotationMatrix();
      }
      if (has_rpy) {
        const Eigen::Vector3d rpy_deg = s.vec3("rpy_deg", Eigen::Vector3d::Zero());
        const Eigen::Matrix3d R_rpy = core::make_pose(Eigen::Vector3d::Zero(), rpy_deg * (core::kPi / 180.0)).linear();
        if (has_q && core::rotation_angle(R.transpose() * R_rpy) > 0.01 * core::kPi / 180.0) {
          s.fail("rpy_deg", "expected the same rotation as quaternion_xyzw (edit one and delete the other)");
        }
        if (!has_q) R = R_rpy;
      }
      s.reject_unknown();
      e.T_base_sensor.linear() = R;
      e.T_base_sensor.translation() = t;
      x.sensors.push_back(e);
    }
    top.reject_unknown();
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "unexpected YAML structure: " + e.msg);
  }
  if (x.sensors.empty()) throw core::ConfigError(source, 0, "sensors", "expected at least one sensor");
  return x;
}

Extrinsics read_extrinsics_yaml(const std::string& path) {
  return parse_extrinsics_yaml(core::read_text_file(path, "extrinsics file"), path);
}

std::string urdf_robot(const Extrinsics& x, const std::string& robot_name) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<robot name=\"" << xml_escaped(robot_name) << "\">\n";
  out << "  <link name=\"" << xml_escaped(x.base_frame) << "\"/>\n";
  for (const auto& e : x.sensors) out << "  <link name=\"" << xml_escaped(e.sensor) << "\"/>\n";
  for (const auto& e : x.sensors) {
    const Eigen::Vector3d t = e.T_base_sensor.translation();
    const Eigen::Vector3d rpy = core::rpy_of(e.T_base_sensor.linear());
    out << "  <joint name=\"" << xml_escaped(e.sensor) << "_joint\" type=\"fixed\">\n"
        << "    <parent link=\"" << xml_escaped(x.base_frame) << "\"/>\n"
        << "    <child link=\"" << xml_escaped(e.sensor) << "\"/>\n"
        << "    <origin xyz=\"" << number(t.x()) << " " << number(t.y()) << " " << number(t.z()) << "\" rpy=\""
        << number(rpy.x()) << " " << number(rpy.y()) << " " << number(rpy.z()) << "\"/>\n"
        << "  </joint>\n";
  }
  out << "</robot>\n";
  return out.str();
}

std::string static_transform_commands(const Extrinsics& x) {
  std::ostringstream out;
  out << "# ROS 2 (Humble and later)\n";
  for (const auto& e : x.sensors) {
    const Eigen::Vector3d t = e.T_base_sensor.translation();
    const Eigen::Quaterniond q(e.T_base_sensor.linear());
    out << "ros2 run tf2_ros static_transform_publisher --x " << number(t.x()) << " --y " << number(t.y()) << " --z "
        << number(t.z()) << " --qx " << number(q.x()) << " --qy " << number(q.y()) << " --qz " << number(q.z())
        << " --qw " << number(q.w()) << " --frame-id " << x.base_frame << " --child-frame-id " << e.sensor << "\n";
  }
  out << "# ROS 1 (x y z qx qy qz qw frame_id child_frame_id)\n";
  for (const auto& e : x.sensors) {
    const Eigen::Vector3d t = e.T_base_sensor.translation();
    const Eigen::Quaterniond q(e.T_base_sensor.linear());
    out << "rosrun tf2_ros static_transform_publisher " << number(t.x()) << " " << number(t.y()) << " " << number(t.z())
        << " " << number(q.x()) << " " << number(q.y()) << " " << number(q.z()) << " " << number(q.w()) << " "
        << x.base_frame << " " << e.sensor << "\n";
  }
  return out.str();
}

}  // namespace granary::core
