#include "granary/scenes/scene_yaml.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../scenes/scene_checks.hpp"
#include "../temp_path.hpp"
#include "granary/core/config_error.hpp"

namespace granary::scenes {
namespace {

TEST(PresetTest, TheCatalogueHasTheIssuePresets) {
  const auto& names = scenes::preset_names();
  for (const char* name : {"warehouse-empty", "warehouse-piles", "warehouse-equipment", "silo", "corridor"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
}

TEST(PresetTest, CompiledPresetsAreTheFilesInTheSourceTree) {
  for (const auto& name : scenes::preset_names()) {
    std::ifstream in(std::string(GRANARY_SOURCE_DIR) + "/scenes/presets/" + name + ".yaml");
    ASSERT_TRUE(in) << name;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, scenes::preset_yaml(name)) << name;
  }
}

class EveryPresetTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPresetTest, BuildsWithConsistentTruthAndTheSameHashTwice) {
  const scenes::SceneSpec spec = preset_scene(GetParam());
  EXPECT_EQ(spec.preset, GetParam());
  const scenes::Scene a = scenes::build_scene(spec);
  scenes::testing::expect_truth_is_consistent(a);
  EXPECT_EQ(a.content_hash(), scenes::build_scene(preset_scene(GetParam())).content_hash());
}

INSTANTIATE_TEST_SUITE_P(Catalogue, EveryPresetTest, ::testing::ValuesIn(scenes::preset_names()), [](const auto& info) {
  std::string n = info.param;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
});

TEST(SceneYamlTest, ASceneFileHoldsTheFieldsOfAnExperimentsSceneBlock) {
  const scenes::SceneSpec spec = parse_scene_yaml("preset: warehouse-piles\nlength_m: 64.0\n", "hall.yaml");
  EXPECT_EQ(spec.kind, scenes::SceneSpec::Kind::kWarehouse);
  EXPECT_DOUBLE_EQ(spec.warehouse.length_m, 64.0);
  EXPECT_EQ(spec.warehouse.roof_shape, scenes::RoofShape::kArched);  // from the preset
  try {
    parse_scene_yaml("preset: silo\nlength_m: 3\n", "hall.yaml");
    FAIL() << "expected a ConfigError";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hall.yaml:2: length_m: is not a known field"), std::string::npos) << e.what();
  }
}

TEST(SceneYamlTest, UnitsAreMetresPerUnit) {
  EXPECT_DOUBLE_EQ(metres_per_unit("cm"), 0.01);
  EXPECT_DOUBLE_EQ(metres_per_unit("ft"), 0.3048);
  EXPECT_EQ(metres_per_unit("yard"), 0.0);
}

TEST(SceneYamlTest, ArgumentsArePresetsSceneFilesOrMeshes) {
  EXPECT_EQ(scene_spec_from_argument("silo").kind, scenes::SceneSpec::Kind::kSilo);
  EXPECT_EQ(scene_spec_from_argument("x/site.stl").kind, scenes::SceneSpec::Kind::kMeshFile);
  try {
    scene_spec_from_argument("barn");
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("barn: expected a preset name (one of corridor"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace granary::scenes
