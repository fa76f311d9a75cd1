#include "granary/scenes/silo.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "granary/core/units.hpp"
#include "scene_checks.hpp"

namespace granary::scenes {
namespace {

TEST(SiloTest, TruthIsConsistent) { testing::expect_truth_is_consistent(make_silo({})); }

TEST(SiloTest, GrainIsTheInscribedPolygonAndShellHasItsHeight) {
  SiloParams p;
  const Scene scene = make_silo(p);
  double grain = 0.0;
  double top = -1e9;
  double bottom = 1e9;
  for (const auto& f : scene.mesh().faces()) {
    const FaceTruth t = scene.truth(f.idx());
    if (t.semantic == SemanticClass::kGrain) grain += testing::face_area(scene.mesh(), f);
    if (t.semantic == SemanticClass::kWall && t.instance == 0) {
      for (const auto& v : testing::face_points(scene.mesh(), f)) {
        top = std::max(top, v.z());
        bottom = std::min(bottom, v.z());
        EXPECT_NEAR(v.head<2>().norm(), p.radius_m, 1e-9);
      }
    }
  }
  const double n = p.segments;
  EXPECT_NEAR(grain, 0.5 * n * p.radius_m * p.radius_m * std::sin(2 * core::kPi / n), 1e-6);
  EXPECT_DOUBLE_EQ(top, p.wall_height_m);
  EXPECT_DOUBLE_EQ(bottom, -p.depth_below_m);
}

TEST(SiloTest, ShellFacesTheAxisAndRoofFacesDown) {
  const Scene scene = make_silo({});
  for (const auto& f : scene.mesh().faces()) {
    const FaceTruth t = scene.truth(f.idx());
    if (t.plane_id == kNoPlane) continue;
    const Plane& plane = scene.planes()[t.plane_id];
    if (t.semantic == SemanticClass::kWall && t.instance == 0) {
      EXPECT_GT(plane.signed_distance({0, 0, 1}), 0.0);
      EXPECT_NEAR(plane.normal.z(), 0.0, 1e-12);
    }
    if (t.semantic == SemanticClass::kRoof) {
      EXPECT_LT(plane.normal.z(), 0.0);
    }
  }
}

TEST(SiloTest, FillingConeHasTheConeVolume) {
  SiloParams p;
  p.segments = 256;
  p.grain_cell_m = 0.25;
  p.surface_cone_height_m = 3.0;
  const Scene scene = make_silo(p);
  double volume = 0.0;
  for (const auto& f : scene.mesh().faces()) {
    if (scene.truth(f.idx()).semantic != SemanticClass::kGrain) continue;
    const auto v = testing::face_points(scene.mesh(), f);
    const Eigen::Vector3d n = (v[1] - v[0]).cross(v[2] - v[0]);
    volume += 0.5 * std::abs(n.z()) * (v[0].z() + v[1].z() + v[2].z()) / 3.0;
  }
  const double r = 3.0 / std::tan(p.repose_angle_rad);
  const double cone = core::kPi * r * r * 3.0 / 3.0;
  EXPECT_NEAR(volume, cone, 0.02 * cone);
  testing::expect_truth_is_consistent(scene);
}

TEST(SiloTest, RejectsAHopperOutletWiderThanTheSilo) {
  SiloParams p;
  p.outlet_radius_m = 20.0;
  EXPECT_THROW(make_silo(p), std::invalid_argument);
}

}  // namespace
}  // namespace granary::scenes
