// The truth-free verdict on constructed corrections of a synthetic room: right, far off, beyond the
// prior, short of the surfaces' own minimum, on surfaces that leave a direction free, and with
// too little to judge.
#include "granary/registration/convergence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "synthetic_room.hpp"

namespace granary::registration {
namespace {

Eigen::Isometry3d pose(double yaw_deg, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = t;
  return T;
}

struct Room {
  Cloud::Ptr target = testing::synthetic_room(1, 20000);
  Cloud::Ptr source = testing::synthetic_room(2, 5000);  // the same room, other samples: C = identity
  Eigen::Isometry3d T_base_source = pose(0.0, {0.5, 0.0, 1.0});
  Eigen::Isometry3d T_base_target = pose(0.0, {0.0, 0.0, 1.5});
  ConvergenceSettings settings;
  Room() {
    settings.prior_rotation_sigma_rad = 2.0 * M_PI / 180.0;
    settings.prior_translation_sigma_m = 0.05;
  }
  Verdict verdict(const Eigen::Isometry3d& C, ConvergenceEvidence& e, std::string& reason) const {
    e = convergence_evidence(*source, *target, C, T_base_source, T_base_target, settings);
    return judge(e, settings, reason);
  }
};

TEST(ConvergenceTest, TheRightCorrectionIsConverged) {
  const Room room;
  ConvergenceEvidence e;
  std::string reason;
  EXPECT_EQ(room.verdict(Eigen::Isometry3d::Identity(), e, reason), Verdict::kConverged) << reason;
  EXPECT_GT(e.plane_inlier_ratio, 0.9);  // the rest: neighbourhoods that straddle an edge or a corner
  EXPECT_LT(e.plane_residual_median_m, 0.01);
  EXPECT_NEAR(e.prior_chi2, 0.0, 1e-9);
  // At the truth the surfaces' own minimum is where the result is, to well within the points'
  // 5 mm noise (planes that straddle the box's and the pillar's edges lean a little).
  EXPECT_LT(e.refine_rotation_rad, 0.02 * M_PI / 180.0);
  EXPECT_LT(e.refine_translation_m, 0.004);
}

TEST(ConvergenceTest, TheSurfacesOwnMinimumMeasuresAResultLeftShortOfIt) {
  Room room;
  ConvergenceEvidence e;
  std::string reason;
  // 3 cm along x: only the end walls and the pillar see it, so most points still lie on their
  // planes; the refinement finds the 3 cm.
  const Eigen::Isometry3d C = pose(0.0, {0.03, 0.0, 0.0});
  EXPECT_EQ(room.verdict(C, e, reason), Verdict::kConverged) << reason;
  EXPECT_LT(e.plane_residual_median_m, room.settings.plane_inlier_distance_m);
  EXPECT_NEAR(e.refine_translation_m, 0.03, 0.003);
  EXPECT_LT(e.refine_rotation_rad, 0.05 * M_PI / 180.0);
  // The same result, judged at a tolerance tighter than its 3 cm.
  room.settings.max_refine_translation_m = 0.02;
  EXPECT_EQ(room.verdict(C, e, reason), Verdict::kNotConverged);
  EXPECT_EQ(reason, "the surfaces' own minimum lies beyond the tolerance");
}

TEST(ConvergenceTest, SurfacesThatLeaveADirectionFreeAreUnknown) {
  // A floor alone holds height, roll and pitch, but not x, y or yaw: points lie on it wherever
  // the source slides, so nothing can be said.
  auto floor_only = [](unsigned seed, std::size_t points) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    std::normal_distribution<double> noise(0.0, 0.005);
    auto cloud = pcl::make_shared<Cloud>();
    for (std::size_t i = 0; i < points; ++i) {
      cloud->push_back(Point(static_cast<float>(u(rng)), static_cast<float>(u(rng)), static_cast<float>(noise(rng))));
    }
    return cloud;
  };
  Room room;
  room.target = floor_only(1, 20000);
  room.source = floor_only(2, 5000);
  ConvergenceEvidence e;
  std::string reason;
  EXPECT_EQ(room.verdict(pose(2.0, {0.3, -0.2, 0.0}), e, reason), Verdict::kUnknown);
  EXPECT_EQ(reason, "the surfaces leave a direction of the pose unconstrained");
  EXPECT_LT(e.plane_residual_median_m, room.settings.plane_inlier_distance_m);  // the surfaces agree
  EXPECT_TRUE(std::isnan(e.refine_translation_m));
}

TEST(ConvergenceTest, ACorrectionThatLeavesSurfacesApartIsNotConverged) {
  const Room room;
  ConvergenceEvidence e;
  std::string reason;
  // Within the prior (1 deg, 10 cm) but every wall and the floor 10 cm or more off.
  EXPECT_EQ(room.verdict(pose(1.0, {0.1, 0.1, 0.1}), e, reason), Verdict::kNotConverged);
  EXPECT_EQ(reason, "too few source points on the target's surface");
  EXPECT_LT(e.plane_inlier_ratio, room.settings.min_plane_inlier_ratio);
  EXPECT_LT(e.prior_chi2, room.settings.max_prior_chi2);
}

TEST(ConvergenceTest, ACorrectionFarBeyondTheInitialErrorIsNotConverged) {
  const Room room;
  ConvergenceEvidence e;
  std::string reason;
  // A half turn maps this room onto itself nearly: the surfaces agree, the prior does not.
  EXPECT_EQ(room.verdict(pose(180.0, Eigen::Vector3d::Zero()), e, reason), Verdict::kNotConverged);
  EXPECT_EQ(reason, "correction beyond the initial-error prior");
  EXPECT_GT(e.prior_chi2, room.settings.max_prior_chi2);
}

TEST(ConvergenceTest, WithoutAPriorOnlyTheSurfacesJudge) {
  Room room;
  room.settings.prior_rotation_sigma_rad = 0.0;
  room.settings.prior_translation_sigma_m = 0.0;
  ConvergenceEvidence e;
  std::string reason;
  EXPECT_EQ(room.verdict(Eigen::Isometry3d::Identity(), e, reason), Verdict::kConverged);
  EXPECT_TRUE(std::isnan(e.prior_chi2));
}

TEST(ConvergenceTest, TooLittleOverlapIsUnknownNotConverged) {
  const Room room;
  ConvergenceEvidence e;
  std::string reason;
  // Moved 100 m away: no source point has a target point within reach.
  EXPECT_EQ(room.verdict(pose(0.0, {100.0, 0.0, 0.0}), e, reason), Verdict::kNotConverged);  // the prior says no
  Room no_prior;
  no_prior.settings.prior_rotation_sigma_rad = 0.0;
  no_prior.settings.prior_translation_sigma_m = 0.0;
  EXPECT_EQ(no_prior.verdict(pose(0.0, {100.0, 0.0, 0.0}), e, reason), Verdict::kUnknown);
  EXPECT_EQ(e.plane_scored_points, 0u);
}

TEST(ConvergenceTest, SettingsAreValidatedByName) {
  ConvergenceSettings s;
  s.min_plane_inlier_ratio = 1.5;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = ConvergenceSettings{};
  s.plane_inlier_distance_m = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = ConvergenceSettings{};
  s.max_refine_translation_m = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace granary::registration
