// Study throughput: trials per second of the voxel study (PCL's GICP or the native one, the voxel
// leaves of experiments/sweeps/voxel.yaml from 0.1 m up, one seed) at 1 and 2 jobs, with every
// metric (a spec without `evaluation:`) and with the pose errors only (`evaluation: [pose]`).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "granary/studies/sweep.hpp"

namespace {

using namespace granary;

void BM_VoxelStudy(benchmark::State& state, const std::string& method) {
  const bool pose_only = state.range(1) != 0;
  const std::string text = "name: voxel-bench\nexperiment: default\noverrides:\n  pipeline: {methods: [" + method +
                           "], primary_method: " + method +
                           "}\nseeds: 1\ngrid:\n  pipeline.voxel_leaf_m: [0.1, 0.2, 0.3, 0.5]\n" +
                           std::string(pose_only ? "evaluation: [pose]\n" : "");
  const studies::SweepSpec spec = studies::parse_sweep_spec(text, "<sweep_bench>", ".");
  const std::size_t trials = spec.trials().size();
  studies::SweepOptions options;
  options.jobs = static_cast<int>(state.range(0));
  options.quiet = true;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "granary_sweep_bench";
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(dir);
    state.ResumeTiming();
    const auto s = studies::run_sweep(spec, dir.string(), options);
    benchmark::DoNotOptimize(s.finished);
  }
  std::filesystem::remove_all(dir);
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(trials * state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

#define GRANARY_VOXEL_STUDY(method)                              \
  BENCHMARK_CAPTURE(BM_VoxelStudy, method, std::string(#method)) \
      ->ArgNames({"jobs", "pose_only"})                          \
      ->ArgsProduct({{1, 2}, {0, 1}})                            \
      ->Unit(benchmark::kSecond)                                 \
      ->UseRealTime()                                            \
      ->Iterations(1);

GRANARY_VOXEL_STUDY(gicp)
GRANARY_VOXEL_STUDY(gicp_native)

BENCHMARK_MAIN();
