// The native model cache: one model per pair and objective, handed out again only for the same
// clouds and for settings that would build it, and registrations through it equal to those
// without it.
#include "granary/registration/native_model.hpp"

#include <gtest/gtest.h>

#include "granary/core/pose.hpp"
#include "granary/registration/cloud.hpp"
#include "synthetic_room.hpp"

namespace granary::registration {
namespace {

struct Pair {
  Cloud::Ptr source, target;
};

Pair room_clouds() {
  const Eigen::Isometry3d T_target_source =
      core::make_pose({0.1, -0.05, 0.03}, {core::deg_to_rad(1.0), 0.0, core::deg_to_rad(2.0)});
  return {transformed(*testing::synthetic_room(31, 4000), T_target_source.inverse()), testing::synthetic_room(32, 4000)};
}

TEST(NativeModelCacheTest, AModelIsSharedOnlyWhereItWouldBeBuiltTheSame) {
  const Pair pair = room_clouds();
  RegistrationSettings settings;
  NativeModelCache cache;
  const auto gicp = cache.model(NativeObjective::kGicp, *pair.source, *pair.target, settings);
  EXPECT_EQ(cache.model(NativeObjective::kGicp, *pair.source, *pair.target, settings), gicp);
  // Another objective, its own model.
  const auto p2plane = cache.model(NativeObjective::kPointToPlane, *pair.source, *pair.target, settings);
  EXPECT_NE(p2plane.get(), gicp.get());
  EXPECT_EQ(cache.model(NativeObjective::kPointToPlane, *pair.source, *pair.target, settings), p2plane);
  // Other neighbourhoods or other clouds: a fresh model, and the kept one stays.
  RegistrationSettings wider = settings;
  wider.native.covariance_k = 45;
  const auto other_k = cache.model(NativeObjective::kGicp, *pair.source, *pair.target, wider);
  EXPECT_NE(other_k, gicp);
  EXPECT_TRUE(other_k->built_for(NativeObjective::kGicp, wider));
  EXPECT_FALSE(other_k->built_for(NativeObjective::kGicp, settings));
  const Pair again = room_clouds();  // equal points, other clouds
  EXPECT_NE(cache.model(NativeObjective::kGicp, *again.source, *again.target, settings), gicp);
  EXPECT_EQ(cache.model(NativeObjective::kGicp, *pair.source, *pair.target, settings), gicp);
  // What the engine's run does not read does not matter: the kernel, the iterations.
  RegistrationSettings kernel = settings;
  kernel.native.kernel = RobustKernel::kCauchy;
  kernel.max_iterations = 7;
  EXPECT_EQ(cache.model(NativeObjective::kGicp, *pair.source, *pair.target, kernel), gicp);
}

TEST(NativeModelCacheTest, RegistrationsThroughTheCacheEqualThoseWithout) {
  const Pair pair = room_clouds();
  RegistrationSettings settings;
  NativeModelCache cache;
  for (Method method : {Method::kGicpNative, Method::kPointToPlaneNative}) {
    for (const Eigen::Isometry3d& start :
         {Eigen::Isometry3d::Identity(), core::make_pose({0.1, -0.05, 0.03}, {0.0, 0.0, core::deg_to_rad(2.0)})}) {
      const RegistrationResult alone = register_pair(method, *pair.source, *pair.target, start, settings);
      const RegistrationResult cached = register_pair(method, *pair.source, *pair.target, start, settings, &cache);
      EXPECT_EQ(cached.T_target_source.matrix(), alone.T_target_source.matrix()) << to_string(method);
      EXPECT_EQ(cached.iterations, alone.iterations);
      ASSERT_TRUE(cached.hessian && alone.hessian);
      EXPECT_EQ(*cached.hessian, *alone.hessian);
    }
  }
}

}  // namespace
}  // namespace granary::registration
