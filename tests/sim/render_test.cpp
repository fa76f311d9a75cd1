#include "granary/sim/render.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "../temp_path.hpp"
#include "granary/scenes/mesh_file.hpp"
#include "granary/scenes/scene_yaml.hpp"
#include "granary/scenes/silo.hpp"
#include "granary/scenes/warehouse.hpp"
#include "granary/sim/embree_scene.hpp"

namespace granary::sim {
namespace {

namespace fs = std::filesystem;

std::array<std::uint8_t, 3> pixel(const core::RgbImage& im, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * im.width_px + x) * 3;
  return {im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]};
}

// A shaded class colour is the class colour scaled by one factor in (0, 1].
bool is_shade_of(const std::array<std::uint8_t, 3>& rgb, scenes::SemanticClass c) {
  const auto base = scenes::class_colour(c);
  const double f = static_cast<double>(rgb[0]) / base[0];
  for (int k = 0; k < 3; ++k) {
    if (std::abs(rgb[k] - f * base[k]) > 1.5) return false;
  }
  return f > 0.3 && f <= 1.0;
}

// A hall with nothing standing in it, so that the middle of a view shows grain or wall.
scenes::Scene empty_hall() {
  scenes::WarehouseParams p;
  p.boxes.clear();
  p.ducts.clear();
  p.column_spacing_m = 0;
  return scenes::make_warehouse(p);
}

TEST(RenderTest, TopViewOfAHallLooksThroughTheRoofAtTheGrain) {
  const core::RgbImage im = render_scene(empty_hall(), {View::kTop, 200, 100, {}});
  ASSERT_EQ(im.rgb.size(), 200u * 100u * 3u);
  EXPECT_TRUE(is_shade_of(pixel(im, 100, 50), scenes::SemanticClass::kGrain));
  EXPECT_TRUE(is_shade_of(pixel(im, 100, 30), scenes::SemanticClass::kGrain));
  const auto corner = pixel(im, 0, 0);  // the margin is background
  EXPECT_EQ(corner[0], 236);
}

TEST(RenderTest, SideViewShowsTheFarWallThroughTheNearOne) {
  const core::RgbImage im = render_scene(empty_hall(), {View::kSide, 200, 100, {}});
  EXPECT_TRUE(is_shade_of(pixel(im, 100, 50), scenes::SemanticClass::kWall));
}

TEST(RenderTest, SameSceneSameImage) {
  const scenes::Scene scene = scenes::make_silo({});
  const core::RgbImage a = render_scene(scene, {View::kIso, 120, 80, {}});
  const core::RgbImage b = render_scene(scene, {View::kIso, 120, 80, {}});
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST(RenderTest, AFramedTopViewMapsWorldPointsByItsScale) {
  RenderSettings s{View::kTop, 200, 100, {}};
  s.frame = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 5, 1));
  const RenderProjection view = render_projection(empty_hall(), s);
  EXPECT_NEAR(view.metres_per_px, 1.06 * 0.05, 1e-9);  // 10 m over 200 px, with the margin
  const Eigen::Vector2d c = view.pixel_of(Eigen::Vector3d(5, 2.5, 0));
  EXPECT_NEAR(c.x(), 100.0, 1e-9);
  EXPECT_NEAR(c.y(), 50.0, 1e-9);
  const Eigen::Vector2d east = view.pixel_of(Eigen::Vector3d(6, 2.5, 0.3)) - c;  // height does not move it
  const Eigen::Vector2d north = view.pixel_of(Eigen::Vector3d(5, 3.5, 0)) - c;
  EXPECT_NEAR(east.x(), 1.0 / view.metres_per_px, 1e-9);
  EXPECT_NEAR(east.y(), 0.0, 1e-9);
  EXPECT_NEAR(north.y(), -1.0 / view.metres_per_px, 1e-9);  // image rows run south
  EXPECT_NE(render_scene(empty_hall(), s).rgb, render_scene(empty_hall(), {View::kTop, 200, 100, {}}).rgb);
}

TEST(RenderTest, RejectsAnAbsurdSize) {
  EXPECT_THROW(render_scene(scenes::make_silo({}), {View::kTop, 4, 4, {}}), std::invalid_argument);
}

TEST(RenderTest, WritesAPngAndNamesAFileItCannotWrite) {
  const fs::path png = granary::testing::unique_temp_path("granary_render", ".png");
  core::write_png(png.string(), render_scene(scenes::make_silo({}), {View::kTop, 32, 32, {}}));
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  fs::remove(png);
  try {
    core::write_png("/nonexistent/dir/x.png", render_scene(scenes::make_silo({}), {View::kTop, 32, 32, {}}));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.png"), std::string::npos);
  }
}

// A repaired user mesh (NaN vertex, degenerate, duplicate and sliver faces) is safe to cast into.
TEST(RenderTest, RayCasterTakesARepairedUserMesh) {
  const fs::path obj = granary::testing::unique_temp_path("granary_render_bad", ".obj");
  std::ofstream(obj) << "v 0 0 0\nv 10 0 0\nv 0 10 0\nv nan 1 1\nv 5 5 1e-12\nv 1e6 0 0\nv 0 0 5\n"
                        "f 1 2 3\nf 1 2 4\nf 1 2 5\nf 1 2 3\nf 1 6 7\nf 2 3 7\n";
  scenes::MeshFileOptions o;
  o.path = obj.string();
  const scenes::LoadedMesh m = scenes::load_mesh_file(o);
  fs::remove(obj);
  const RayCaster caster(m.scene);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    Ray ray;
    ray.origin = Eigen::Vector3f(2.0f, 2.0f, 3.0f);
    const double a = 0.0031 * i * 7.0, b = -1.5 + 3.0 * i / 2000.0;
    ray.direction = Eigen::Vector3f(std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b));
    const RayHit h = caster.cast(ray);
    if (!h.hit) continue;
    ++hits;
    ASSERT_TRUE(std::isfinite(h.range_m));
    ASSERT_GE(h.face, 0);
    ASSERT_LT(h.face, static_cast<int>(m.scene.num_faces()));
    ASSERT_TRUE(h.normal.allFinite());
  }
  EXPECT_GT(hits, 100);
  EXPECT_NO_THROW(render_scene(m.scene, {View::kIso, 64, 64, {}}));
}

class EveryPresetRenderTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPresetRenderTest, RendersFromEveryView) {
  const scenes::Scene scene = scenes::build_scene(scenes::preset_scene(GetParam()));
  for (sim::View view : {sim::View::kTop, sim::View::kSide, sim::View::kIso}) {
    const core::RgbImage im = sim::render_scene(scene, {view, 96, 60, {}});
    std::size_t drawn = 0;
    for (std::size_t i = 0; i < im.rgb.size(); i += 3) drawn += im.rgb[i] != 236 || im.rgb[i + 1] != 238;
    // The scene fills a good part of the frame (the long corridor seen from the side least).
    EXPECT_GT(drawn, im.rgb.size() / 3 / 20) << sim::to_string(view);
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, EveryPresetRenderTest, ::testing::ValuesIn(scenes::preset_names()),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace granary::sim
