#include "granary/registration/native_engine.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <Eigen/Eigenvalues>

#include <random>

#include "granary/core/pose.hpp"
#include "granary/registration/native_factors.hpp"
#include "synthetic_room.hpp"

namespace granary::registration {
namespace {

Eigen::Isometry3d random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6d delta;
  for (int i = 0; i < 6; ++i) delta[i] = u(rng);
  return se3_exp(delta);
}

TEST(Se3Test, TangentIsRotationFirst) {
  Vector6d delta = Vector6d::Zero();
  delta.tail<3>() = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_TRUE(se3_exp(delta).translation().isApprox(Eigen::Vector3d(1.0, 2.0, 3.0), 1e-15));
  EXPECT_TRUE(se3_exp(delta).linear().isIdentity(1e-15));
  delta = Vector6d::Zero();
  delta[2] = 0.5;  // about z
  EXPECT_TRUE(se3_exp(delta).linear().isApprox(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  EXPECT_TRUE(se3_exp(delta).translation().isZero(1e-15));
}

// Central differences of the residual under T * exp(h e_k) against the analytic columns.
TEST(NativeFactorsTest, JacobiansMatchNumericalDifferentiation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d T = random_pose(rng);
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Matrix<double, 3, 6> J = point_jacobian(T, p);
    const Eigen::Matrix<double, 1, 6> J_plane = plane_jacobian(T, p, n);
    for (int k = 0; k < 6; ++k) {
      const Vector6d step = h * Vector6d::Unit(k);
      const Eigen::Isometry3d plus = T * se3_exp(step);
      const Eigen::Isometry3d minus = T * se3_exp(-step);
      const Eigen::Vector3d numeric = (point_residual(plus, p, q) - point_residual(minus, p, q)) / (2 * h);
      EXPECT_LT((numeric - J.col(k)).norm(), 1e-6) << "trial " << trial << " column " << k;
      const double numeric_plane = (plane_residual(plus, p, q, n) - plane_residual(minus, p, q, n)) / (2 * h);
      EXPECT_NEAR(numeric_plane, J_plane(0, k), 1e-6) << "trial " << trial << " column " << k;
    }
  }
}

class NativeObjectiveTest : public ::testing::TestWithParam<NativeObjective> {};

// Two seeded samplings of the room, a known transform apart.
struct RoomPair {
  Points source, target;
  Eigen::Isometry3d T_target_source;
};
RoomPair room_pair() {
  RoomPair pair;
  pair.T_target_source =
      core::make_pose({0.2, -0.15, 0.08}, {core::deg_to_rad(3.0), core::deg_to_rad(-2.0), core::deg_to_rad(4.0)});
  pair.target = to_points(*testing::synthetic_room(11, 8000));
  pair.source = to_points(*transformed(*testing::synthetic_room(12, 8000), pair.T_target_source.inverse()));
  return pair;
}

TEST_P(NativeObjectiveTest, RecoversAKnownTransformOnPlanes) {
  const RoomPair pair = room_pair();
  RegistrationSettings settings;
  settings.reciprocal_correspondences = false;  // every source point within reach counts (p2plane)
  const NativeOutput out = align_native(GetParam(), pair.source, pair.target, Eigen::Isometry3d::Identity(), settings);
  const Eigen::Isometry3d E = pair.T_target_source.inverse() * out.T_target_source;
  EXPECT_LT(core::rad_to_deg(core::rotation_angle(E.linear())), 0.05);
  EXPECT_LT(E.translation().norm(), 0.005);
  EXPECT_TRUE(out.stopped_on_update);
  EXPECT_GT(out.correspondences, 7000u);
  // The Hessian of a room constrains all six directions.
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(out.hessian);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  EXPECT_LT((out.hessian - out.hessian.transpose()).norm(), 1e-9 * out.hessian.norm());
}

TEST_P(NativeObjectiveTest, OneAndTwoThreadsAgree) {
  const RoomPair pair = room_pair();
  RegistrationSettings settings;
  settings.native.kernel = RobustKernel::kHuber;
  const auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    return align_native(GetParam(), pair.source, pair.target, Eigen::Isometry3d::Identity(), settings);
  };
  const NativeOutput one = run(1);
  const NativeOutput two = run(2);
  EXPECT_EQ(one.iterations, two.iterations);
  EXPECT_LT((one.T_target_source.matrix() - two.T_target_source.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((one.hessian - two.hessian).cwiseAbs().maxCoeff(), 1e-9 * one.hessian.cwiseAbs().maxCoeff());
}

// Outliers a metre off the room: a robust kernel keeps them from pulling the estimate.
TEST_P(NativeObjectiveTest, RobustKernelsAndReciprocityStillRecoverTheTransform) {
  RoomPair pair = room_pair();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int i = 0; i < 400; ++i) pair.source.emplace_back(u(rng), u(rng), 1.5 + 0.1 * u(rng));
  for (RobustKernel kernel : {RobustKernel::kHuber, RobustKernel::kCauchy}) {
    RegistrationSettings settings;
    settings.native.kernel = kernel;
    settings.native.kernel_width = GetParam() == NativeObjective::kGicp ? 1.0 : 0.05;
    settings.native.reciprocal = kernel == RobustKernel::kCauchy;
    settings.reciprocal_correspondences = kernel == RobustKernel::kCauchy;
    const NativeOutput out =
        align_native(GetParam(), pair.source, pair.target, Eigen::Isometry3d::Identity(), settings);
    const Eigen::Isometry3d E = pair.T_target_source.inverse() * out.T_target_source;
    EXPECT_LT(core::rad_to_deg(core::rotation_angle(E.linear())), 0.1) << to_string(kernel);
    EXPECT_LT(E.translation().norm(), 0.01) << to_string(kernel);
  }
}

TEST(NativeEngineTest, TooFewCorrespondencesThrows) {
  const Points target = to_points(*testing::synthetic_room(1, 500));
  Points source = target;
  for (auto& p : source) p += Eigen::Vector3d(100.0, 0.0, 0.0);
  EXPECT_THROW(align_native(NativeObjective::kGicp, source, target, Eigen::Isometry3d::Identity(), {}),
               std::runtime_error);
}

INSTANTIATE_TEST_SUITE_P(Objectives, NativeObjectiveTest,
                         ::testing::Values(NativeObjective::kGicp, NativeObjective::kPointToPlane),
                         [](const auto& info) { return info.param == NativeObjective::kGicp ? "gicp" : "p2plane"; });

}  // namespace
}  // namespace granary::registration
