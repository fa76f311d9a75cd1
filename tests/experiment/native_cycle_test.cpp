// The native engine's stop on a limit cycle: near its minimum a few correspondences can take
// turns among two or three sets, each set's minimum leading to the next, so the update never
// falls below the epsilons and the iterations ran to the cap (seen on the default run's
// sparse-dense pair). Started at the truth, where the minimum is nearest, every run must stop
// before the cap, with and without the kernel. Seeds 790-794: no study and no other test uses
// them.
#include <gtest/gtest.h>

#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"

namespace granary::experiment {
namespace {

using registration::Method;

TEST(NativeCycleTest, StartedAtTheTruthEveryNativeRunStopsBeforeTheIterationCap) {
  for (const registration::RobustKernel kernel : {registration::RobustKernel::kNone, registration::RobustKernel::kCauchy}) {
    for (int seed = 790; seed < 795; ++seed) {
      ExperimentConfig config = parse_experiment(default_experiment_yaml(), "<built-in default>");
      config.seed = static_cast<std::uint64_t>(seed);
      config.initial_error.rotation_sigma_rad = 0.0;
      config.initial_error.translation_sigma_m = 0.0;
      config.pipeline.methods = {Method::kGicpNative, Method::kPointToPlaneNative};
      config.primary_method = Method::kGicpNative;
      config.pipeline.registration.native.kernel = kernel;
      EvaluationSet pose_only;
      pose_only.point_to_plane = pose_only.accuracy_bound = pose_only.planar_consistency = false;
      pose_only.map_quality = pose_only.fixed_point = false;
      const int cap = config.pipeline.registration.max_iterations;
      for (const ResultRow& row : run_experiment(config, pose_only).rows) {
        EXPECT_LT(row.registration.result.iterations, cap)
            << "seed " << seed << " kernel " << static_cast<int>(kernel) << " "
            << registration::to_string(row.registration.method) << " " << row.registration.source;
      }
    }
  }
}

}  // namespace
}  // namespace granary::experiment
