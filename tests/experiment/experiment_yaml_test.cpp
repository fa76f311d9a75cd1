#include <gtest/gtest.h>

#include <fstream>

#include "../config_error_of.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/pose.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/pipeline_config.hpp"

namespace granary::experiment {
namespace {

std::string error_of(const std::string& yaml) {
  return granary::testing::config_error_of([&] { parse_experiment(yaml, "test.yaml"); });
}

TEST(ExperimentYamlTest, ShippedDefaultMatchesTheBuiltInDefaults) {
  std::ifstream in(std::string(GRANARY_SOURCE_DIR) + "/experiments/default.yaml");
  ASSERT_TRUE(in);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, default_experiment_yaml());  // the compiled-in copy is the file

  const ExperimentConfig parsed = parse_experiment(text, "default.yaml");
  const ExperimentConfig code = default_experiment();
  EXPECT_EQ(parsed.name, "default");
  EXPECT_TRUE(parsed.T_world_base.isApprox(code.T_world_base, 1e-12));
  ASSERT_EQ(parsed.rig.sensors.size(), code.rig.sensors.size());
  for (std::size_t i = 0; i < code.rig.sensors.size(); ++i) {
    EXPECT_EQ(parsed.rig.sensors[i].name, code.rig.sensors[i].name);
    EXPECT_EQ(parsed.rig.sensors[i].model.name, code.rig.sensors[i].model.name);
    EXPECT_TRUE(parsed.rig.sensors[i].T_base_sensor.isApprox(code.rig.sensors[i].T_base_sensor, 1e-12));
    EXPECT_NEAR(parsed.rig.sensors[i].window.min_rad, code.rig.sensors[i].window.min_rad, 1e-12);
  }
  EXPECT_EQ(parsed.motion.velocity_mps, code.motion.velocity_mps);
  EXPECT_EQ(parsed.motion.yaw_rate_radps, code.motion.yaw_rate_radps);
  EXPECT_EQ(parsed.deskew, code.deskew);
  EXPECT_EQ(parsed.pipeline.reference, code.pipeline.reference);
  EXPECT_EQ(parsed.pipeline.crop, code.pipeline.crop);
  EXPECT_DOUBLE_EQ(parsed.pipeline.min_overlap_ratio, code.pipeline.min_overlap_ratio);
  EXPECT_DOUBLE_EQ(parsed.pipeline.footprint.angular_margin_rad, code.pipeline.footprint.angular_margin_rad);
  EXPECT_EQ(parsed.pipeline.methods, code.pipeline.methods);
  EXPECT_EQ(parsed.pipeline.crop_boxes_base.size(), code.pipeline.crop_boxes_base.size());
  EXPECT_EQ(parsed.pipeline.crop_boxes_base.at("rear").max_m, code.pipeline.crop_boxes_base.at("rear").max_m);
  EXPECT_EQ(parsed.pipeline.registration.gicp_covariance_k, code.pipeline.registration.gicp_covariance_k);
  EXPECT_EQ(parsed.pipeline.registration.max_iterations, code.pipeline.registration.max_iterations);
  EXPECT_DOUBLE_EQ(parsed.pipeline.voxel_leaf_m, code.pipeline.voxel_leaf_m);
  EXPECT_DOUBLE_EQ(parsed.initial_error.rotation_sigma_rad, code.initial_error.rotation_sigma_rad);
  EXPECT_EQ(parsed.scene.warehouse.boxes.size(), code.scene.warehouse.boxes.size());
  EXPECT_EQ(parsed.scene.warehouse.boxes[0].size_m, code.scene.warehouse.boxes[0].size_m);
  EXPECT_EQ(parsed.point_to_plane.k, code.point_to_plane.k);
  EXPECT_DOUBLE_EQ(parsed.planar_consistency.ransac_distance_m, code.planar_consistency.ransac_distance_m);
  EXPECT_EQ(parsed.planar_consistency.min_plane_points, code.planar_consistency.min_plane_points);
  EXPECT_DOUBLE_EQ(parsed.map_quality.radius_m, code.map_quality.radius_m);
  EXPECT_DOUBLE_EQ(parsed.map_quality.voxel_leaf_m, code.map_quality.voxel_leaf_m);
  EXPECT_EQ(parsed.map_quality.max_query_points, code.map_quality.max_query_points);
  EXPECT_DOUBLE_EQ(parsed.accuracy_bound.min_incidence_cos, code.accuracy_bound.min_incidence_cos);
  EXPECT_DOUBLE_EQ(parsed.accuracy_bound.degeneracy_ratio, code.accuracy_bound.degeneracy_ratio);
}

TEST(ExperimentYamlTest, EvaluationSettingsAreReadAndChecked) {
  const ExperimentConfig c = parse_experiment(
      "evaluation:\n  map_radius_m: 0.5\n  bound_min_incidence_cos: 0.1\n  plane_min_points: 80\n", "test.yaml");
  EXPECT_DOUBLE_EQ(c.map_quality.radius_m, 0.5);
  EXPECT_DOUBLE_EQ(c.accuracy_bound.min_incidence_cos, 0.1);
  EXPECT_EQ(c.planar_consistency.min_plane_points, 80u);
  EXPECT_NE(
      error_of("evaluation:\n  bound_min_incidence_cos: 2\n").find("test.yaml:2: evaluation.bound_min_incidence_cos"),
      std::string::npos)
      << error_of("evaluation:\n  bound_min_incidence_cos: 2\n");
  EXPECT_NE(error_of("evaluation:\n  map_radius_m: 0\n").find("evaluation.map_radius_m: expected a positive number"),
            std::string::npos);
}

TEST(ExperimentYamlTest, EmptyFileTakesEveryDefault) {
  EXPECT_NE(error_of(""), "");  // an empty document is not an experiment
  const ExperimentConfig c = parse_experiment("seed: 9\n", "test.yaml");
  EXPECT_EQ(c.seed, 9u);
  EXPECT_EQ(c.rig.sensors.size(), 3u);
  EXPECT_EQ(c.pipeline.reference, "auto");
  EXPECT_EQ(c.pipeline.crop, registration::CropMode::kBoxes);
}

TEST(ExperimentYamlTest, MalformedYamlNamesFileAndLine) {
  const std::string e = error_of("name: x\npipeline: [unclosed\n");
  EXPECT_EQ(e.rfind("test.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("invalid YAML"), std::string::npos) << e;
}

TEST(ExperimentYamlTest, WrongTypeNamesTheField) {
  const std::string e = error_of("pipeline:\n  voxel_leaf_m: abc\n");
  EXPECT_NE(e.find("test.yaml:2: pipeline.voxel_leaf_m: expected a finite number, got 'abc'"), std::string::npos) << e;
}

TEST(ExperimentYamlTest, OutOfRangeNamesTheField) {
  EXPECT_NE(error_of("pipeline:\n  voxel_leaf_m: -0.1\n").find("pipeline.voxel_leaf_m: expected a positive number"),
            std::string::npos);
  EXPECT_NE(
      error_of("pipeline:\n  registration:\n    max_iterations: 0\n").find("pipeline.registration.max_iterations"),
      std::string::npos);
  EXPECT_NE(error_of("scene:\n  ridge_height_m: 2.0\n").find("scene.ridge_height_m"), std::string::npos);
}

TEST(ExperimentYamlTest, TheVerdictsPriorAndToleranceAreTheRunsNotTheExperiments) {
  // granary run sets them from initial_error and evaluation.success_*: written here they are
  // refused, not silently replaced.
  std::string e = error_of("pipeline:\n  registration:\n    convergence: {max_refine_rotation_deg: 0.3}\n");
  EXPECT_NE(e.find("pipeline.registration.convergence.max_refine_rotation_deg: expected no value in an "
                   "experiment: granary run sets it from evaluation.success_*"),
            std::string::npos)
      << e;
  e = error_of("pipeline:\n  registration:\n    convergence: {prior_rotation_sigma_deg: 2}\n");
  EXPECT_NE(e.find("convergence.prior_rotation_sigma_deg: expected no value in an experiment: granary run sets it "
                   "from initial_error"),
            std::string::npos)
      << e;
  // Still checked as values first, as in a pipeline file.
  e = error_of("pipeline:\n  registration:\n    convergence: {max_refine_translation_m: 0}\n");
  EXPECT_NE(e.find("pipeline.registration.convergence.max_refine_translation_m: expected a positive number"),
            std::string::npos)
      << e;
  // A pipeline file for granary register, which has no truth to take them from, sets them.
  const PipelineConfig p = parse_pipeline_config(
      "registration:\n  convergence: {max_refine_rotation_deg: 0.3, max_refine_translation_m: 0.02, "
      "prior_rotation_sigma_deg: 2}\n",
      "p.yaml");
  EXPECT_NEAR(p.settings.registration.convergence.max_refine_rotation_rad, core::deg_to_rad(0.3), 1e-15);
  EXPECT_DOUBLE_EQ(p.settings.registration.convergence.max_refine_translation_m, 0.02);
  EXPECT_NEAR(p.settings.registration.convergence.prior_rotation_sigma_rad, core::deg_to_rad(2.0), 1e-15);
  // The rest of the verdict's settings stay the experiment's.
  const ExperimentConfig c =
      parse_experiment("pipeline:\n  registration:\n    convergence: {plane_inlier_distance_m: 0.025}\n", "a.yaml");
  EXPECT_DOUBLE_EQ(c.pipeline.registration.convergence.plane_inlier_distance_m, 0.025);
}

TEST(ExperimentYamlTest, UnknownFieldIsRejected) {
  const std::string e = error_of("pipeline:\n  voxel_leaf: 0.2\n");
  EXPECT_NE(e.find("pipeline.voxel_leaf: is not a known field"), std::string::npos) << e;
  EXPECT_NE(error_of("seeds: 3\n").find("seeds: is not a known field"), std::string::npos);
}

TEST(ExperimentYamlTest, SensorsAreChecked) {
  EXPECT_NE(error_of("sensors:\n  - {name: a, model: vlp16}\n  - {name: b, model: hdl99}\n")
                .find("sensors[1].model: expected one of"),
            std::string::npos);
  EXPECT_NE(
      error_of("sensors:\n  - {name: a, model: vlp16}\n  - {name: a, model: vlp16}\n").find("unique sensor names"),
      std::string::npos);
  EXPECT_NE(error_of("sensors:\n  - {name: base_link, model: vlp16}\n  - {name: a, model: vlp16}\n")
                .find("sensors[0].name: expected a name other than the base frame 'base_link'"),
            std::string::npos);
  EXPECT_NE(
      error_of("pipeline:\n  reference: side\n")
          .find("pipeline.reference: expected auto, by-density or one of the sensors (top, front, rear), got 'side'"),
      std::string::npos);
  EXPECT_NE(error_of("pipeline:\n  methods: [gicp, sift]\n").find("pipeline.methods[1]: expected one of"),
            std::string::npos);
  EXPECT_NE(error_of("pipeline:\n  crop_boxes:\n    side: {min_m: [0, 0, 0], max_m: [1, 1, 1]}\n")
                .find("pipeline.crop_boxes"),
            std::string::npos);
}

TEST(ExperimentYamlTest, FieldsOverrideTheDefaults) {
  const ExperimentConfig c = parse_experiment(
      "robot: {xyz_m: [1, 2, 0], rpy_deg: [0, 0, 90]}\n"
      "initial_error: {rotation_sigma_deg: 0.5, translation_sigma_m: 0.01}\n"
      "sensors:\n"
      "  - {name: a, model: vlp16, xyz_m: [0, 0, 2], range_noise_sigma_m: 0.0}\n"
      "  - {name: b, model: rs16, rpy_deg: [0, 0, 180], azimuth_window_deg: [-90, 90]}\n"
      "pipeline: {reference: b, methods: [gicp], crop_boxes: {}}\n",
      "test.yaml");
  EXPECT_TRUE(c.T_world_base.translation().isApprox(Eigen::Vector3d(1, 2, 0)));
  EXPECT_NEAR(core::rpy_of(c.T_world_base.linear()).z(), core::kPi / 2, 1e-12);
  EXPECT_NEAR(c.initial_error.rotation_sigma_rad, core::deg_to_rad(0.5), 1e-15);
  EXPECT_EQ(c.rig.sensors[0].model.physics.range_noise_sigma_m, 0.0);
  EXPECT_EQ(c.rig.sensors[1].model.name, "rs16");
  EXPECT_NEAR(c.rig.sensors[1].window.max_rad, core::kPi / 2, 1e-12);
  EXPECT_EQ(c.pipeline.reference, "b");
  EXPECT_TRUE(c.pipeline.crop_boxes_base.empty());
  EXPECT_EQ(c.pipeline.crop, registration::CropMode::kAuto);  // no boxes: the automatic region
  EXPECT_EQ(c.pipeline.methods.size(), 1u);
}

TEST(ExperimentYamlTest, TheRobotStandsWhereTheSceneSaysUnlessTheFileSays) {
  EXPECT_TRUE(parse_experiment("scene: {preset: silo}\n", "a.yaml").T_world_base.translation().isZero());
  const ExperimentConfig own = parse_experiment("scene: {preset: silo}\nrobot: {xyz_m: [1, 2, 0]}\n", "b.yaml");
  EXPECT_TRUE(own.T_world_base.translation().isApprox(Eigen::Vector3d(1, 2, 0)));
  const ExperimentConfig moved = parse_experiment("scene: {preset: silo, robot_xyz_m: [-3, 1, 0]}\n", "c.yaml");
  EXPECT_TRUE(moved.T_world_base.translation().isApprox(Eigen::Vector3d(-3, 1, 0)));
  EXPECT_TRUE(parse_experiment("seed: 2\n", "d.yaml").T_world_base.translation().isApprox(Eigen::Vector3d(6, -2, 0)));
  EXPECT_THROW(parse_experiment("scene: {preset: silo, robot_xyz_m: [1, 2]}\n", "e.yaml"), core::ConfigError);
}

TEST(ExperimentYamlTest, CropModesAreChecked) {
  EXPECT_NE(error_of("pipeline:\n  crop: box\n").find("pipeline.crop: expected boxes, auto or none, got 'box'"),
            std::string::npos);
  EXPECT_NE(error_of("sensors:\n  - {name: a, model: vlp16}\n  - {name: b, model: rs16}\npipeline: {crop: boxes}\n")
                .find("pipeline.crop: expected crop_boxes for crop: boxes"),
            std::string::npos);
  EXPECT_NE(error_of("pipeline:\n  overlap: {angular_margin_deg: 60}\n").find("pipeline.overlap.angular_margin_deg"),
            std::string::npos);
  EXPECT_EQ(parse_experiment("pipeline: {crop: none}\n", "test.yaml").pipeline.crop, registration::CropMode::kNone);
  EXPECT_EQ(parse_experiment("pipeline: {reference: by-density}\n", "test.yaml").pipeline.reference, "by-density");
}

TEST(ExperimentYamlTest, MissingFileNamesTheFile) {
  try {
    load_experiment("/nonexistent/granary.yaml");
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/granary.yaml: cannot open the experiment file");
  }
}

}  // namespace
}  // namespace granary::experiment
