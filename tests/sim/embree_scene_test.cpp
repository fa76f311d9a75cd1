#include "granary/sim/embree_scene.hpp"

#include <gtest/gtest.h>

#include "granary/scenes/warehouse.hpp"

namespace granary::sim {
namespace {

class RayCasterTest : public ::testing::Test {
 protected:
  scenes::WarehouseParams params;
  scenes::Scene scene = scenes::make_warehouse(params);
  RayCaster caster{scene};
};

TEST_F(RayCasterTest, RayAlongTheHallHitsTheEndWallAtTheAnalyticRange) {
  Ray ray;
  ray.origin = {3.0f, -5.0f, 4.0f};  // clear of columns, equipment and the duct
  ray.direction = {1.0f, 0.0f, 0.0f};
  const RayHit hit = caster.cast(ray);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.range_m, params.length_m / 2 - 3.0, 1e-4);
  const scenes::FaceTruth truth = scene.truth(hit.face);
  EXPECT_EQ(truth.semantic, scenes::SemanticClass::kWall);
  ASSERT_NE(truth.plane_id, scenes::kNoPlane);
  EXPECT_TRUE(scene.planes()[truth.plane_id].normal.isApprox(-Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_TRUE(hit.normal.isApprox(-Eigen::Vector3d::UnitX(), 1e-6));
}

TEST_F(RayCasterTest, ObliqueRayHitsTheSideWallAtTheAnalyticRange) {
  Ray ray;
  ray.origin = {2.0f, 0.0f, 1.0f};
  const Eigen::Vector3f d = Eigen::Vector3f(1.5f, -2.0f, 1.0f).normalized();  // between two columns
  ray.direction = d;
  const RayHit hit = caster.cast(ray);
  ASSERT_TRUE(hit.hit);
  // The wall y = -width/2 is reached after (width/2) / |d_y|.
  EXPECT_NEAR(hit.range_m, (params.width_m / 2) / std::abs(d.y()), 1e-4);
  EXPECT_EQ(scene.truth(hit.face).semantic, scenes::SemanticClass::kWall);
}

TEST_F(RayCasterTest, UpwardRayHitsThePitchedRoof) {
  Ray ray;
  ray.origin = {1.0f, 6.0f, 1.0f};
  ray.direction = {0.0f, 0.0f, 1.0f};
  const RayHit hit = caster.cast(ray);
  ASSERT_TRUE(hit.hit);
  const double roof_z =
      params.eave_height_m + (params.ridge_height_m - params.eave_height_m) * (1.0 - 6.0 / (params.width_m / 2));
  EXPECT_NEAR(hit.range_m, roof_z - 1.0, 1e-4);
  EXPECT_EQ(scene.truth(hit.face).semantic, scenes::SemanticClass::kRoof);
}

TEST_F(RayCasterTest, RayLeavingTheHallMisses) {
  Ray ray;
  ray.origin = {0.0f, 0.0f, 50.0f};  // above the roof, pointing up
  ray.direction = {0.0f, 0.0f, 1.0f};
  EXPECT_FALSE(caster.cast(ray).hit);
}

TEST_F(RayCasterTest, RangeLimitStopsTheRay) {
  Ray ray;
  ray.origin = {3.0f, -5.0f, 4.0f};
  ray.direction = {1.0f, 0.0f, 0.0f};
  ray.far_m = 5.0f;
  EXPECT_FALSE(caster.cast(ray).hit);
}

TEST_F(RayCasterTest, BatchCastMatchesSingleCasts) {
  std::vector<Ray> rays;
  for (int i = 0; i < 5000; ++i) {
    Ray r;
    r.origin = {0.0f, 0.0f, 2.0f};
    const float a = 0.00125f * i;
    r.direction = Eigen::Vector3f(std::cos(a), std::sin(a), -0.1f + 0.00004f * i).normalized();
    rays.push_back(r);
  }
  std::vector<RayHit> hits;
  caster.cast(rays, hits);
  ASSERT_EQ(hits.size(), rays.size());
  for (std::size_t i = 0; i < rays.size(); i += 97) {
    const RayHit single = caster.cast(rays[i]);
    EXPECT_EQ(single.hit, hits[i].hit);
    // Packet and single-ray kernels may split a tie on a shared edge differently: same surface.
    EXPECT_EQ(scene.truth(single.face).plane_id, scene.truth(hits[i].face).plane_id);
    EXPECT_NEAR(single.range_m, hits[i].range_m, 1e-5 * single.range_m);
  }
}

// One word holds both: the plane id over its whole range (none, 0, the last a scene may have)
// and every class.
TEST(FaceRecordTest, KeepsPlaneIdAndLabelOverTheirWholeRange) {
  for (const int plane_id : {scenes::kNoPlane, 0, 1, 4095, scenes::kMaxPlanes - 1}) {
    for (const scenes::SemanticClass c : scenes::all_semantic_classes()) {
      const FaceRecord f = FaceRecord::of(plane_id, c);
      EXPECT_EQ(f.plane_id(), plane_id);
      EXPECT_EQ(f.label(), static_cast<std::uint16_t>(c));
    }
  }
}

// The caster's records carry each face's truth.
TEST_F(RayCasterTest, FaceRecordsCarryTheSceneTruth) {
  ASSERT_EQ(caster.faces().size(), scene.num_faces());
  int with_plane = 0;
  for (std::size_t f = 0; f < scene.num_faces(); ++f) {
    const scenes::FaceTruth truth = scene.truth(static_cast<int>(f));
    EXPECT_EQ(caster.faces()[f].plane_id(), truth.plane_id) << f;
    EXPECT_EQ(caster.faces()[f].label(), static_cast<std::uint16_t>(truth.semantic)) << f;
    with_plane += truth.plane_id != scenes::kNoPlane;
  }
  EXPECT_GT(with_plane, 0);
}

TEST(EmbreeDeviceTest, ErrorsSurfaceAsExceptions) {
  EmbreeDevice device;
  RTCGeometry bad = rtcNewGeometry(device.get(), static_cast<RTCGeometryType>(9999));
  EXPECT_EQ(bad, nullptr);
  EXPECT_THROW(device.throw_if_error("test"), EmbreeError);
  EXPECT_NO_THROW(device.throw_if_error("after the error was reported"));
}

TEST(EmbreeDeviceTest, EmptySceneIsRejected) {
  const scenes::Scene empty;
  EXPECT_THROW(RayCaster{empty}, EmbreeError);
}

}  // namespace
}  // namespace granary::sim
