#include "granary/scenes/scene.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace granary::scenes {
namespace {

// The ray caster keeps a face's plane id in 24 bits, so a scene stops at kMaxPlanes planes, with
// an error rather than ids that would come back wrong in the points.
TEST(SceneTest, PlanesStopAtTheLimitTheRayCasterCanCarry) {
  Scene scene;
  const Plane plane;
  int last = kNoPlane;
  for (int i = 0; i < kMaxPlanes; ++i) last = scene.add_plane(plane);
  EXPECT_EQ(last, kMaxPlanes - 1);
  EXPECT_THROW(scene.add_plane(plane), std::length_error);
  EXPECT_EQ(scene.planes().size(), static_cast<std::size_t>(kMaxPlanes));
}

}  // namespace
}  // namespace granary::scenes
