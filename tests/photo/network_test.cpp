#include "granary/photo/network.hpp"

#include <gtest/gtest.h>

#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"

namespace granary::photo {
namespace {

const scenes::Scene& warehouse() {
  static const scenes::Scene scene = scenes::build_scene(scenes::scene_spec_from_argument("warehouse-equipment"));
  return scene;
}

NetworkSettings small(NetworkPreset preset, double noise_px) {
  NetworkSettings s = preset_settings(preset);
  s.tie_point_count = 60;
  s.check_point_count = 20;
  s.pixel_noise_px = noise_px;
  s.seed = 11;
  return s;
}

TEST(Network, PresetsHaveThePapersImageCountsAndGroundSamples) {
  const sim::RayCaster caster(warehouse());
  const Network close = simulate_network(small(NetworkPreset::kCloseRange, 0.5), caster, warehouse());
  const Network uav = simulate_network(small(NetworkPreset::kUav, 0.5), caster, warehouse());
  EXPECT_EQ(close.T_world_camera.size(), 14u);
  EXPECT_EQ(uav.T_world_camera.size(), 37u);
  EXPECT_NEAR(close.gsd_m, 0.001, 0.0002);
  EXPECT_NEAR(uav.gsd_m, 0.025, 0.003);
}

TEST(Network, EveryTiePointIsSeenInThreeImagesOnItsPlane) {
  const sim::RayCaster caster(warehouse());
  const Network net = simulate_network(small(NetworkPreset::kCloseRange, 0.0), caster, warehouse());
  ASSERT_EQ(net.tie_points.size(), 60u);
  ASSERT_EQ(net.check_points.size(), 20u);
  for (const TiePoint& t : net.tie_points) {
    EXPECT_GE(t.observations.size(), 3u);
    for (const Eigen::Vector3d& q : t.neighbours_truth_m) EXPECT_NEAR(t.normal.dot(q - t.truth_m), 0.0, 1e-9);
    if (t.gross) continue;
    for (const Observation& o : t.observations) {  // noise-free: the true projection
      Eigen::Vector2d px;
      ASSERT_TRUE(true_pixel(net, o.image, t.truth_m, &px));
      EXPECT_NEAR((px - o.pixel).norm(), 0.0, 1e-9);
    }
  }
}

TEST(Network, SameSeedSameNetworkAndAnotherSeedAnother) {
  const sim::RayCaster caster(warehouse());
  const Network a = simulate_network(small(NetworkPreset::kCloseRange, 0.5), caster, warehouse());
  const Network b = simulate_network(small(NetworkPreset::kCloseRange, 0.5), caster, warehouse());
  NetworkSettings other = small(NetworkPreset::kCloseRange, 0.5);
  other.seed = 12;
  const Network c = simulate_network(other, caster, warehouse());
  ASSERT_EQ(a.tie_points.size(), b.tie_points.size());
  for (std::size_t i = 0; i < a.tie_points.size(); ++i) {
    EXPECT_EQ(a.tie_points[i].truth_m, b.tie_points[i].truth_m);
    EXPECT_EQ(a.tie_points[i].observations.back().pixel, b.tie_points[i].observations.back().pixel);
  }
  EXPECT_NE(a.tie_points[0].truth_m, c.tie_points[0].truth_m);
}

TEST(Network, InvalidSettingsNameTheirField) {
  NetworkSettings s = preset_settings(NetworkPreset::kCloseRange);
  s.incidence_limit_deg = 95.0;
  try {
    s.validate();
    FAIL() << "expected a ConfigError";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("tie_points.incidence_limit_deg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace granary::photo
