// End to end in every preset, from a file that names only the preset: the robot stands at the
// preset's robot_xyz_m, the default rig is simulated, registered by GICP and scored. The corridor
// may register badly (that is its purpose); every preset must give finite results.
#include <gtest/gtest.h>

#include <cmath>

#include "granary/core/pose.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/experiment/report.hpp"
#include "granary/scenes/scene_yaml.hpp"

namespace granary::experiment {
namespace {

struct PresetCase {
  std::string preset;
  Eigen::Vector3d robot_xyz_m;  // the preset's robot position (docs/scenes.md)
};

void PrintTo(const PresetCase& c, std::ostream* os) { *os << c.preset; }

class PresetExperimentTest : public ::testing::TestWithParam<PresetCase> {};

TEST_P(PresetExperimentTest, SimulatesRegistersAndReportsFiniteResults) {
  const PresetCase& pc = GetParam();
  ExperimentConfig config = parse_experiment(
      "scene: {preset: " + pc.preset + "}\nseed: 3\npipeline: {methods: [gicp], primary_method: gicp}\n",
      "preset.yaml");
  EXPECT_TRUE(config.T_world_base.translation().isApprox(pc.robot_xyz_m))
      << config.T_world_base.translation().transpose();
  EXPECT_TRUE(config.T_world_base.linear().isIdentity());
  const ExperimentOutcome o = run_experiment(config);

  ASSERT_EQ(o.rows.size(), 2u);
  for (const auto& s : o.sensors) EXPECT_GT(s.scan.size(), 1000u) << s.mount.name;
  for (const auto& row : o.rows) {
    EXPECT_TRUE(std::isfinite(row.error.rotation_deg())) << row.registration.source;
    EXPECT_TRUE(std::isfinite(row.error.translation_m)) << row.registration.source;
    EXPECT_TRUE(std::isfinite(row.point_to_plane.symmetric.mean_m)) << row.registration.source;
    EXPECT_GT(row.registration.source_points, 0u) << row.registration.source;
  }
  const nlohmann::json report = report_json(o);
  ASSERT_EQ(report["results"].size(), 2u);
  for (const auto& r : report["results"]) EXPECT_TRUE(r["rotation_error_deg"].is_number()) << r.dump();
}

INSTANTIATE_TEST_SUITE_P(Presets, PresetExperimentTest,
                         ::testing::Values(PresetCase{"warehouse-empty", {6.0, -2.0, 0.0}},
                                           PresetCase{"warehouse-piles", {6.0, -2.0, 0.0}},
                                           PresetCase{"warehouse-equipment", {6.0, -2.0, 0.0}},
                                           PresetCase{"silo", {0.0, 0.0, 0.0}},
                                           PresetCase{"corridor", {0.0, 0.0, 0.0}}),
                         [](const auto& info) {
                           std::string n = info.param.preset;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace granary::experiment
