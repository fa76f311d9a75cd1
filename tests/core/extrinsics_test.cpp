#include "granary/core/extrinsics.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../config_error_of.hpp"
#include "../temp_path.hpp"
#include "../urdf_tree.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/pose.hpp"

namespace granary::core {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& yaml) {
  return granary::testing::config_error_of([&] { parse_extrinsics_yaml(yaml, "x.yaml"); });
}

TEST(ExtrinsicsTest, YamlRoundTripsExactly) {
  Extrinsics x;
  x.base_frame = "base_footprint";
  x.sensors = {{"top", core::make_pose({0.0, 0.0, 1.9}, {0.0, 0.0, 0.0})},
               {"front", core::make_pose({0.7, -0.01, 1.0}, {0.01, core::deg_to_rad(5.0), -0.02})},
               {"rear", core::make_pose({-0.7, 0.0, 1.2}, {0.0, 0.0, core::kPi})}};  // yaw 180: the rpy singular case
  const fs::path path = granary::testing::unique_temp_path("granary_extrinsics", ".yaml");
  write_extrinsics_yaml(path.string(), x, "test");
  const Extrinsics back = read_extrinsics_yaml(path.string());
  EXPECT_EQ(back.base_frame, "base_footprint");
  ASSERT_EQ(back.sensors.size(), 3u);
  for (const auto& e : x.sensors) {
    const NamedExtrinsic* b = back.find(e.sensor);
    ASSERT_NE(b, nullptr) << e.sensor;
    EXPECT_LT((b->T_base_sensor.translation() - e.T_base_sensor.translation()).norm(), 1e-12);
    EXPECT_LT(core::rotation_angle(b->T_base_sensor.linear().transpose() * e.T_base_sensor.linear()), 1e-9);
  }
  fs::remove(path);
}

TEST(ExtrinsicsTest, RpyAloneIsEnoughAndAContradictionIsAnError) {
  const Extrinsics x = parse_extrinsics_yaml("sensors:\n  a: {xyz_m: [1, 2, 3], rpy_deg: [0, 0, 90]}\n", "x.yaml");
  ASSERT_EQ(x.sensors.size(), 1u);
  EXPECT_TRUE((x.sensors[0].T_base_sensor * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(1, 3, 3)));
  EXPECT_NE(error_of("sensors:\n  a: {xyz_m: [0, 0, 0], rpy_deg: [0, 0, 90], quaternion_xyzw: [0, 0, 0, 1]}\n")
                .find("sensors.a.rpy_deg: expected the same rotation"),
            std::string::npos);
}

TEST(ExtrinsicsTest, BadFieldsNameTheFileAndField) {
  EXPECT_NE(error_of("sensors:\n  a: {xyz_m: [0, 0, 0], quaternion_xyzw: [0, 0, 0, 2]}\n").find("x.yaml"),
            std::string::npos);
  EXPECT_NE(error_of("sensors:\n  a: {xyz_m: [0, 0, 0], quaternion_xyzw: [0, 0, 0, 2]}\n")
                .find("sensors.a.quaternion_xyzw: expected a unit quaternion"),
            std::string::npos);
  EXPECT_NE(error_of("sensors:\n  a: {rpy_deg: [0, 0, 0]}\n").find("sensors.a.xyz_m"), std::string::npos);
  EXPECT_NE(error_of("sensors:\n  a: {xyz_m: [0, 0, 0], rpy_deg: [0, 0, 0], scale: 2}\n").find("sensors.a.scale"),
            std::string::npos);
  EXPECT_NE(error_of("base_frame: base_link\n").find("sensors"), std::string::npos);
  EXPECT_THROW(read_extrinsics_yaml("/nonexistent/x.yaml"), core::ConfigError);
}

TEST(ExtrinsicsTest, UrdfAndTfCarryTheSamePose) {
  Extrinsics x;
  x.sensors = {{"front", core::make_pose({0.7, 0.0, 1.0}, {0.0, core::deg_to_rad(5.0), 0.0})}};
  const std::string urdf = urdf_robot(x);
  EXPECT_NE(urdf.find("<joint name=\"front_joint\" type=\"fixed\">"), std::string::npos) << urdf;
  EXPECT_NE(urdf.find("<parent link=\"base_link\"/>"), std::string::npos);
  EXPECT_NE(urdf.find("xyz=\"0.7 0 1\" rpy=\"0 0.08726646259971649 0\""), std::string::npos) << urdf;
  const std::string tf = static_transform_commands(x);
  EXPECT_NE(tf.find("--x 0.7 --y 0 --z 1 --qx 0 --qy 0.043619387365336 --qz 0 --qw 0.9990482215818578 "
                    "--frame-id base_link --child-frame-id front"),
            std::string::npos)
      << tf;
  EXPECT_NE(tf.find("rosrun tf2_ros static_transform_publisher 0.7 0 1 0 0.043619387365336 0 0.9990482215818578 "
                    "base_link front\n"),
            std::string::npos)
      << tf;
}

TEST(ExtrinsicsTest, TheUrdfIsOneRobotWhoseLinksFormATreeRootedAtTheBase) {
  Extrinsics x;
  x.base_frame = "robot & <base>";  // names are escaped, not pasted into the XML
  x.sensors = {{"top", core::make_pose({0, 0, 1.9}, {0, 0, 0})}, {"rear", core::make_pose({-0.7, 0, 1}, {0, 0, 3})}};
  std::string root;
  EXPECT_EQ(granary::testing::urdf_tree_problem(urdf_robot(x), &root), "");
  EXPECT_EQ(root, "robot & <base>");
  // The check itself fails a fragment and a loop.
  EXPECT_NE(granary::testing::urdf_tree_problem("<joint name=\"a\"/><joint name=\"b\"/>"), "");
  EXPECT_NE(
      granary::testing::urdf_tree_problem("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
                                          "<joint name=\"j\"><parent link=\"a\"/><child link=\"b\"/></joint>"
                                          "<joint name=\"k\"><parent link=\"b\"/><child link=\"a\"/></joint></robot>"),
      "");
}

TEST(ExtrinsicsTest, NumbersRoundTripExactlyAndZeroHasNoSign) {
  Extrinsics x;
  x.sensors = {{"a", core::make_pose({0.1, -0.0, 1.0 / 3.0}, {core::deg_to_rad(1.0 / 7.0), 0.0, -0.0})}};
  const std::string path = granary::testing::unique_temp_path("granary_extrinsics", ".yaml").string();
  write_extrinsics_yaml(path, x, "test");
  const Extrinsics back = read_extrinsics_yaml(path);
  EXPECT_EQ(back.sensors[0].T_base_sensor.translation(), x.sensors[0].T_base_sensor.translation());
  EXPECT_LT((back.sensors[0].T_base_sensor.linear() - x.sensors[0].T_base_sensor.linear()).norm(), 1e-14);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(path);
  EXPECT_EQ(text.find("-0,"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0]"), std::string::npos) << text;
  EXPECT_NE(text.find("0.3333333333333333"), std::string::npos) << text;
}

TEST(ExtrinsicsTest, ASensorNamedLikeTheBaseFrameIsRefused) {
  EXPECT_NE(error_of("base_frame: top\nsensors:\n  top: {xyz_m: [0, 0, 0], rpy_deg: [0, 0, 0]}\n")
                .find("sensors.top.child_frame: expected a sensor name other than the base frame 'top'"),
            std::string::npos);
}

}  // namespace
}  // namespace granary::core
