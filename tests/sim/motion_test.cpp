// Motion distortion: a robot driving at a wall during a sweep sees the wall where the analytic
// model puts it at each firing time; deskew brings every point back onto its plane.
#include "granary/core/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "granary/core/pose.hpp"
#include "granary/sim/lidar_catalogue.hpp"
#include "granary/sim/lidar_simulator.hpp"
#include "test_scenes.hpp"

namespace granary::sim {
namespace {

TEST(BaseMotionTest, ConstantTwistIntegratesToAnArc) {
  core::BaseMotion m;
  m.velocity_mps = {2.0, 0.0, 0.0};
  m.yaw_rate_radps = core::kPi / 2;  // a quarter turn in 1 s on a circle of radius 2 / (pi / 2)
  const Eigen::Isometry3d T = m.T_base0_base(1.0);
  const double radius = 2.0 / (core::kPi / 2);
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(radius, radius, 0.0), 1e-12));
  EXPECT_NEAR(core::rpy_of(T.linear()).z(), core::kPi / 2, 1e-12);
  m.yaw_rate_radps = 0.0;  // the straight-line limit
  EXPECT_TRUE(m.T_base0_base(0.5).translation().isApprox(Eigen::Vector3d(1.0, 0.0, 0.0), 1e-12));
}

class MotionDistortionTest : public ::testing::Test {
 protected:
  scenes::Scene room = testing::box_room(10.0);  // plane 0 is the wall x = +10
  RayCaster caster{room};
  ScanRequest request = [] {
    ScanRequest r;
    r.model = *lidar_model_by_name("vlp16");
    r.model.physics.range_noise_sigma_m = 0.0;
    r.model.physics.dropout = false;
    r.noise_seed = 4;
    return r;
  }();
};

TEST_F(MotionDistortionTest, DrivingAtAWallMatchesTheAnalyticDistortionAndDeskewRemovesIt) {
  const double v = 2.0;
  request.motion.velocity_mps = {v, 0.0, 0.0};
  const core::Scan scan = simulate_scan(caster, room, request);
  const core::Scan fixed = core::deskew(scan, request.motion, request.T_base_sensor, 0.0);
  ASSERT_EQ(fixed.size(), scan.size());
  std::size_t on_wall = 0;
  double widest = 0.0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan[i].plane_id != 0) continue;
    ++on_wall;
    // At its firing time t the sensor is v t closer: the wall is at x = 10 - v t.
    EXPECT_NEAR(scan[i].x, 10.0 - v * scan[i].time, 2e-3);
    EXPECT_NEAR(fixed[i].x, 10.0, 2e-3);
    widest = std::max(widest, v * scan[i].time);
  }
  EXPECT_GT(on_wall, 1000u);
  EXPECT_GT(widest, 0.15);  // the sweep saw the wall over most of its 0.1 s
}

TEST_F(MotionDistortionTest, DeskewUndoesTurningAndDrivingOnEveryPlane) {
  request.motion.velocity_mps = {1.5, -0.5, 0.0};
  request.motion.yaw_rate_radps = core::deg_to_rad(90.0);
  request.T_base_sensor = core::make_pose({0.3, 0.0, 0.5}, {0.0, 0.05, 0.2});
  request.T_world_sensor = core::make_pose({1.0, 2.0, 0.0}, {0.0, 0.0, 0.4}) * request.T_base_sensor;
  const core::Scan scan = simulate_scan(caster, room, request);
  const core::Scan fixed = core::deskew(scan, request.motion, request.T_base_sensor, 0.0);
  double raw_worst = 0.0;
  double fixed_worst = 0.0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const auto& plane = room.planes()[scan[i].plane_id];
    raw_worst = std::max(
        raw_worst, std::abs(plane.signed_distance(request.T_world_sensor * scan[i].getVector3fMap().cast<double>())));
    fixed_worst =
        std::max(fixed_worst,
                 std::abs(plane.signed_distance(request.T_world_sensor * fixed[i].getVector3fMap().cast<double>())));
  }
  EXPECT_GT(raw_worst, 0.1);
  EXPECT_LT(fixed_worst, 3e-3);
  // Deskewed to the end of the sweep instead, the first points move by the motion in between.
  const core::Scan there = core::deskew(scan, request.motion, request.T_base_sensor, 0.1);
  EXPECT_GT((there[0].getVector3fMap() - scan[0].getVector3fMap()).norm(), 0.05);
}

}  // namespace
}  // namespace granary::sim
