#include "granary/photo/network_image.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "../temp_path.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"

namespace granary::photo {
namespace {

const scenes::Scene& warehouse() {
  static const scenes::Scene scene = scenes::build_scene(scenes::scene_spec_from_argument("warehouse-equipment"));
  return scene;
}

bool same_pixel(const core::RgbImage& a, const core::RgbImage& b, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * a.width_px + x) * 3;
  return a.rgb[i] == b.rgb[i] && a.rgb[i + 1] == b.rgb[i + 1] && a.rgb[i + 2] == b.rgb[i + 2];
}

TEST(NetworkImage, CamerasAndTiePointsAreDrawnOverTheRenderOfTheScene) {
  PhotoExperiment e = photo_experiment(NetworkPreset::kCloseRange, 41);
  e.network.tie_point_count = 60;
  e.network.check_point_count = 20;
  derive_settings(&e);
  const PhotoOutcome out = run_photo(e, warehouse());
  const core::RgbImage picture = network_image(out, warehouse(), 480);
  const sim::RenderSettings settings = network_view(out.network, 480);
  const core::RgbImage render = sim::render_scene(warehouse(), settings);
  ASSERT_EQ(picture.width_px, render.width_px);
  ASSERT_EQ(picture.height_px, render.height_px);
  const sim::RenderProjection view = sim::render_projection(warehouse(), settings);
  for (const Eigen::Isometry3d& T : out.network.T_world_camera) {
    const Eigen::Vector2d px = view.pixel_of(T.translation());
    ASSERT_TRUE(px.x() >= 0 && px.y() >= 0 && px.x() < picture.width_px && px.y() < picture.height_px);
    EXPECT_FALSE(same_pixel(picture, render, static_cast<int>(px.x()), static_cast<int>(px.y())));
  }
  int changed = 0, scene_pixels = 0;
  for (int y = 0; y < render.height_px; ++y) {
    for (int x = 0; x < render.width_px; ++x) {
      const bool same = same_pixel(picture, render, x, y);
      changed += !same;
      scene_pixels += same && render.rgb[(static_cast<std::size_t>(y) * render.width_px + x) * 3] != 236;
    }
  }
  // 14 camera markers of 7 x 7 and 80 points of 3 x 3 at least change pixels; the scene still shows.
  EXPECT_GT(changed, 14 * 49 / 2);
  EXPECT_GT(scene_pixels, render.width_px * render.height_px / 4);

  const std::filesystem::path png = granary::testing::unique_temp_path("granary_network", ".png");
  core::write_png(png.string(), picture);
  EXPECT_TRUE(core::is_whole_png(png.string()));
  std::filesystem::remove(png);
}

}  // namespace
}  // namespace granary::photo
