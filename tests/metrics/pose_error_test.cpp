#include "granary/metrics/pose_error.hpp"

#include <gtest/gtest.h>

#include "granary/core/pose.hpp"

namespace granary::metrics {
namespace {

TEST(PoseErrorTest, KnownRotationAndTranslationAreExact) {
  const Eigen::Isometry3d T_gt = core::make_pose({1.0, -2.0, 0.5}, {0.3, -0.2, 1.1});
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.linear() = Eigen::AngleAxisd(core::deg_to_rad(3.0), Eigen::Vector3d(1, 2, -1).normalized()).toRotationMatrix();
  delta.translation() = Eigen::Vector3d(0.03, -0.04, 0.12);  // norm 0.13
  const PoseError e = pose_error(T_gt, T_gt * delta);
  EXPECT_NEAR(e.rotation_deg(), 3.0, 1e-9);
  EXPECT_NEAR(e.translation_m, 0.13, 1e-12);
}

TEST(PoseErrorTest, TheErrorIsExpressedInTheTruthFrame) {
  // E = T_gt^-1 T_est: a rotation of the estimate about its own origin moves no translation.
  const Eigen::Isometry3d T_gt = core::make_pose({5.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
  const Eigen::Isometry3d T_est = T_gt * core::make_pose({0, 0, 0}, {0.0, 0.0, core::deg_to_rad(10.0)});
  const PoseError e = pose_error(T_gt, T_est);
  EXPECT_NEAR(e.rotation_deg(), 10.0, 1e-9);
  EXPECT_NEAR(e.translation_m, 0.0, 1e-12);
}

TEST(PoseErrorTest, IdentityHasNoError) {
  const Eigen::Isometry3d T = core::make_pose({1, 2, 3}, {0.1, 0.2, 0.3});
  const PoseError e = pose_error(T, T);
  EXPECT_NEAR(e.rotation_rad, 0.0, 1e-12);
  EXPECT_NEAR(e.translation_m, 0.0, 1e-12);
}

TEST(PoseErrorTest, PerAxisErrorsAreTheRollPitchYawAndXyzOfE) {
  const Eigen::Isometry3d T_gt = core::make_pose({0.7, 0.0, 1.0}, {0.0, core::deg_to_rad(5.0), 0.0});
  const Eigen::Vector3d rpy_deg(0.4, -0.25, 1.5);
  const Eigen::Vector3d xyz_m(0.02, -0.03, 0.01);
  const Eigen::Isometry3d delta = core::make_pose(xyz_m, rpy_deg * (core::kPi / 180.0));
  const PoseError e = pose_error(T_gt, T_gt * delta);
  EXPECT_TRUE(e.rpy_deg().isApprox(rpy_deg, 1e-9)) << e.rpy_deg().transpose();
  EXPECT_TRUE(e.xyz_m.isApprox(xyz_m, 1e-9)) << e.xyz_m.transpose();
  EXPECT_NEAR(e.translation_m, xyz_m.norm(), 1e-12);
  // The error applied on the other side (T_est = delta * T_gt) is not the same per-axis error:
  // the convention is E = T_gt^-1 T_est, in the truth's child frame.
  const PoseError left = pose_error(T_gt, delta * T_gt);
  EXPECT_GT((left.xyz_m - xyz_m).norm(), 1e-3);
}

}  // namespace
}  // namespace granary::metrics
