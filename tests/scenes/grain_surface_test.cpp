#include "granary/scenes/grain_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "granary/core/units.hpp"
#include "scene_checks.hpp"

namespace granary::scenes {
namespace {

using testing::face_points;

// The volume between the tessellated surface and the level: exact for the piecewise-linear mesh.
double volume_above_level(const Scene& scene) {
  double volume = 0.0;
  for (const auto& f : scene.mesh().faces()) {
    const auto v = face_points(scene.mesh(), f);
    const double area_xy = 0.5 * std::abs((v[1] - v[0]).head<2>().x() * (v[2] - v[0]).head<2>().y() -
                                          (v[1] - v[0]).head<2>().y() * (v[2] - v[0]).head<2>().x());
    volume += area_xy * (v[0].z() + v[1].z() + v[2].z()) / 3.0;
  }
  return volume;
}

Scene surface(const GrainSurfaceParams& p, double half_x = 15.0, double half_y = 10.0) {
  Scene scene;
  validate_grain_surface(p, {-half_x, -half_y}, {half_x, half_y});
  add_grain_surface(scene, p, {-half_x, -half_y}, {half_x, half_y});
  return scene;
}

TEST(GrainSurfaceTest, PileVolumeIsTheConeFormula) {
  for (double angle_deg : {25.0, 27.0, 30.0}) {
    GrainSurfaceParams p;
    p.cell_m = 0.25;
    p.piles.push_back({{1.3, -0.7}, 4.0, angle_deg * core::kPi / 180.0});
    const double r = 4.0 / std::tan(angle_deg * core::kPi / 180.0);
    EXPECT_NEAR(p.piles[0].base_radius_m(), r, 1e-12);
    const double cone = core::kPi * r * r * 4.0 / 3.0;
    EXPECT_NEAR(volume_above_level(surface(p)), cone, 0.02 * cone) << angle_deg << " deg";
  }
}

TEST(GrainSurfaceTest, RidgeVolumeIsPrismPlusCone) {
  GrainSurfaceParams p;
  p.cell_m = 0.25;
  const double angle = 27.0 * core::kPi / 180.0;
  p.ridges.push_back({{-6.0, 0.0}, {6.0, 0.0}, 2.0, angle});
  const double r = 2.0 / std::tan(angle);
  const double expected = 12.0 * r * 2.0 + core::kPi * r * r * 2.0 / 3.0;  // triangular prism + two half cones
  EXPECT_NEAR(volume_above_level(surface(p)), expected, 0.02 * expected);
}

TEST(GrainSurfaceTest, LevelledSurfaceIsTheFloorOnOnePlane) {
  GrainSurfaceParams p;
  const Scene scene = surface(p);
  double area = 0.0;
  for (const auto& f : scene.mesh().faces()) {
    area += testing::face_area(scene.mesh(), f);
    EXPECT_EQ(scene.truth(f.idx()).plane_id, 0);
  }
  EXPECT_NEAR(area, 30.0 * 20.0, 1e-9);
  testing::expect_truth_is_consistent(scene);
}

TEST(GrainSurfaceTest, ShapedFacesLeaveThePlaneAndNameTheirPile) {
  GrainSurfaceParams p;
  p.cell_m = 0.5;
  p.piles.push_back({{5.0, 0.0}, 2.0, 0.47});
  const Scene scene = surface(p);
  testing::expect_truth_is_consistent(scene);
  int on_pile = 0;
  for (const auto& f : scene.mesh().faces()) {
    const auto v = face_points(scene.mesh(), f);
    const bool raised = v[0].z() > 0 || v[1].z() > 0 || v[2].z() > 0;
    if (raised) {
      EXPECT_EQ(scene.truth(f.idx()).plane_id, kNoPlane);
      on_pile += scene.truth(f.idx()).instance == 1;
    }
  }
  EXPECT_GT(on_pile, 100);
}

TEST(GrainSurfaceTest, SameSeedSameSurfaceOtherSeedOther) {
  GrainSurfaceParams p;
  p.cell_m = 0.5;
  p.undulation_amplitude_m = 0.2;
  p.seed = 3;
  const std::uint64_t a = surface(p).content_hash();
  EXPECT_EQ(a, surface(p).content_hash());
  p.seed = 4;
  EXPECT_NE(a, surface(p).content_hash());
}

TEST(GrainSurfaceTest, UndulationStaysWithinItsAmplitude) {
  GrainSurfaceParams p;
  p.undulation_amplitude_m = 0.15;
  double lo = 0, hi = 0;
  for (double x = -20; x <= 20; x += 0.37) {
    for (double y = -10; y <= 10; y += 0.41) {
      const double z = grain_height(p, {x, y}).z_m;
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  EXPECT_GE(lo, -0.15);
  EXPECT_LE(hi, 0.15);
  EXPECT_GT(hi - lo, 0.1);  // it does undulate
}

TEST(GrainSurfaceTest, TracksAreRutsOfTheirDepth) {
  GrainSurfaceParams p;
  p.tracks.push_back({{-10.0, 0.0}, {10.0, 0.0}, 1.2, 0.4, 0.08});
  EXPECT_NEAR(grain_height(p, {0.0, 0.6}).z_m, -0.08, 1e-12);
  EXPECT_NEAR(grain_height(p, {0.0, -0.6}).z_m, -0.08, 1e-12);
  EXPECT_EQ(grain_height(p, {0.0, 0.0}).z_m, 0.0);
}

TEST(GrainSurfaceTest, RejectsAnAngleOutsideRepose) {
  GrainSurfaceParams p;
  p.piles.push_back({{0.0, 0.0}, 2.0, 60.0 * core::kPi / 180.0});
  EXPECT_THROW(validate_grain_surface(p, {-10, -10}, {10, 10}), std::invalid_argument);
}

}  // namespace
}  // namespace granary::scenes
