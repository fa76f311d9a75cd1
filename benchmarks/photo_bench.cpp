// Fine registration speed: the 40-image network with 10,000 tie points (a close-range
// arc against its terrestrial scan), and one with 1,000, registered from the coarse start on 1
// and 2 threads (fine.threads); the network, the cloud and the coarse start are built once,
// outside the timing.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "granary/photo/photo_experiment.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"

namespace {

using namespace granary;

struct BenchNetwork {
  photo::PhotoExperiment experiment;
  photo::Network network;
  std::unique_ptr<photo::CloudPlanes> cloud;
  photo::NetworkEstimate coarse;
};

const BenchNetwork& bench_network(int tie_points) {
  static std::map<int, std::unique_ptr<BenchNetwork>> built;
  std::unique_ptr<BenchNetwork>& b = built[tie_points];
  if (b) return *b;
  b = std::make_unique<BenchNetwork>();
  static const scenes::Scene scene = scenes::build_scene(scenes::scene_spec_from_argument("warehouse-equipment"));
  const sim::RayCaster caster(scene);
  b->experiment = photo::photo_experiment(photo::NetworkPreset::kCloseRange, 1);
  b->experiment.network.image_count = 40;
  b->experiment.network.tie_point_count = tie_points;
  b->experiment.network.check_point_count = 0;
  photo::derive_settings(&b->experiment);
  b->network = photo::simulate_network(b->experiment.network, caster, scene);
  b->cloud = std::make_unique<photo::CloudPlanes>(photo::simulate_reference_scan(b->experiment.scan, caster));
  b->coarse = photo::coarse_start(b->network, b->experiment.coarse);
  return *b;
}

void BM_FineRegistration(benchmark::State& state) {
  const BenchNetwork& b = bench_network(static_cast<int>(state.range(0)));
  photo::FineSettings fine = b.experiment.fine;
  fine.threads = static_cast<int>(state.range(1));
  photo::FineResult result;
  for (auto _ : state) {
    result = photo::fine_registration(b.network, *b.cloud, b.coarse, fine);
    benchmark::DoNotOptimize(result.rounds);
  }
  state.counters["images"] = static_cast<double>(b.network.T_world_camera.size());
  state.counters["tie_points"] = static_cast<double>(b.network.tie_points.size());
  state.counters["rounds"] = result.rounds;
  state.counters["solver_iterations"] = result.solver_iterations;
  state.counters["converged"] = result.converged;
}

}  // namespace

BENCHMARK(BM_FineRegistration)
    ->ArgNames({"tie_points", "threads"})
    ->ArgsProduct({{1000, 10000}, {1, 2}})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

BENCHMARK_MAIN();
