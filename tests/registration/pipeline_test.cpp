#include "granary/registration/pipeline.hpp"

#include <gtest/gtest.h>

#include "granary/core/pose.hpp"
#include "synthetic_room.hpp"

namespace granary::registration {
namespace {

TEST(PreprocessTest, CropKeepsExactlyThePointsInsideTheBox) {
  Cloud cloud;
  for (int i = -10; i <= 10; ++i) cloud.push_back(Point(i * 0.5f, 0.0f, 0.0f));
  const std::vector<int> kept = indices_inside(cloud, {{-1.2, -1, -1}, {2.1, 1, 1}});
  EXPECT_EQ(kept, (std::vector<int>{8, 9, 10, 11, 12, 13, 14}));  // x = -1.0 .. 2.0
  // Bounds included: a box ending exactly on a point keeps it.
  EXPECT_EQ(indices_inside(cloud, {{-1.0, -1, -1}, {2.0, 1, 1}}), kept);
}

TEST(PreprocessTest, VoxelGridLeavesOnePointPerOccupiedVoxel) {
  Cloud cloud;
  // A 1 m x 1 m patch sampled every 1 cm, on voxel boundaries' safe side.
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 100; ++j) cloud.push_back(Point(0.005f + 0.01f * i, 0.005f + 0.01f * j, 0.05f));
  }
  EXPECT_EQ(voxel_downsample(cloud, 0.1)->size(), 100u);
  EXPECT_THROW(voxel_downsample(cloud, 0.0), std::invalid_argument);
}

class StarTest : public ::testing::Test {
 protected:
  // Two sensors see the same room; the source's cloud is in its own frame.
  Eigen::Isometry3d T_base_ref_gt = core::make_pose({0.0, 0.0, 1.5}, {0.0, 0.0, 0.0});
  Eigen::Isometry3d T_base_src_gt = core::make_pose({0.5, 0.2, 1.0}, {0.0, 0.1, 0.4});
  Cloud::Ptr room_base = testing::synthetic_room(11, 20000);
  Cloud::Ptr room_base_2 = testing::synthetic_room(12, 20000);

  std::vector<SensorCloud> sensors(const Eigen::Isometry3d& ref_init, const Eigen::Isometry3d& src_init) const {
    return {{"ref", transformed(*room_base, T_base_ref_gt.inverse()), ref_init},
            {"src", transformed(*room_base_2, T_base_src_gt.inverse()), src_init}};
  }
};

TEST_F(StarTest, ComposesTheCorrectionIntoSensorFrameExtrinsics) {
  const Eigen::Isometry3d ref_init = T_base_ref_gt * core::make_pose({0.02, -0.03, 0.01}, {0.01, 0.0, -0.02});
  const Eigen::Isometry3d src_init = T_base_src_gt * core::make_pose({0.05, 0.04, -0.02}, {-0.02, 0.015, 0.03});
  PipelineSettings settings;
  settings.reference = "ref";
  settings.methods = {Method::kGicp};
  const StarResult star = register_star(sensors(ref_init, src_init), settings);
  ASSERT_EQ(star.registrations.size(), 1u);
  const PairRegistration& r = star.registrations[0];
  EXPECT_EQ(r.source, "src");
  EXPECT_EQ(r.target, "ref");
  EXPECT_TRUE(r.result.converged);
  // The relative extrinsic is observable; the reference keeps its initial pose in the base.
  const Eigen::Isometry3d T_ref_src_gt = T_base_ref_gt.inverse() * T_base_src_gt;
  const Eigen::Isometry3d E = T_ref_src_gt.inverse() * r.T_target_source;
  EXPECT_LT(core::rad_to_deg(core::rotation_angle(E.linear())), 0.1);
  EXPECT_LT(E.translation().norm(), 0.01);
  EXPECT_TRUE(r.T_base_source.isApprox(ref_init * r.T_target_source, 1e-9));
}

TEST_F(StarTest, ACropLeavingTooFewPointsNamesThePair) {
  PipelineSettings settings;
  settings.reference = "ref";
  settings.crop = CropMode::kBoxes;
  settings.crop_boxes_base["src"] = {{50, 50, 50}, {51, 51, 51}};  // nowhere near the room
  try {
    register_star(sensors(T_base_ref_gt, T_base_src_gt), settings);
    FAIL() << "expected a PipelineError";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("pair src -> ref"), std::string::npos) << e.what();
  }
}

TEST_F(StarTest, UnknownReferenceIsAnError) {
  PipelineSettings settings;
  settings.reference = "nobody";
  EXPECT_THROW(register_star(sensors(T_base_ref_gt, T_base_src_gt), settings), PipelineError);
}

}  // namespace
}  // namespace granary::registration
