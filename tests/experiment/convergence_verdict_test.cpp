// The truth-free converged flag as a classifier of success against truth, in the paper's regime
// (initial error 5 deg / 0.2 m per axis, the paper's four methods) on held-back seeds 200-209,
// which no study and no other test uses; the flag's settings were chosen on seeds >= 1000
// (docs/metrics.md#convergence-verdict). It asserts issue 16's precision >= 90 % and
// recall >= 80 %.
#include <gtest/gtest.h>

#include <cstdio>

#include "granary/core/units.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"

namespace granary::experiment {
namespace {

using registration::Method;

TEST(ConvergenceVerdictTest, MostFlaggedResultsSucceedAndMostSuccessesAreFlaggedInThePaperRegime) {
  std::size_t flagged = 0, successes = 0, both = 0, results = 0;
  EvaluationSet pose_only;
  pose_only.point_to_plane = pose_only.accuracy_bound = pose_only.planar_consistency = pose_only.map_quality = false;
  for (int seed = 200; seed < 210; ++seed) {
    ExperimentConfig config = default_experiment();
    config.seed = static_cast<std::uint64_t>(seed);
    config.initial_error.rotation_sigma_rad = core::deg_to_rad(5.0);
    config.initial_error.translation_sigma_m = 0.2;
    config.pipeline.methods = {Method::kIcp, Method::kPointToPlaneIcp, Method::kNdt, Method::kGicp};
    const ExperimentOutcome o = run_experiment(config, pose_only);
    for (const auto& row : o.rows) {
      const bool flag = row.registration.result.converged;
      ++results;
      flagged += flag;
      successes += row.success;
      both += flag && row.success;
    }
  }
  ASSERT_EQ(results, 80u);
  ASSERT_GT(flagged, 0u);
  ASSERT_GT(successes, 0u);
  const double precision = static_cast<double>(both) / static_cast<double>(flagged);
  const double recall = static_cast<double>(both) / static_cast<double>(successes);
  std::printf("flagged %zu, successes %zu, both %zu: precision %.3f, recall %.3f\n", flagged, successes, both,
              precision, recall);
  EXPECT_GE(precision, 0.9);
  EXPECT_GE(recall, 0.8);
  // Both classes occur: a flag that always says yes (or no) could not pass on these seeds.
  EXPECT_LT(successes, results);
  EXPECT_LT(flagged, results);
}

}  // namespace
}  // namespace granary::experiment
