#include "granary/sim/rig.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "granary/core/pose.hpp"

namespace granary::sim {
namespace {

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TEST(RigTest, DefaultRigIsThePapersThreeLidars) {
  const Rig rig = default_rig();
  ASSERT_EQ(rig.sensors.size(), 3u);
  EXPECT_EQ(rig.sensor("top").model.density, Density::kSparse);
  EXPECT_TRUE(rig.sensor("top").window.full());
  EXPECT_EQ(rig.sensor("front").model.density, Density::kDense);
  EXPECT_EQ(rig.sensor("rear").model.density, Density::kSparse);
  // The rear LiDAR looks backwards: its x axis is the base's -x.
  EXPECT_TRUE((rig.sensor("rear").T_base_sensor.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_THROW(rig.sensor("side"), std::out_of_range);
}

TEST(PerturbTest, SameSeedSamePerturbation) {
  const Eigen::Isometry3d T = core::make_pose({1, 0, 2}, {0.1, 0.2, 0.3});
  const PerturbationSettings s;
  EXPECT_TRUE(perturb(T, s, 42, "top").isApprox(perturb(T, s, 42, "top"), 0.0));
  EXPECT_FALSE(perturb(T, s, 42, "top").isApprox(perturb(T, s, 43, "top"), 1e-9));
  EXPECT_FALSE(perturb(T, s, 42, "top").isApprox(perturb(T, s, 42, "rear"), 1e-9));
}

TEST(PerturbTest, ZeroSigmaIsTheTruth) {
  const Eigen::Isometry3d T = core::make_pose({1, 0, 2}, {0.1, 0.2, 0.3});
  EXPECT_TRUE(perturb(T, {0.0, 0.0}, 5, "top").isApprox(T, 1e-15));
}

TEST(PerturbTest, ErrorsHaveTheConfiguredSigmaPerAxis) {
  const Eigen::Isometry3d T = core::make_pose({0.3, -0.1, 1.5}, {0.0, 0.1, 2.0});
  const PerturbationSettings s{core::deg_to_rad(2.0), 0.05};
  const int n = 4000;
  Eigen::Vector3d sum_sq_rot = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_sq_trans = Eigen::Vector3d::Zero();
  for (int seed = 0; seed < n; ++seed) {
    const Eigen::Isometry3d E = T.inverse() * perturb(T, s, seed, "front");  // error in the sensor frame
    sum_sq_rot += rotation_vector(E.linear()).cwiseAbs2();
    sum_sq_trans += E.translation().cwiseAbs2();
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(sum_sq_rot[k] / n), s.rotation_sigma_rad, 0.05 * s.rotation_sigma_rad);
    EXPECT_NEAR(std::sqrt(sum_sq_trans[k] / n), s.translation_sigma_m, 0.05 * s.translation_sigma_m);
  }
}

}  // namespace
}  // namespace granary::sim
