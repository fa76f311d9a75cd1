#include "granary/registration/method.hpp"

#include <gtest/gtest.h>

#include "granary/core/pose.hpp"
#include "synthetic_room.hpp"

namespace granary::registration {
namespace {

struct Case {
  Method method;
  double max_rotation_deg;
  double max_translation_m;
};

class MethodTest : public ::testing::TestWithParam<Case> {};

double rotation_error_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return core::rad_to_deg(core::rotation_angle((a.inverse() * b).linear()));
}
double translation_error_m(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.inverse() * b).translation().norm();
}

// The source is the room seen from a frame displaced by a known T_target_source; each method,
// started from identity, must recover it (forward) and its inverse (swapping the clouds).
TEST_P(MethodTest, RecoversASmallKnownPerturbation) {
  const Case c = GetParam();
  const Eigen::Isometry3d T_target_source =
      core::make_pose({0.12, -0.08, 0.05}, {core::deg_to_rad(1.5), core::deg_to_rad(-1.0), core::deg_to_rad(2.0)});
  const Cloud::Ptr target = testing::synthetic_room(1, 20000);
  const Cloud::Ptr source = transformed(*testing::synthetic_room(2, 20000), T_target_source.inverse());
  RegistrationSettings settings;

  const RegistrationResult forward = register_pair(c.method, *source, *target, Eigen::Isometry3d::Identity(), settings);
  EXPECT_TRUE(forward.converged) << forward.status;
  EXPECT_LT(rotation_error_deg(T_target_source, forward.T_target_source), c.max_rotation_deg);
  EXPECT_LT(translation_error_m(T_target_source, forward.T_target_source), c.max_translation_m);
  EXPECT_GT(forward.iterations, 0);
  EXPECT_GT(forward.inlier_ratio, 0.9);

  const RegistrationResult inverse = register_pair(c.method, *target, *source, Eigen::Isometry3d::Identity(), settings);
  EXPECT_TRUE(inverse.converged) << inverse.status;
  EXPECT_LT(rotation_error_deg(T_target_source.inverse(), inverse.T_target_source), c.max_rotation_deg);
  EXPECT_LT(translation_error_m(T_target_source.inverse(), inverse.T_target_source), c.max_translation_m);
}

// PCL's float solvers lose accuracy far from the origin; register_pair centres the clouds.
TEST_P(MethodTest, WorksFarFromTheOrigin) {
  const Case c = GetParam();
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3000.0, -2000.0, 50.0);
  // A small motion about the room's own centre, seen in coordinates 3.6 km away.
  const Eigen::Isometry3d T_target_source =
      far * core::make_pose({0.1, 0.05, -0.03}, {0.01, -0.015, 0.02}) * far.inverse();
  const Cloud::Ptr target = transformed(*testing::synthetic_room(3, 15000), far);
  const Cloud::Ptr source =
      transformed(*transformed(*testing::synthetic_room(4, 15000), far), T_target_source.inverse());
  const RegistrationResult r = register_pair(c.method, *source, *target, Eigen::Isometry3d::Identity(), {});
  EXPECT_TRUE(r.converged) << r.status;
  // Scored about the room's centre, where a rotation error has no 3.6 km lever arm.
  const Eigen::Isometry3d local_gt = far.inverse() * T_target_source * far;
  const Eigen::Isometry3d local_est = far.inverse() * r.T_target_source * far;
  EXPECT_LT(rotation_error_deg(local_gt, local_est), c.max_rotation_deg);
  EXPECT_LT(translation_error_m(local_gt, local_est), c.max_translation_m);
}

TEST_P(MethodTest, TooFewPointsIsAResultNotACrash) {
  Cloud tiny;
  for (int i = 0; i < 5; ++i) tiny.push_back(Point(i, 0, 0));
  const RegistrationResult r = register_pair(GetParam().method, tiny, tiny, Eigen::Isometry3d::Identity(), {});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, "too few points");
}

TEST_P(MethodTest, DisjointCloudsAreNotConverged) {
  const Cloud::Ptr target = testing::synthetic_room(5, 5000);
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.translation() = Eigen::Vector3d(100.0, 0.0, 0.0);
  const Cloud::Ptr source = transformed(*testing::synthetic_room(6, 5000), away);
  const RegistrationResult r = register_pair(GetParam().method, *source, *target, Eigen::Isometry3d::Identity(), {});
  EXPECT_FALSE(r.converged);
  EXPECT_LT(r.inlier_ratio, 0.3);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, MethodTest,
                         ::testing::Values(Case{Method::kIcp, 0.5, 0.05}, Case{Method::kPointToPlaneIcp, 0.1, 0.01},
                                           Case{Method::kNdt, 0.5, 0.05}, Case{Method::kGicp, 0.1, 0.01},
                                           Case{Method::kGicpNative, 0.1, 0.01},
                                           Case{Method::kPointToPlaneNative, 0.1, 0.01}),
                         [](const auto& info) { return to_string(info.param.method); });

TEST(MethodNamesTest, RoundTrip) {
  for (Method m : all_methods()) EXPECT_EQ(method_from_string(to_string(m)), m);
  EXPECT_FALSE(method_from_string("sift").has_value());
}

TEST(RegistrationSettingsTest, RejectsNonsense) {
  RegistrationSettings s;
  s.max_correspondence_distance_m = -1.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.normal_k = 1;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace granary::registration
