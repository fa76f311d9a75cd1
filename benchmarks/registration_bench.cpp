// Registration speed and truth error, PCL's methods against the native engine's, on the same
// clouds and thread count: the default experiment's two pairs (after crop and downsampling) and
// an OS1-64 scan of the default scene against a second robot pose (0.1 m voxels).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <map>

#include "granary/core/pose.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/registration/native_engine.hpp"
#include "granary/registration/nearest_by_hint.hpp"
#include "granary/registration/neighbour_grid.hpp"
#include "granary/registration/preprocess.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/sim/embree_scene.hpp"
#include "granary/sim/lidar_catalogue.hpp"
#include "granary/sim/lidar_simulator.hpp"

namespace {

using namespace granary;
using registration::Method;

struct BenchPair {
  registration::Cloud::Ptr source, target;
  Eigen::Isometry3d T_target_source_gt = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_target_source_init = Eigen::Isometry3d::Identity();
  std::size_t raw_points = 0;  // the source before downsampling
};

// The default experiment's pairs in the base frame, started from the initial extrinsics.
void add_default_pairs(std::map<std::string, BenchPair>& pairs) {
  experiment::ExperimentConfig c = experiment::default_experiment();
  c.pipeline.methods = {Method::kGicp};
  c.primary_method = Method::kGicp;
  const experiment::ExperimentOutcome o = experiment::run_experiment(c);
  for (const auto& p : o.star.pairs) {
    for (const auto& row : o.rows) {
      if (row.registration.source != p.source) continue;
      BenchPair b{p.source_base, p.target_base};
      b.T_target_source_gt = o.sensor(p.target).T_base_sensor_init * row.T_target_source_gt *
                             o.sensor(p.source).T_base_sensor_init.inverse();
      b.raw_points = p.source_cropped_base->size();
      pairs[p.source] = b;
    }
  }
}

registration::Cloud::Ptr xyz_of(const core::Scan& scan) {
  auto cloud = pcl::make_shared<registration::Cloud>();
  for (const auto& p : scan) cloud->push_back(registration::Point(p.x, p.y, p.z));
  return cloud;
}

// An OS1-64 on the robot's top mount, scanning from the default pose and from one 0.4 m ahead,
// 0.2 m left, turned 3 deg; registered from identity (the odometry-free case).
void add_os1_pair(std::map<std::string, BenchPair>& pairs) {
  const experiment::ExperimentConfig c = experiment::default_experiment();
  const scenes::Scene scene = scenes::build_scene(c.scene);
  const sim::RayCaster caster{scene};
  const Eigen::Isometry3d T_base_sensor = core::make_pose({0.0, 0.0, 1.9}, {0.0, 0.0, 0.0});
  const Eigen::Isometry3d T_world_target = c.T_world_base * T_base_sensor;
  const Eigen::Isometry3d T_world_source =
      c.T_world_base * core::make_pose({0.4, 0.2, 0.0}, {0.0, 0.0, core::deg_to_rad(3.0)}) * T_base_sensor;
  sim::ScanRequest request;
  request.model = *sim::lidar_model_by_name("os1_64");
  request.T_world_sensor = T_world_target;
  request.noise_seed = 1;
  const auto target = xyz_of(sim::simulate_scan(caster, scene, request));
  request.T_world_sensor = T_world_source;
  request.noise_seed = 2;
  const auto source = xyz_of(sim::simulate_scan(caster, scene, request));
  BenchPair b{registration::voxel_downsample(*source, 0.1), registration::voxel_downsample(*target, 0.1)};
  b.T_target_source_gt = T_world_target.inverse() * T_world_source;
  b.raw_points = source->size();
  pairs["os1_64"] = b;
}

const std::map<std::string, BenchPair>& bench_pairs() {
  static const std::map<std::string, BenchPair> pairs = [] {
    std::map<std::string, BenchPair> p;
    add_default_pairs(p);
    add_os1_pair(p);
    return p;
  }();
  return pairs;
}

// The registration settings of the built-in experiments/default.yaml, what `granary run` uses:
// PCL's methods with the paper's, gicp_native with its own neighbourhood and kernel.
const registration::RegistrationSettings& default_settings() {
  static const registration::RegistrationSettings s =
      experiment::parse_experiment(experiment::default_experiment_yaml(), "<built-in default>").pipeline.registration;
  return s;
}

// state.range(0): the thread count TBB may use.
void BM_Register(benchmark::State& state, Method method, const std::string& name) {
  const BenchPair& pair = bench_pairs().at(name);
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(state.range(0)));
  const registration::RegistrationSettings& settings = default_settings();
  registration::RegistrationResult r;
  for (auto _ : state) {
    r = registration::register_pair(method, *pair.source, *pair.target, pair.T_target_source_init, settings);
    benchmark::DoNotOptimize(r.T_target_source);
  }
  const Eigen::Isometry3d E = pair.T_target_source_gt.inverse() * r.T_target_source;
  state.counters["rot_err_deg"] = core::rad_to_deg(core::rotation_angle(E.linear()));
  state.counters["trans_err_m"] = E.translation().norm();
  state.counters["converged"] = r.converged ? 1.0 : 0.0;
  state.counters["source_points"] = static_cast<double>(pair.source->size());
  state.counters["raw_points"] = static_cast<double>(pair.raw_points);
}

// The k nearest of every source point (k 50, gicp_native's default): NeighbourGrid against the
// k-d tree it falls back to, one thread. state.range(0): 1 for the grid, 0 for the tree.
void BM_AllNearest(benchmark::State& state, const std::string& name) {
  const registration::Points points = registration::to_points(*bench_pairs().at(name).source);
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
  const registration::KdTree tree(points);
  constexpr std::size_t k = 50;
  std::size_t sum = 0;
  for (auto _ : state) {
    if (state.range(0) == 1) {
      const registration::NeighbourGrid grid(points, tree, k);
      grid.for_each_point([&](std::size_t, const registration::NeighbourGrid::Nearest& nearest) { sum += nearest(k).back(); });
    } else {
      for (const Eigen::Vector3d& p : points) sum += tree.nearest_k(p, k).back();
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["points"] = static_cast<double>(points.size());
  state.counters["s_per_point"] = benchmark::Counter(static_cast<double>(points.size()) * state.iterations(),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The nearest target point of every source point at the truth, the hints being the answers at a
// pose 1 cm and 0.05 deg away (an iteration before): NearestByHint against the k-d tree alone,
// one thread. state.range(0): 1 with the hints, 0 the tree.
void BM_NearestOfMoved(benchmark::State& state, const std::string& name) {
  const BenchPair& pair = bench_pairs().at(name);
  const registration::Points source = registration::to_points(*pair.source);
  const registration::Points target = registration::to_points(*pair.target);
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
  const registration::KdTree tree(target);
  const registration::NearestByHint by_hint(target, tree);
  const Eigen::Isometry3d T_before =
      pair.T_target_source_gt * core::make_pose({0.01, 0.0, 0.0}, {0.0, 0.0, core::deg_to_rad(0.05)});
  std::vector<std::size_t> hints(source.size());
  double m2 = 0.0;
  for (std::size_t i = 0; i < source.size(); ++i) tree.nearest(T_before * source[i], hints[i], m2);
  std::size_t sum = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < source.size(); ++i) {
      std::size_t j = 0;
      const Eigen::Vector3d q = pair.T_target_source_gt * source[i];
      if (state.range(0) == 1) {
        by_hint.nearest(q, hints[i], j, m2);
      } else {
        tree.nearest(q, j, m2);
      }
      sum += j;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["s_per_point"] = benchmark::Counter(static_cast<double>(source.size()) * state.iterations(),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK_CAPTURE(BM_NearestOfMoved, front, std::string("front"))->ArgName("hint")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NearestOfMoved, os1_64, std::string("os1_64"))->ArgName("hint")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AllNearest, front, std::string("front"))->ArgName("grid")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AllNearest, os1_64, std::string("os1_64"))->ArgName("grid")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

#define GRANARY_REGISTER_BENCH(method, tag, pair)                                  \
  BENCHMARK_CAPTURE(BM_Register, tag##_##pair, Method::method, std::string(#pair)) \
      ->ArgName("threads")                                                         \
      ->Arg(1)                                                                     \
      ->Arg(2)                                                                     \
      ->Unit(benchmark::kMillisecond)                                              \
      ->UseRealTime();

#define GRANARY_REGISTER_PAIRS(method, tag)  \
  GRANARY_REGISTER_BENCH(method, tag, front) \
  GRANARY_REGISTER_BENCH(method, tag, rear)  \
  GRANARY_REGISTER_BENCH(method, tag, os1_64)

GRANARY_REGISTER_PAIRS(kGicp, gicp)
GRANARY_REGISTER_PAIRS(kGicpNative, gicp_native)
GRANARY_REGISTER_PAIRS(kPointToPlaneIcp, p2plane_icp)
GRANARY_REGISTER_PAIRS(kPointToPlaneNative, p2plane_native)
// PCL's ICP and NDT, single-threaded, on the default pairs only: the paper's time column.
GRANARY_REGISTER_BENCH(kIcp, icp, front)
GRANARY_REGISTER_BENCH(kIcp, icp, rear)
GRANARY_REGISTER_BENCH(kNdt, ndt, front)
GRANARY_REGISTER_BENCH(kNdt, ndt, rear)

BENCHMARK_MAIN();
