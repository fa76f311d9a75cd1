// Registration speed per method on the default experiment's two pairs (after crop and
// downsampling), the figure the paper's time column reports.
#include <benchmark/benchmark.h>

#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"

namespace {

using namespace granary;

const experiment::ExperimentOutcome& outcome() {
  static const experiment::ExperimentOutcome o = [] {
    experiment::ExperimentConfig c = experiment::default_experiment();
    c.pipeline.methods = {registration::Method::kGicp};
    return experiment::run_experiment(c);
  }();
  return o;
}

void BM_Register(benchmark::State& state, registration::Method method, const std::string& source) {
  const registration::PreparedPair* pair = nullptr;
  for (const auto& p : outcome().star.pairs) {
    if (p.source == source) pair = &p;
  }
  const registration::RegistrationSettings settings = outcome().config.pipeline.registration;
  for (auto _ : state) {
    const auto r = registration::register_pair(method, *pair->source_base, *pair->target_base,
                                               Eigen::Isometry3d::Identity(), settings);
    benchmark::DoNotOptimize(r.T_target_source);
  }
  state.counters["source_points"] = static_cast<double>(pair->source_base->size());
  state.counters["target_points"] = static_cast<double>(pair->target_base->size());
}

}  // namespace

#define GRANARY_REGISTER_BENCH(method, tag)                                                       \
  BENCHMARK_CAPTURE(BM_Register, tag##_front, registration::Method::method, std::string("front")) \
      ->Unit(benchmark::kMillisecond)                                                             \
      ->UseRealTime();                                                                            \
  BENCHMARK_CAPTURE(BM_Register, tag##_rear, registration::Method::method, std::string("rear"))   \
      ->Unit(benchmark::kMillisecond)                                                             \
      ->UseRealTime();

GRANARY_REGISTER_BENCH(kIcp, icp)
GRANARY_REGISTER_BENCH(kPointToPlaneIcp, p2plane_icp)
GRANARY_REGISTER_BENCH(kNdt, ndt)
GRANARY_REGISTER_BENCH(kGicp, gicp)

BENCHMARK_MAIN();
