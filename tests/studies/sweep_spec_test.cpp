#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "../config_error_of.hpp"
#include "granary/core/units.hpp"
#include "granary/studies/sweep.hpp"
#include "hand_filled_store.hpp"

namespace granary::studies {
namespace {

SweepSpec parsed(const std::string& yaml) { return parse_sweep_spec(yaml, "spec.yaml", "."); }

std::string error_of(const std::string& yaml) {
  return testing::config_error_of([&] { parsed(yaml); });
}

TEST(SweepSpecTest, AGridIsTheProductOfItsAxesTimesItsSeedsCellMajor) {
  const SweepSpec spec = parsed(
      "name: product\nseeds: [4, 8]\n"
      "grid:\n  pipeline.voxel_leaf_m: [0.1, 0.2]\n  initial_error.rotation_sigma_deg: [1.0, 4.0, 8.0]\n");
  EXPECT_EQ(spec.name, "product");
  EXPECT_EQ(spec.seeds, (std::vector<std::uint64_t>{4, 8}));
  EXPECT_EQ(spec.swept_fields, (std::vector<std::string>{"pipeline.voxel_leaf_m", "initial_error.rotation_sigma_deg"}));
  // The first axis varies slowest.
  std::vector<std::string> labels;
  for (const auto& c : spec.cells) labels.push_back(c.label());
  EXPECT_EQ(labels, (std::vector<std::string>{"pipeline.voxel_leaf_m=0.1, initial_error.rotation_sigma_deg=1.0",
                                              "pipeline.voxel_leaf_m=0.1, initial_error.rotation_sigma_deg=4.0",
                                              "pipeline.voxel_leaf_m=0.1, initial_error.rotation_sigma_deg=8.0",
                                              "pipeline.voxel_leaf_m=0.2, initial_error.rotation_sigma_deg=1.0",
                                              "pipeline.voxel_leaf_m=0.2, initial_error.rotation_sigma_deg=4.0",
                                              "pipeline.voxel_leaf_m=0.2, initial_error.rotation_sigma_deg=8.0"}));

  const std::vector<SweepTrial> trials = spec.trials();
  ASSERT_EQ(trials.size(), 12u);  // 2 x 3 cells x 2 seeds
  const double leaf_m[] = {0.1, 0.2};
  const double sigma_deg[] = {1.0, 4.0, 8.0};
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const int cell = static_cast<int>(i / 2);
    const std::uint64_t seed = i % 2 ? 8 : 4;
    EXPECT_EQ(trials[i].key, "c" + std::to_string(cell) + "-s" + std::to_string(seed));
    EXPECT_EQ(trials[i].cell, cell);
    EXPECT_EQ(trials[i].seed, seed);
    EXPECT_EQ(trials[i].config.seed, seed);
    EXPECT_DOUBLE_EQ(trials[i].config.pipeline.voxel_leaf_m, leaf_m[cell / 3]);
    EXPECT_NEAR(core::rad_to_deg(trials[i].config.initial_error.rotation_sigma_rad), sigma_deg[cell % 3], 1e-12);
  }
  // The same spec gives the same trials: the keys are stable across runs.
  const std::vector<SweepTrial> again =
      parsed(
          "name: product\nseeds: [4, 8]\n"
          "grid:\n  pipeline.voxel_leaf_m: [0.1, 0.2]\n  initial_error.rotation_sigma_deg: [1.0, 4.0, 8.0]\n")
          .trials();
  for (std::size_t i = 0; i < trials.size(); ++i) EXPECT_EQ(again[i].key, trials[i].key);
}

TEST(SweepSpecTest, DefaultsAreOneBaseCellSeedOneAndTheSourceFileName) {
  const SweepSpec spec = parse_sweep_spec("experiment: default\n", "studies/plain.yaml", "studies");
  EXPECT_EQ(spec.name, "plain");
  EXPECT_EQ(spec.seeds, std::vector<std::uint64_t>{1});
  ASSERT_EQ(spec.cells.size(), 1u);
  EXPECT_EQ(spec.cells[0].label(), "(base)");
  EXPECT_TRUE(spec.swept_fields.empty());
  EXPECT_EQ(parsed("seeds: 3\n").seeds, (std::vector<std::uint64_t>{1, 2, 3}));
}

TEST(SweepSpecTest, StudiesOfTheDefaultRunGicpNativeUnlessTheyNameTheirMethods) {
  const SweepSpec plain = parse_sweep_spec("experiment: default\n", "studies/plain.yaml", "studies");
  for (const SweepTrial& t : plain.trials()) {
    EXPECT_EQ(t.config.pipeline.methods, std::vector<registration::Method>{registration::Method::kGicpNative});
    EXPECT_EQ(t.config.primary_method, registration::Method::kGicpNative);
  }
  const SweepSpec named = parsed("overrides:\n  pipeline: {methods: [gicp]}\n");
  for (const SweepTrial& t : named.trials()) {
    EXPECT_EQ(t.config.pipeline.methods, std::vector<registration::Method>{registration::Method::kGicp});
    EXPECT_EQ(t.config.primary_method, registration::Method::kGicp);
  }
  // Methods that leave out the default experiment's primary (gicp): the first listed is primary.
  const SweepSpec others = parsed("overrides:\n  pipeline: {methods: [icp, ndt]}\n");
  for (const SweepTrial& t : others.trials()) EXPECT_EQ(t.config.primary_method, registration::Method::kIcp);
  const SweepSpec chosen = parsed("overrides:\n  pipeline: {methods: [icp, ndt], primary_method: ndt}\n");
  for (const SweepTrial& t : chosen.trials()) EXPECT_EQ(t.config.primary_method, registration::Method::kNdt);
}

TEST(SweepSpecTest, OverridesChangeEveryTrialAndKeepTheRest) {
  const SweepSpec spec = parsed(
      "overrides:\n  pipeline: {methods: [gicp], registration: {max_iterations: 7}}\n"
      "grid:\n  pipeline.voxel_leaf_m: [0.2, 0.3]\n");
  for (const SweepTrial& t : spec.trials()) {
    EXPECT_EQ(t.config.pipeline.methods, std::vector<registration::Method>{registration::Method::kGicp});
    EXPECT_EQ(t.config.pipeline.registration.max_iterations, 7);
    EXPECT_EQ(t.config.pipeline.registration.gicp_covariance_k, 30);  // untouched: the default's
    EXPECT_EQ(t.config.pipeline.min_points, 100u);
  }
}

TEST(SweepSpecTest, ANumberSegmentIndexesAListAndAValueMayBeAList) {
  const SweepSpec spec =
      parsed("grid:\n  sensors.1.xyz_m: [[0.5, 0.0, 1.0], [0.9, 0.0, 1.0]]\n  sensors.0.model: [vlp16]\n");
  const std::vector<SweepTrial> trials = spec.trials();
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_NEAR(trials[0].config.rig.sensors[1].T_base_sensor.translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(trials[1].config.rig.sensors[1].T_base_sensor.translation().x(), 0.9, 1e-12);
  EXPECT_EQ(trials[1].config.rig.sensors[1].name, "front");  // the rest of the sensor stays
  EXPECT_EQ(trials[1].config.rig.sensors.size(), 3u);
}

TEST(SweepSpecTest, ARandomSampleIsSeededAndInsideItsRanges) {
  const std::string text =
      "random:\n  samples: 6\n  seed: 7\n  fields:\n"
      "    initial_error.rotation_sigma_deg: {min: 0.5, max: 15.0}\n"
      "    initial_error.translation_sigma_m: {min: 0.01, max: 0.5}\n";
  const SweepSpec spec = parsed(text);
  EXPECT_EQ(spec.swept_fields,
            (std::vector<std::string>{"initial_error.rotation_sigma_deg", "initial_error.translation_sigma_m"}));
  ASSERT_EQ(spec.cells.size(), 6u);
  std::set<double> sigmas;
  for (const SweepCell& c : spec.cells) {
    ASSERT_EQ(c.values.size(), 2u);
    const double rotation_deg = c.values[0].second.as<double>();
    const double translation_m = c.values[1].second.as<double>();
    EXPECT_GT(rotation_deg, 0.5);
    EXPECT_LT(rotation_deg, 15.0);
    EXPECT_GT(translation_m, 0.01);
    EXPECT_LT(translation_m, 0.5);
    sigmas.insert(rotation_deg);
  }
  EXPECT_EQ(sigmas.size(), 6u);
  const std::vector<SweepTrial> trials = spec.trials();
  for (std::size_t i = 0; i < trials.size(); ++i) {
    EXPECT_NEAR(core::rad_to_deg(trials[i].config.initial_error.rotation_sigma_rad),
                spec.cells[i].values[0].second.as<double>(), 1e-9);
  }
  // The same sampling seed gives the same cells; another seed others.
  EXPECT_EQ(parsed(text).fingerprint(), spec.fingerprint());
  std::string reseeded = text;
  reseeded.replace(reseeded.find("seed: 7"), 7, "seed: 8");
  EXPECT_NE(parsed(reseeded).cells[0].label(), spec.cells[0].label());
}

TEST(SweepSpecTest, TheFingerprintFollowsTheTrialsAndNothingElse) {
  const std::string base =
      "name: a\nseeds: 2\noverrides: {pipeline: {methods: [gicp]}}\ngrid: {pipeline.voxel_leaf_m: [0.1, 0.2]}\n";
  const std::string fingerprint = parsed(base).fingerprint();
  EXPECT_EQ(parsed(base).fingerprint(), fingerprint);
  // The same trials written otherwise.
  EXPECT_EQ(parsed("name: b\nseeds: [1, 2]\noverrides: {pipeline: {methods: [gicp]}}\n"
                   "grid:\n  pipeline.voxel_leaf_m: [0.1, 0.2]\n")
                .fingerprint(),
            fingerprint);
  // Other trials.
  EXPECT_NE(parsed("seeds: 3\noverrides: {pipeline: {methods: [gicp]}}\ngrid: {pipeline.voxel_leaf_m: [0.1, 0.2]}\n")
                .fingerprint(),
            fingerprint);
  EXPECT_NE(
      parsed("seeds: 2\noverrides: {pipeline: {methods: [gicp, icp]}}\ngrid: {pipeline.voxel_leaf_m: [0.1, 0.2]}\n")
          .fingerprint(),
      fingerprint);
  EXPECT_NE(parsed("seeds: 2\noverrides: {pipeline: {methods: [gicp]}}\ngrid: {pipeline.voxel_leaf_m: [0.1, 0.3]}\n")
                .fingerprint(),
            fingerprint);
}

TEST(SweepSpecTest, TheExperimentIsAFileBesideTheSpec) {
  testing::ScratchDir scratch;
  std::ofstream(scratch.file("mine.yaml"))
      << "name: mine\npipeline: {voxel_leaf_m: 0.25, methods: [ndt], primary_method: ndt}\n";
  std::ofstream(scratch.file("study.yaml")) << "experiment: mine.yaml\n";
  const SweepSpec spec = load_sweep_spec(scratch.file("study.yaml"));
  EXPECT_EQ(spec.name, "study");
  EXPECT_EQ(spec.source, scratch.file("study.yaml"));
  const std::vector<SweepTrial> trials = spec.trials();
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_DOUBLE_EQ(trials[0].config.pipeline.voxel_leaf_m, 0.25);
  EXPECT_EQ(trials[0].config.pipeline.methods, std::vector<registration::Method>{registration::Method::kNdt});

  std::ofstream(scratch.file("lost.yaml")) << "experiment: nowhere.yaml\n";
  EXPECT_EQ(testing::config_error_of([&] { load_sweep_spec(scratch.file("lost.yaml")); }),
            scratch.file("lost.yaml") +
                ":1: experiment: expected 'default' or a readable experiment file, got 'nowhere.yaml'");
  EXPECT_EQ(testing::config_error_of([&] { load_sweep_spec(scratch.file("none.yaml")); }),
            scratch.file("none.yaml") + ": cannot open the sweep spec");
}

TEST(SweepSpecTest, AnUnknownAxisPathIsRejectedNamingSpecCellAndField) {
  EXPECT_EQ(error_of("grid:\n  pipeline.voxel_leaf: [0.1]\n"),
            "spec.yaml (cell 0: pipeline.voxel_leaf=0.1): pipeline.voxel_leaf: is not a known field");
  EXPECT_EQ(error_of("grid:\n  sensors.5.model: [vlp16]\n"),
            "spec.yaml: sensors.5.model: expected an index below 3 at '5'");
  EXPECT_EQ(error_of("grid:\n  sensors.x.model: [vlp16]\n"),
            "spec.yaml: sensors.x.model: expected a list index at 'x'");
  EXPECT_EQ(error_of("grid:\n  pipeline.methods.x: [gicp]\n"),
            "spec.yaml: pipeline.methods.x: expected a list index at 'x'");
  EXPECT_EQ(error_of("grid:\n  pipeline.voxel_leaf_m.x: [1]\n"),
            "spec.yaml: pipeline.voxel_leaf_m.x: expected a map or a list at 'voxel_leaf_m'");
}

TEST(SweepSpecTest, AMalformedValueIsRejectedNamingSpecCellAndField) {
  // No line number: the cell's experiment is a document the user never saw.
  EXPECT_EQ(
      error_of("grid:\n  pipeline.voxel_leaf_m: [0.1, -1]\n"),
      "spec.yaml (cell 1: pipeline.voxel_leaf_m=-1): pipeline.voxel_leaf_m: expected a positive number, got '-1'");
  EXPECT_EQ(error_of("overrides: {pipeline: {methods: [gcip]}}\n"),
            "spec.yaml (cell 0: (base)): pipeline.methods[0]: expected one of icp, p2plane_icp, ndt, gicp, "
            "gicp_native, p2plane_native, got 'gcip'");
}

TEST(SweepSpecTest, AMalformedSpecIsRejectedNamingTheField) {
  EXPECT_EQ(error_of("grid: [1, 2\n").rfind("spec.yaml:", 0), 0u);
  EXPECT_NE(error_of("grid: [1, 2\n").find("invalid YAML"), std::string::npos);
  EXPECT_EQ(error_of("- 1\n"), "spec.yaml: expected a map with name, experiment, seeds and grid or random");
  EXPECT_EQ(error_of("grdi: {pipeline.voxel_leaf_m: [0.1]}\n"), "spec.yaml:1: grdi: is not a known field");
  EXPECT_EQ(error_of("overrides: [1]\n"), "spec.yaml:1: overrides: expected a map of experiment fields");
  EXPECT_EQ(error_of("seeds: 0\n"), "spec.yaml:1: seeds: expected an integer in [1, 100000], got '0'");
  EXPECT_EQ(error_of("seeds: [1, -2]\n"), "spec.yaml:1: seeds: expected a count or a list of non-negative integers");
  EXPECT_EQ(error_of("seeds: []\n"), "spec.yaml:1: seeds: expected a count or a list of non-negative integers");
  EXPECT_EQ(error_of("grid: [1]\n"), "spec.yaml:1: grid: expected a map of field -> list of values");
  EXPECT_EQ(error_of("grid:\n  pipeline.voxel_leaf_m: []\n"),
            "spec.yaml:1: grid.pipeline.voxel_leaf_m: expected a non-empty list of values");
  EXPECT_EQ(error_of("grid: {pipeline.voxel_leaf_m: [0.1]}\nrandom: {samples: 2}\n"),
            "spec.yaml:2: random: expected either grid or random, not both");
  EXPECT_EQ(error_of("random: {samples: 2}\n"), "spec.yaml:1: random.fields: expected a map of field -> {min, max}");
  EXPECT_EQ(error_of("random: {fields: {seed: {min: 2, max: 2}}}\n"),
            "spec.yaml:1: random.fields.seed.max: expected max > min");
  EXPECT_EQ(error_of("random: {fields: {seed: {min: 1, max: 2, step: 1}}}\n"),
            "spec.yaml:1: random.fields.seed.step: is not a known field");
}

// A swept field that names no place in the experiment (fuzz_sweep's finding: an empty key
// reached the path setter as a path of no segments).
TEST(SweepSpecTest, AnEmptyFieldNameOrSegmentIsRejected) {
  const std::string expected = ": expected a dotted experiment field such as pipeline.voxel_leaf_m, got '";
  EXPECT_EQ(error_of("grid:\n  : [0.1, 0.2]\n"), "spec.yaml:2: grid" + expected + "'");
  EXPECT_EQ(error_of("grid:\n  pipeline..voxel_leaf_m: [0.1]\n"), "spec.yaml:2: grid" + expected + "pipeline..voxel_leaf_m'");
  EXPECT_EQ(error_of("grid:\n  seed.: [1]\n"), "spec.yaml:2: grid" + expected + "seed.'");
  EXPECT_EQ(error_of("random: {fields: {.seed: {min: 1, max: 2}}}\n"),
            "spec.yaml:1: random.fields" + expected + ".seed'");
}

// Two trials with one key would be one stored row: the sweep could never be complete.
TEST(SweepSpecTest, ASeedListedTwiceIsRejected) {
  EXPECT_EQ(error_of("seeds: [1, 2, 1]\n"), "spec.yaml:1: seeds: expected distinct seeds, got 1 twice");
}

// Without `evaluation:` a spec computes every metric, as before the field, and keeps its fingerprint.
TEST(SweepSpecTest, EvaluationDefaultsToEveryMetricAndANarrowerOneIsAnotherStudy) {
  const std::string base = "seeds: 2\ngrid: {pipeline.voxel_leaf_m: [0.1, 0.2]}\n";
  EXPECT_TRUE(parsed(base).evaluation.full());
  const std::string all =
      "evaluation: [pose, point_to_plane, accuracy_bound, planar_consistency, map_quality, fixed_point]\n";
  EXPECT_TRUE(parsed(base + all).evaluation.full());
  EXPECT_EQ(parsed(base + all).fingerprint(), parsed(base).fingerprint());
  const SweepSpec lean = parsed(base + "evaluation: [pose, point_to_plane]\n");
  EXPECT_EQ(lean.evaluation.names(), (std::vector<std::string>{"pose", "point_to_plane"}));
  EXPECT_NE(lean.fingerprint(), parsed(base).fingerprint());
}

TEST(SweepSpecTest, AnEvaluationWithoutPoseOrWithAnUnknownMetricIsRejected) {
  const std::string expected =
      "spec.yaml:1: evaluation: expected a list of metrics out of pose point_to_plane accuracy_bound "
      "planar_consistency map_quality fixed_point";
  EXPECT_EQ(error_of("evaluation: pose\n"), expected);
  EXPECT_EQ(error_of("evaluation: [[pose]]\n"), expected);
  EXPECT_EQ(error_of("evaluation: [point_to_plane]\n"),
            expected + "; the list must hold 'pose' (every results row holds the pose errors)");
  EXPECT_EQ(error_of("evaluation: [pose, bound]\n"), expected + "; unknown metric 'bound'");
}

// Two equal grid values would be two cells of one configuration: the study would count it twice.
TEST(SweepSpecTest, AGridValueListedTwiceIsRejected) {
  EXPECT_EQ(error_of("grid:\n  pipeline.voxel_leaf_m: [0.1, 0.2, 0.1]\n"),
            "spec.yaml:1: grid.pipeline.voxel_leaf_m: expected distinct values, got 0.1 twice");
}

// Comments, key order and spacing of the experiment do not make another sweep.
TEST(SweepSpecTest, TheFingerprintIsOfTheExperimentNotOfHowItsFileIsSpelt) {
  const auto fingerprint = [](const std::string& yaml) { return parse_sweep_spec(yaml, "s.yaml", ".").fingerprint(); };
  EXPECT_EQ(fingerprint("overrides: {seed: 4, pipeline: {voxel_leaf_m: 0.2, methods: [gicp]}}\n"),
            fingerprint("# the same study\noverrides:\n  pipeline:\n    methods: [gicp]   # one method\n"
                        "    voxel_leaf_m: 0.2\n  seed: 4\n"));
}

}  // namespace
}  // namespace granary::studies
