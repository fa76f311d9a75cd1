// An experiment file's scene block: presets with overrides, the older flat fields, mesh paths
// relative to the file, and errors that name the file, line and field.
#include "granary/experiment/experiment.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../config_error_of.hpp"
#include "../temp_path.hpp"
#include "granary/core/config_error.hpp"

namespace granary::experiment {
namespace {

std::string error_of(const std::string& yaml) {
  return granary::testing::config_error_of([&] { parse_experiment(yaml, "test.yaml"); });
}

TEST(ExperimentSceneTest, DefaultExperimentRunsInWarehouseEquipment) {
  const ExperimentConfig c = parse_experiment(default_experiment_yaml(), "<built-in default>");
  EXPECT_EQ(c.scene.preset, "warehouse-equipment");
  EXPECT_EQ(default_experiment().scene.preset, "warehouse-equipment");
  EXPECT_FALSE(c.scene.warehouse.conveyors.empty());
}

TEST(ExperimentSceneTest, FieldsOverrideThePreset) {
  const ExperimentConfig c = parse_experiment("scene:\n  preset: warehouse-piles\n  length_m: 64.0\n", "t.yaml");
  EXPECT_EQ(c.scene.kind, scenes::SceneSpec::Kind::kWarehouse);
  EXPECT_DOUBLE_EQ(c.scene.warehouse.length_m, 64.0);
  EXPECT_EQ(c.scene.warehouse.roof_shape, scenes::RoofShape::kArched);  // from the preset
  EXPECT_EQ(c.scene.warehouse.grain.piles.size(), 2u);
  const ExperimentConfig s = parse_experiment("scene:\n  preset: silo\n  radius_m: 12.0\n", "t.yaml");
  EXPECT_EQ(s.scene.kind, scenes::SceneSpec::Kind::kSilo);
  EXPECT_DOUBLE_EQ(s.scene.silo.radius_m, 12.0);
}

TEST(ExperimentSceneTest, OldStyleWarehouseFieldsStillWork) {
  const ExperimentConfig c = parse_experiment(
      "scene:\n  type: warehouse\n  length_m: 46.0\n  boxes: []\n  ducts:\n    - {start_m: [-5, 0], end_m: [5, 0], "
      "radius_m: 0.2}\n",
      "t.yaml");
  EXPECT_DOUBLE_EQ(c.scene.warehouse.length_m, 46.0);
  EXPECT_TRUE(c.scene.warehouse.boxes.empty());
  EXPECT_EQ(c.scene.warehouse.ducts.size(), 1u);
  // Shrinking the default hall below its equipment is an error naming the equipment.
  EXPECT_NE(error_of("scene:\n  length_m: 30.0\n")
                .find("test.yaml:2: scene.openings.center_m: expected a position on the wall"),
            std::string::npos);
}

TEST(ExperimentSceneTest, ErrorsNameFileAndField) {
  EXPECT_NE(error_of("scene:\n  preset: barn\n").find("test.yaml:2: scene.preset: expected one of corridor, silo"),
            std::string::npos)
      << error_of("scene:\n  preset: barn\n");
  EXPECT_NE(error_of("scene:\n  roof_shape: dome\n").find("scene.roof_shape: expected one of pitched, arched, flat"),
            std::string::npos);
  EXPECT_NE(error_of("scene:\n  preset: silo\n  length_m: 3\n").find("scene.length_m: is not a known field"),
            std::string::npos);
  EXPECT_NE(error_of("scene:\n  grain:\n    piles:\n      - {center_m: [0, 0], height_m: 2, repose_angle_deg: 70}\n")
                .find("scene.grain.piles.repose_angle_deg: expected an angle of repose in [10, 45] deg"),
            std::string::npos);
  EXPECT_NE(error_of("scene:\n  openings:\n    - {wall: up}\n").find("scene.openings[0].wall: expected one of south"),
            std::string::npos);
  EXPECT_NE(error_of("scene:\n  path: /nonexistent/site.ply\n").find("test.yaml:2: scene.path: expected an existing"),
            std::string::npos);
  EXPECT_NE(error_of("scene:\n  preset: silo\n  path: x.ply\n").find("scene.path: expected either preset or path"),
            std::string::npos);
}

TEST(ExperimentSceneTest, MeshPathsAreRelativeToTheExperimentFile) {
  namespace fs = std::filesystem;
  const fs::path dir = granary::testing::unique_temp_path("granary_scene_yaml");
  fs::create_directories(dir);
  std::ofstream(dir / "room.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  std::ofstream(dir / "exp.yaml") << "scene:\n  path: room.off\n  unit: cm\n  up_axis: y\n";
  const ExperimentConfig c = load_experiment((dir / "exp.yaml").string());
  EXPECT_EQ(c.scene.kind, scenes::SceneSpec::Kind::kMeshFile);
  EXPECT_EQ(fs::path(c.scene.mesh.path), dir / "room.off");
  EXPECT_DOUBLE_EQ(c.scene.mesh.unit_scale_m, 0.01);
  EXPECT_EQ(c.scene.mesh.up_axis, scenes::UpAxis::kY);
  EXPECT_NE(error_of("scene:\n  path: " + (dir / "room.off").string() + "\n  unit: yard\n")
                .find("scene.unit: expected one of m, dm, cm, mm, in, ft"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace granary::experiment
