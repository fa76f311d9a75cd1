// gicp_native started at the truth: how far its objective's bias moves it, with the default
// experiment's neighbourhood (grown across rings) and Cauchy kernel against the k nearest
// without a kernel (the default before). Seeds 780-789: no study and no other test uses them;
// the settings were chosen on seeds 1000-1009 (docs/registration.md#the-covariance-neighbourhood)
// and the bounds below were fixed from seeds 760-779 before these seeds were run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "granary/core/units.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"

namespace granary::experiment {
namespace {

using registration::Method;

struct Drift {
  double rotation_deg = 0.0;
  double translation_m = 0.0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// The built-in experiments/default.yaml, which `granary run` runs.
ExperimentConfig default_yaml() { return parse_experiment(default_experiment_yaml(), "<built-in default>"); }

// The medians over both pairs of ten seeds.
Drift median_drift(const registration::NativeSettings& native) {
  std::vector<double> rotation, translation;
  EvaluationSet pose_only;
  pose_only.point_to_plane = pose_only.accuracy_bound = pose_only.planar_consistency = pose_only.map_quality = false;
  pose_only.fixed_point = false;  // started at the truth, the run's own error is the drift
  for (int seed = 780; seed < 790; ++seed) {
    ExperimentConfig config = default_yaml();
    config.seed = static_cast<std::uint64_t>(seed);
    config.initial_error.rotation_sigma_rad = 0.0;
    config.initial_error.translation_sigma_m = 0.0;
    config.pipeline.methods = {Method::kGicpNative};
    config.primary_method = Method::kGicpNative;
    config.pipeline.registration.native = native;
    for (const auto& row : run_experiment(config, pose_only).rows) {
      rotation.push_back(row.error.rotation_deg());
      translation.push_back(row.error.translation_m);
    }
  }
  return {median(rotation), median(translation)};
}

TEST(NativeDriftTest, NeighbourhoodsAcrossRingsAndACauchyKernelHalveTheDrift) {
  const registration::NativeSettings chosen = default_yaml().pipeline.registration.native;
  ASSERT_EQ(chosen.neighbourhood, registration::CovarianceNeighbourhood::kSpanning);
  ASSERT_EQ(chosen.kernel, registration::RobustKernel::kCauchy);
  registration::NativeSettings before = chosen;
  before.neighbourhood = registration::CovarianceNeighbourhood::kNearestK;
  before.kernel = registration::RobustKernel::kNone;
  const Drift now = median_drift(chosen);
  const Drift then = median_drift(before);
  std::printf("median drift: %.4f deg / %.4f m, before %.4f deg / %.4f m\n", now.rotation_deg, now.translation_m,
              then.rotation_deg, then.translation_m);
  EXPECT_LT(now.translation_m, 0.006);
  EXPECT_LT(now.rotation_deg, 0.05);
  EXPECT_LT(now.translation_m, 0.5 * then.translation_m);
  EXPECT_LT(now.rotation_deg, 0.5 * then.rotation_deg);
}

}  // namespace
}  // namespace granary::experiment
