#include "granary/core/pose.hpp"

#include <gtest/gtest.h>

namespace granary::sim {
namespace {

TEST(PoseTest, RpyRoundTrips) {
  for (const Eigen::Vector3d& rpy : {Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(-3.0, 1.2, 2.9),
                                     Eigen::Vector3d(0.0, 0.0, core::kPi - 1e-6)}) {
    const Eigen::Isometry3d T = core::make_pose({1, 2, 3}, rpy);
    EXPECT_TRUE(core::rpy_of(T.linear()).isApprox(rpy, 1e-9)) << rpy.transpose();
    EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  }
}

TEST(PoseTest, YawTurnsForwardToLeft) {
  // REP-103: positive yaw turns x (forward) towards y (left).
  const Eigen::Isometry3d T = core::make_pose({0, 0, 0}, {0, 0, core::kPi / 2});
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(PoseTest, RotationAngleIsExactAcrossTheRange) {
  for (double angle : {0.0, 1e-7, 0.01, 1.0, 3.0, core::kPi}) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
    EXPECT_NEAR(core::rotation_angle(R), angle, 1e-9) << angle;
  }
}

}  // namespace
}  // namespace granary::sim
