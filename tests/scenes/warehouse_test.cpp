#include "granary/scenes/warehouse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "granary/core/units.hpp"
#include "scene_checks.hpp"

namespace granary::scenes {
namespace {

Eigen::Vector3d point(const Mesh& mesh, Mesh::VertexHandle v) {
  const auto& p = mesh.point(v);
  return {p[0], p[1], p[2]};
}

double face_area(const Mesh& mesh, Mesh::FaceHandle f) {
  std::vector<Eigen::Vector3d> v;
  for (auto vh : mesh.fv_range(f)) v.push_back(point(mesh, vh));
  return 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
}

class WarehouseTest : public ::testing::Test {
 protected:
  WarehouseParams params;
  Scene scene = make_warehouse(params);
};

TEST_F(WarehouseTest, EveryFaceHasAClass) {
  ASSERT_GT(scene.num_faces(), 0u);
  for (std::size_t f = 0; f < scene.num_faces(); ++f) {
    EXPECT_NE(scene.truth(static_cast<int>(f)).semantic, SemanticClass::kUnknown) << "face " << f;
  }
}

TEST_F(WarehouseTest, PlaneIdsOnlyOnFacesLyingOnTheirPlane) {
  const Mesh& mesh = scene.mesh();
  int planar = 0;
  for (const auto& f : mesh.faces()) {
    const FaceTruth t = scene.truth(f.idx());
    if (t.plane_id == kNoPlane) continue;
    ++planar;
    ASSERT_LT(t.plane_id, static_cast<int>(scene.planes().size()));
    const Plane& plane = scene.planes()[t.plane_id];
    EXPECT_NEAR(plane.normal.norm(), 1.0, 1e-12);
    for (auto v : mesh.fv_range(f)) EXPECT_LT(std::abs(plane.signed_distance(point(mesh, v))), 1e-3);
  }
  EXPECT_GT(planar, 0);
}

TEST_F(WarehouseTest, GrainAreaIsTheHallFloor) {
  double grain = 0.0;
  for (const auto& f : scene.mesh().faces()) {
    if (scene.truth(f.idx()).semantic == SemanticClass::kGrain) grain += face_area(scene.mesh(), f);
  }
  EXPECT_NEAR(grain, params.length_m * params.width_m, 1e-6);
}

TEST_F(WarehouseTest, WallsReachTheEavesAndGablesTheRidge) {
  const Mesh& mesh = scene.mesh();
  double side_top = 0.0;
  double gable_top = 0.0;
  for (const auto& f : mesh.faces()) {
    const FaceTruth t = scene.truth(f.idx());
    if (t.semantic != SemanticClass::kWall) continue;
    for (auto v : mesh.fv_range(f)) {
      const double z = point(mesh, v).z();
      (t.instance < 2 ? side_top : gable_top) = std::max(t.instance < 2 ? side_top : gable_top, z);
    }
  }
  EXPECT_DOUBLE_EQ(side_top, params.eave_height_m);
  EXPECT_DOUBLE_EQ(gable_top, params.ridge_height_m);
}

TEST_F(WarehouseTest, RoofPlanesFaceDownAtThePitch) {
  const double pitch = std::atan2(params.ridge_height_m - params.eave_height_m, params.width_m / 2);
  int roofs = 0;
  std::set<int> seen;
  for (const auto& f : scene.mesh().faces()) {
    const FaceTruth t = scene.truth(f.idx());
    if (t.semantic != SemanticClass::kRoof || !seen.insert(t.plane_id).second) continue;
    ++roofs;
    const Eigen::Vector3d n = scene.planes()[t.plane_id].normal;
    EXPECT_LT(n.z(), 0.0);                        // seen from inside the hall
    EXPECT_NEAR(std::acos(-n.z()), pitch, 1e-9);  // tilted from the horizontal by the pitch
    EXPECT_NEAR(n.x(), 0.0, 1e-12);
  }
  EXPECT_EQ(roofs, 2);
}

TEST_F(WarehouseTest, WallPlanesFaceIntoTheHall) {
  std::set<int> seen;
  for (const auto& f : scene.mesh().faces()) {
    const FaceTruth t = scene.truth(f.idx());
    if (t.semantic != SemanticClass::kWall || !seen.insert(t.plane_id).second) continue;
    // The hall's centre at mid height is on the visible side of every wall.
    EXPECT_GT(scene.planes()[t.plane_id].signed_distance({0, 0, 1}), 0.0) << "wall " << t.instance;
  }
  EXPECT_EQ(seen.size(), 4u);
}

TEST_F(WarehouseTest, HasColumnsAndEquipmentInstances) {
  std::set<int> columns;
  std::set<int> equipment;
  for (std::size_t f = 0; f < scene.num_faces(); ++f) {
    const FaceTruth t = scene.truth(static_cast<int>(f));
    if (t.semantic == SemanticClass::kColumn) columns.insert(t.instance);
    if (t.semantic == SemanticClass::kEquipment) equipment.insert(t.instance);
  }
  EXPECT_EQ(columns.size(), 2u * 5u);  // 48 m hall, 8 m spacing: 5 per side
  EXPECT_EQ(equipment.size(), params.boxes.size() + params.ducts.size());
}

TEST(WarehouseParamsTest, RejectsARidgeBelowTheEaves) {
  WarehouseParams p;
  p.ridge_height_m = p.eave_height_m - 1.0;
  EXPECT_THROW(make_warehouse(p), std::invalid_argument);
}

TEST(WarehouseParamsTest, RejectsEquipmentOutsideTheHall) {
  WarehouseParams p;
  p.boxes.push_back({{100.0, 0.0, 0.0}, {1.0, 1.0, 1.0}});
  EXPECT_THROW(make_warehouse(p), std::invalid_argument);
}

TEST(WarehouseParamsTest, SameParametersGiveTheSameMesh) {
  const Scene a = make_warehouse({});
  const Scene b = make_warehouse({});
  ASSERT_EQ(a.mesh().n_vertices(), b.mesh().n_vertices());
  for (const auto& v : a.mesh().vertices()) {
    EXPECT_EQ(a.mesh().point(v), b.mesh().point(b.mesh().vertex_handle(v.idx())));
  }
}

// Every feature at once, as in the cluttered preset.
WarehouseParams cluttered() {
  WarehouseParams p;
  p.truss_spacing_m = 6.0;
  p.purlins_per_side = 3;
  p.interior_column_rows = 1;
  p.openings = {{WallSide::kEast, OpeningKind::kDoor, 0.0, 0.0, 4.0, 4.5},
                {WallSide::kNorth, OpeningKind::kWindow, 5.0, 5.0, 2.0, 1.0},
                {WallSide::kSouth, OpeningKind::kVent, -3.0, 6.0, 1.0, 0.5}};
  p.conveyors = {{{-12.0, 9.0, 1.2}, {-2.0, 9.0, 4.0}, 0.8}};
  p.ladders = {{WallSide::kSouth, 12.0, 7.0, 0.5}, {WallSide::kWest, 2.0, 6.0, 0.5}};
  p.lights = {{{0.0, -5.0, 7.3}, {0.6, 0.3, 0.15}}};
  p.pipes = {{{-22.0, 11.4, 6.5}, {22.0, 11.4, 6.5}, 0.15}};
  p.walkways = {{WallSide::kNorth, -20.0, 0.0, 4.5, 1.0}, {WallSide::kEast, -5.0, 5.0, 4.0, 1.0}};
  return p;
}

double class_area(const Scene& scene, SemanticClass c, int instance = -1) {
  double area = 0.0;
  for (const auto& f : scene.mesh().faces()) {
    const FaceTruth t = scene.truth(f.idx());
    if (t.semantic == c && (instance < 0 || t.instance == instance)) area += face_area(scene.mesh(), f);
  }
  return area;
}

TEST(WarehouseFeaturesTest, EveryFeatureKeepsTheTruthConsistent) {
  for (RoofShape shape : {RoofShape::kPitched, RoofShape::kArched, RoofShape::kFlat}) {
    WarehouseParams p = cluttered();
    p.roof_shape = shape;
    if (shape == RoofShape::kFlat) p.ridge_height_m = p.eave_height_m;
    SCOPED_TRACE(to_string(shape));
    testing::expect_truth_is_consistent(make_warehouse(p));
  }
}

TEST(WarehouseFeaturesTest, OpeningsCutTheirAreaOutOfTheWall) {
  const WarehouseParams p = cluttered();
  const Scene scene = make_warehouse(p);
  const double pitch_area = 0.5 * p.width_m * (p.ridge_height_m - p.eave_height_m);
  EXPECT_NEAR(class_area(scene, SemanticClass::kWall, static_cast<int>(WallSide::kEast)),
              p.width_m * p.eave_height_m + pitch_area - 4.0 * 4.5, 1e-9);
  EXPECT_NEAR(class_area(scene, SemanticClass::kWall, static_cast<int>(WallSide::kNorth)),
              p.length_m * p.eave_height_m - 2.0 * 1.0, 1e-9);
  EXPECT_NEAR(class_area(scene, SemanticClass::kWall, static_cast<int>(WallSide::kWest)),
              p.width_m * p.eave_height_m + pitch_area, 1e-9);
  // The door's panel and reveals (0.15 m deep): panel + 2 jambs + head + sill.
  EXPECT_NEAR(class_area(scene, SemanticClass::kOpening, 0), 4.0 * 4.5 + 0.15 * (2 * 4.5 + 2 * 4.0), 1e-9);
  // The window is a hole: reveals only.
  EXPECT_NEAR(class_area(scene, SemanticClass::kOpening, 1), 0.25 * (2 * 1.0 + 2 * 2.0), 1e-9);
}

TEST(WarehouseFeaturesTest, ArchedRoofFacetsFaceTheArcCentre) {
  WarehouseParams p;
  p.roof_shape = RoofShape::kArched;
  p.ridge_height_m = 13.0;
  p.roof_segments = 10;
  const Scene scene = make_warehouse(p);
  const double hy = p.width_m / 2, rise = p.ridge_height_m - p.eave_height_m;
  const double radius = (hy * hy + rise * rise) / (2 * rise);
  const Eigen::Vector2d centre(0.0, p.ridge_height_m - radius);  // (y, z)
  std::set<int> seen;
  double top = 0.0;
  for (const auto& f : scene.mesh().faces()) {
    const FaceTruth t = scene.truth(f.idx());
    if (t.semantic != SemanticClass::kRoof) continue;
    for (const auto& v : testing::face_points(scene.mesh(), f)) {
      top = std::max(top, v.z());
      EXPECT_NEAR((Eigen::Vector2d(v.y(), v.z()) - centre).norm(), radius, 1e-9);
    }
    if (!seen.insert(t.plane_id).second) continue;
    const Plane& plane = scene.planes()[t.plane_id];
    // A chord's normal points from the chord's middle to the circle's centre.
    const auto v = testing::face_points(scene.mesh(), f);
    const Eigen::Vector3d mid = (v[0] + v[1] + v[2]) / 3.0;
    const Eigen::Vector2d towards = (centre - Eigen::Vector2d(mid.y(), mid.z())).normalized();
    EXPECT_NEAR(plane.normal.x(), 0.0, 1e-12);
    EXPECT_GT(plane.normal.y() * towards.x() + plane.normal.z() * towards.y(), std::cos(core::kPi / p.roof_segments));
  }
  EXPECT_EQ(seen.size(), 10u);
  EXPECT_NEAR(top, p.ridge_height_m, 1e-9);
}

TEST(WarehouseFeaturesTest, TrussesPurlinsAndLaddersAreStructure) {
  const WarehouseParams p = cluttered();
  const Scene scene = make_warehouse(p);
  std::set<int> structure;
  for (std::size_t f = 0; f < scene.num_faces(); ++f) {
    const FaceTruth t = scene.truth(static_cast<int>(f));
    if (t.semantic == SemanticClass::kStructure) structure.insert(t.instance);
  }
  // 7 trusses (48 m, 6 m apart), 6 purlins, 2 ladders, 2 walkways.
  EXPECT_EQ(structure.size(), 7u + 6u + 2u + 2u);
  // Nothing pokes through the roof or the walls.
  const Eigen::AlignedBox3d box = scene.bounds();
  EXPECT_NEAR(box.max().z(), p.ridge_height_m, 1e-9);
  EXPECT_NEAR(box.max().x(), p.length_m / 2 + 0.15, 1e-9);  // the east door's recess
  EXPECT_NEAR(box.max().y(), p.width_m / 2 + 0.25, 1e-9);   // the north window's reveal
  EXPECT_NEAR(box.min().y(), -p.width_m / 2 - 0.10, 1e-9);  // the south vent's recess
  WarehouseParams arched = p;
  arched.roof_shape = RoofShape::kArched;
  arched.openings.clear();
  const Eigen::AlignedBox3d a = make_warehouse(arched).bounds();
  EXPECT_NEAR(a.max().y(), p.width_m / 2, 1e-9);
  EXPECT_NEAR(a.min().y(), -p.width_m / 2, 1e-9);
  EXPECT_NEAR(a.max().z(), p.ridge_height_m, 1e-9);
}

TEST(WarehouseFeaturesTest, NoColumnsWhenTheSpacingIsZero) {
  WarehouseParams p;
  p.column_spacing_m = 0.0;
  const Scene scene = make_warehouse(p);
  for (std::size_t f = 0; f < scene.num_faces(); ++f) {
    EXPECT_NE(scene.truth(static_cast<int>(f)).semantic, SemanticClass::kColumn);
  }
}

TEST(WarehouseFeaturesTest, RejectsOverlappingOpeningsAndLaddersOffTheWall) {
  WarehouseParams p;
  p.openings = {{WallSide::kSouth, OpeningKind::kDoor, 0.0, 0.0, 4.0, 4.0},
                {WallSide::kSouth, OpeningKind::kWindow, 1.0, 2.0, 2.0, 1.0}};
  EXPECT_THROW(make_warehouse(p), std::invalid_argument);
  WarehouseParams q;
  q.ladders = {{WallSide::kEast, 30.0, 5.0, 0.5}};
  EXPECT_THROW(make_warehouse(q), std::invalid_argument);
}

}  // namespace
}  // namespace granary::scenes
