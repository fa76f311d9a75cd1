// LiDAR simulation speed: the whole simulation of one scan (ray generation, tracing, physics,
// point assembly) against a bare Embree loop over the same rays (BM_BareEmbree, rtcIntersect16,
// the fastest API here; BM_EmbreeApi compares the APIs on the same rays).
#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <limits>

#include "granary/experiment/experiment.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/sim/embree_scene.hpp"
#include "granary/sim/lidar_catalogue.hpp"
#include "granary/sim/lidar_simulator.hpp"

namespace {

using namespace granary;

// The scene every sensor is benchmarked in: the default experiment's, `warehouse-equipment`.
scenes::Scene benchmark_scene() { return scenes::build_scene(experiment::default_experiment().scene); }

struct Fixture {
  scenes::Scene scene = benchmark_scene();
  sim::RayCaster caster{scene};
  // The default rig's top mount, in the default robot pose.
  Eigen::Isometry3d T_world_sensor =
      experiment::default_experiment().T_world_base * sim::default_rig().sensor("top").T_base_sensor;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

sim::ScanRequest request_for(const std::string& model) {
  sim::ScanRequest r;
  r.model = *sim::lidar_model_by_name(model);
  r.T_world_sensor = fixture().T_world_sensor;
  r.noise_seed = 1;
  return r;
}

struct Rays {
  std::vector<float> ox, oy, oz, dx, dy, dz;
  float far = 0;
  std::size_t size() const { return dx.size(); }
};

// The request's rays in the world frame, in scan order.
Rays rays_for(const sim::ScanRequest& request) {
  Rays rays;
  const auto beams = sim::scan_beams(request.model, request.window);
  const Eigen::Vector3d o = request.T_world_sensor.translation();
  for (const auto& b : beams) {
    const Eigen::Vector3d d = request.T_world_sensor.linear() * b.direction;
    rays.ox.push_back(static_cast<float>(o.x()));
    rays.oy.push_back(static_cast<float>(o.y()));
    rays.oz.push_back(static_cast<float>(o.z()));
    rays.dx.push_back(static_cast<float>(d.x()));
    rays.dy.push_back(static_cast<float>(d.y()));
    rays.dz.push_back(static_cast<float>(d.z()));
  }
  rays.far = static_cast<float>(request.model.physics.range_cap_m);
  return rays;
}

void simulate_frames(benchmark::State& state, const sim::ScanRequest& request) {
  const std::size_t rays = sim::BeamGenerator(request.model, request.window).size();
  core::Scan scan;  // reused frame to frame, as a sensor stream would
  for (auto _ : state) {
    sim::simulate_scan_into(fixture().caster, fixture().scene, request, scan);
    benchmark::DoNotOptimize(scan.points.data());
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(rays * state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Simulate(benchmark::State& state, const std::string& model) { simulate_frames(state, request_for(model)); }

// The same scan with range noise and dropout off: what the per-point physics costs.
void BM_SimulateNoPhysics(benchmark::State& state, const std::string& model) {
  sim::ScanRequest request = request_for(model);
  request.model.physics.range_noise_sigma_m = 0.0;
  request.model.physics.dropout = false;
  simulate_frames(state, request);
}

// The same scan on the portable packet path, as a CPU without AVX-512 runs it.
void BM_SimulatePortable(benchmark::State& state, const std::string& model) {
  sim::ScanRequest request = request_for(model);
  request.simd = sim::Simd::kScalar;
  simulate_frames(state, request);
}

enum class Api { k1, k8, k16, k1M };

template <int N, class Packet>
void fill(Packet& rh, const Rays& r, std::size_t first, int* valid) {
  if (first + N <= r.size()) {  // a full packet: contiguous copies
    for (int k = 0; k < N; ++k) {
      valid[k] = -1;
      rh.ray.org_x[k] = r.ox[first + k];
      rh.ray.org_y[k] = r.oy[first + k];
      rh.ray.org_z[k] = r.oz[first + k];
      rh.ray.dir_x[k] = r.dx[first + k];
      rh.ray.dir_y[k] = r.dy[first + k];
      rh.ray.dir_z[k] = r.dz[first + k];
      rh.ray.tfar[k] = r.far;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    }
    return;
  }
  for (int k = 0; k < N; ++k) {
    const std::size_t i = first + k < r.size() ? first + k : first;
    valid[k] = first + k < r.size() ? -1 : 0;
    rh.ray.org_x[k] = r.ox[i];
    rh.ray.org_y[k] = r.oy[i];
    rh.ray.org_z[k] = r.oz[i];
    rh.ray.dir_x[k] = r.dx[i];
    rh.ray.dir_y[k] = r.dy[i];
    rh.ray.dir_z[k] = r.dz[i];
    rh.ray.tfar[k] = r.far;
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
  }
}

// A bare loop over the rays: TBB over blocks of 512 rays (as the simulator), trace, keep range
// and primitive of each ray, nothing else.
void trace_bare(const Rays& r, Api api, std::vector<float>& range, std::vector<unsigned>& prim) {
  const RTCScene scene = fixture().caster.handle();
  const std::size_t blocks = (r.size() + 511) / 512;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const tbb::blocked_range<std::size_t>& br) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (std::size_t b = br.begin(); b != br.end(); ++b) {
      const std::size_t begin = b * 512;
      const std::size_t end = std::min(r.size(), begin + 512);
      if (api == Api::k16) {
        alignas(64) RTCRayHit16 rh;
        alignas(64) int valid[16];
        sim::set_read_only_ray_fields<16>(rh);  // once per block, as the simulator does
        for (std::size_t first = begin; first < end; first += 16) {
          fill<16>(rh, r, first, valid);
          rtcIntersect16(valid, scene, &context, &rh);
          for (std::size_t k = 0; k < 16 && first + k < end; ++k)
            range[first + k] = rh.ray.tfar[k], prim[first + k] = rh.hit.primID[k];
        }
      } else if (api == Api::k8) {
        alignas(32) RTCRayHit8 rh;
        alignas(32) int valid[8];
        sim::set_read_only_ray_fields<8>(rh);
        for (std::size_t first = begin; first < end; first += 8) {
          fill<8>(rh, r, first, valid);
          rtcIntersect8(valid, scene, &context, &rh);
          for (std::size_t k = 0; k < 8 && first + k < end; ++k)
            range[first + k] = rh.ray.tfar[k], prim[first + k] = rh.hit.primID[k];
        }
      } else {
        RTCRayHit rh[512];
        for (std::size_t i = begin; i < end; ++i) {
          RTCRayHit& h = rh[i - begin];
          h.ray = {r.ox[i], r.oy[i], r.oz[i], 0.0f, r.dx[i], r.dy[i], r.dz[i], 0.0f, r.far, 0xffffffffu, 0, 0};
          h.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          h.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
          if (api == Api::k1) rtcIntersect1(scene, &context, &h);
        }
        if (api == Api::k1M) rtcIntersect1M(scene, &context, rh, static_cast<unsigned>(end - begin), sizeof(RTCRayHit));
        for (std::size_t i = begin; i < end; ++i) range[i] = rh[i - begin].ray.tfar, prim[i] = rh[i - begin].hit.primID;
      }
    }
  });
}

void run_bare(benchmark::State& state, const std::string& model, Api api) {
  const Rays rays = rays_for(request_for(model));
  std::vector<float> range(rays.size());
  std::vector<unsigned> prim(rays.size());
  for (auto _ : state) {
    trace_bare(rays, api, range, prim);
    benchmark::DoNotOptimize(range.data());
    benchmark::DoNotOptimize(prim.data());
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(rays.size() * state.iterations()), benchmark::Counter::kIsRate);
}

void BM_BareEmbree(benchmark::State& state, const std::string& model) { run_bare(state, model, Api::k16); }
void BM_EmbreeApi(benchmark::State& state, const std::string& model, Api api) { run_bare(state, model, api); }

void BM_BuildScene(benchmark::State& state) {
  for (auto _ : state) {
    const scenes::Scene scene = benchmark_scene();
    const sim::RayCaster caster(scene);
    benchmark::DoNotOptimize(&caster);
  }
}

}  // namespace

#define GRANARY_SENSOR(label, name)                                                                                \
  BENCHMARK_CAPTURE(BM_Simulate, label, std::string(name))->Unit(benchmark::kMillisecond)->UseRealTime();          \
  BENCHMARK_CAPTURE(BM_BareEmbree, label, std::string(name))->Unit(benchmark::kMillisecond)->UseRealTime();        \
  BENCHMARK_CAPTURE(BM_SimulateNoPhysics, label, std::string(name))->Unit(benchmark::kMillisecond)->UseRealTime(); \
  BENCHMARK_CAPTURE(BM_SimulatePortable, label, std::string(name))->Unit(benchmark::kMillisecond)->UseRealTime();
GRANARY_SENSOR(vlp16, "vlp16")
GRANARY_SENSOR(os1_128, "os1_128")
GRANARY_SENSOR(avia, "livox_avia")
GRANARY_SENSOR(livox_mid70, "livox_mid70")
#undef GRANARY_SENSOR

BENCHMARK_CAPTURE(BM_EmbreeApi, os1_128 / rtcIntersect1, std::string("os1_128"), Api::k1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_EmbreeApi, os1_128 / rtcIntersect8, std::string("os1_128"), Api::k8)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_EmbreeApi, os1_128 / rtcIntersect16, std::string("os1_128"), Api::k16)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_EmbreeApi, os1_128 / rtcIntersect1M, std::string("os1_128"), Api::k1M)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_BuildScene)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
