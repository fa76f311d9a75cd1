#include "granary/photo/photo_yaml.hpp"

#include <gtest/gtest.h>

#include "granary/core/config_error.hpp"

namespace granary::photo {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    photo_experiment_from_yaml(yaml, "p.yaml");
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PhotoYaml, ThePresetAndItsFieldsAreRead) {
  const PhotoExperiment e = photo_experiment_from_yaml(
      "preset: uav\nseed: 5\ntie_points: {count: 50, pixel_noise_px: 0.2}\nfine: {max_rounds: 3}\n", "p.yaml");
  EXPECT_EQ(e.network.preset, NetworkPreset::kUav);
  EXPECT_EQ(e.network.image_count, 37);
  EXPECT_EQ(e.network.seed, 5u);
  EXPECT_EQ(e.network.tie_point_count, 50);
  EXPECT_DOUBLE_EQ(e.fine.pixel_sigma_px, 0.2);  // the fine weights follow the network's noise
  EXPECT_EQ(e.fine.max_rounds, 3);
}

TEST(PhotoYaml, InvalidInputNamesFileLineAndField) {
  EXPECT_EQ(error_of("preset: drone\n"), "p.yaml:1: preset: expected close-range or uav, got 'drone'");
  EXPECT_NE(error_of("tie_points:\n  gross_fraction: 0.7\n").find("p.yaml:2: tie_points.gross_fraction"),
            std::string::npos);
  EXPECT_NE(error_of("network: {image_cnt: 3}\n").find("network.image_cnt"), std::string::npos);
}

}  // namespace
}  // namespace granary::photo
