// Building every preset of the catalogue (generator only, then with the Embree BVH), and a
// 60 x 30 m hall with every kind of equipment: the issue asks for well under a second.
#include <benchmark/benchmark.h>

#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"
#include "granary/sim/embree_scene.hpp"

namespace {

using namespace granary;

void BM_BuildScene(benchmark::State& state, const std::string& preset) {
  const scenes::SceneSpec spec = scenes::preset_scene(preset);
  std::size_t faces = 0;
  for (auto _ : state) {
    const scenes::Scene scene = scenes::build_scene(spec);
    faces = scene.num_faces();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["triangles"] = static_cast<double>(faces);
}

void BM_BuildSceneAndBvh(benchmark::State& state, const std::string& preset) {
  const scenes::SceneSpec spec = scenes::preset_scene(preset);
  for (auto _ : state) {
    const scenes::Scene scene = scenes::build_scene(spec);
    const sim::RayCaster caster(scene);
    benchmark::DoNotOptimize(&caster);
  }
}

// The case: 60 x 30 m, equipment of the default preset, trusses and purlins.
void BM_BuildHall60x30WithEquipment(benchmark::State& state) {
  scenes::SceneSpec spec = scenes::preset_scene("warehouse-equipment");
  spec.warehouse.length_m = 60.0;
  spec.warehouse.width_m = 30.0;
  for (auto _ : state) {
    const scenes::Scene scene = scenes::build_scene(spec);
    benchmark::DoNotOptimize(scene.num_faces());
  }
}
BENCHMARK(BM_BuildHall60x30WithEquipment)->Unit(benchmark::kMillisecond);

const bool registered = [] {
  for (const auto& name : scenes::preset_names()) {
    benchmark::RegisterBenchmark(("BM_BuildScene/" + name).c_str(), BM_BuildScene, name)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_BuildSceneAndBvh/" + name).c_str(), BM_BuildSceneAndBvh, name)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
