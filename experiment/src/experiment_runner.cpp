#include "granary/experiment/experiment_runner.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_set>

#include "fixed_point.hpp"
#include "granary/core/motion.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/sim/embree_scene.hpp"
#include "granary/sim/lidar_simulator.hpp"
#include "granary/sim/random.hpp"
#include "prepared_pair.hpp"

namespace granary::experiment {
namespace {

registration::Cloud::Ptr xyz_of(const core::Scan& scan) {
  auto cloud = pcl::make_shared<registration::Cloud>();
  cloud->reserve(scan.size());
  for (const auto& p : scan) cloud->push_back(registration::Point(p.x, p.y, p.z));
  return cloud;
}

// Deterministic equal-density subsample: the first point (in scan order) of each voxel.
std::vector<int> first_per_voxel(const std::vector<Eigen::Vector3d>& points, double leaf_m) {
  std::vector<int> out;
  std::unordered_set<std::uint64_t> seen;
  const auto cell = [leaf_m](double v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / leaf_m)) & 0x1fffff);
  };
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d& p = points[k];
    const std::uint64_t key = (cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z());
    if (seen.insert(key).second) out.push_back(static_cast<int>(k));
  }
  return out;
}

// A scan's points moved by T_frame_sensor, kept where T_base_frame * p falls in the box, then
// subsampled one per voxel; with their plane ids and semantic labels.
struct EvalCloud {
  registration::Cloud cloud;
  std::vector<std::int32_t> plane_ids;
  std::vector<std::string> labels;
};

EvalCloud eval_cloud(const core::Scan& scan, const Eigen::Isometry3d& T_frame_sensor, const std::vector<int>& kept,
                     double leaf_m) {
  std::vector<Eigen::Vector3d> moved;
  moved.reserve(kept.size());
  for (int i : kept)
    moved.push_back(T_frame_sensor * scan[static_cast<std::size_t>(i)].getVector3fMap().cast<double>());
  EvalCloud out;
  for (int k : first_per_voxel(moved, leaf_m)) {
    const auto& src = scan[kept[k]];
    out.cloud.push_back(registration::Point(moved[k].x(), moved[k].y(), moved[k].z()));
    out.plane_ids.push_back(src.plane_id);
    out.labels.push_back(scenes::to_string(static_cast<scenes::SemanticClass>(src.label)));
  }
  return out;
}

// The accuracy bound's samples of one cloud: every return of `sensor` on a known plane among the
// points the pair's crop kept, moved into the source frame by the truth, with the plane's true
// normal, the ray and the model's range noise at that range.
std::vector<metrics::BoundSample> bound_samples(const SimulatedSensor& sensor, const SimulatedSensor& source,
                                                const scenes::Scene& scene, const Eigen::Isometry3d& T_world_base,
                                                const std::vector<int>& kept) {
  const Eigen::Isometry3d T_source_world = (T_world_base * source.mount.T_base_sensor).inverse();
  const Eigen::Isometry3d T_source_sensor = source.mount.T_base_sensor.inverse() * sensor.mount.T_base_sensor;
  const sim::LidarPhysics& physics = sensor.mount.model.physics;
  std::vector<metrics::BoundSample> out;
  for (int i : kept) {
    const auto& p = sensor.scan[static_cast<std::size_t>(i)];
    if (p.plane_id < 0 || p.plane_id >= static_cast<int>(scene.planes().size())) continue;
    const Eigen::Vector3d point = p.getVector3fMap().cast<double>();
    metrics::BoundSample s;
    s.point_m = T_source_sensor * point;
    s.normal = T_source_world.linear() * scene.planes()[p.plane_id].normal;
    s.ray_direction = T_source_sensor.linear() * point.normalized();
    s.range_sigma_m = physics.range_noise_sigma_m + physics.range_noise_per_m * point.norm();
    s.plane = p.plane_id;
    out.push_back(s);
  }
  return out;
}

}  // namespace

MergedCloud merged_cloud(const ExperimentOutcome& o, const std::string& extrinsics) {
  MergedCloud out;
  out.cloud = pcl::make_shared<registration::Cloud>();
  const std::string& reference = o.star.reference.sensor;
  const SimulatedSensor& ref = o.sensor(reference);
  for (std::size_t s = 0; s < o.sensors.size(); ++s) {
    const SimulatedSensor& sensor = o.sensors[s];
    Eigen::Isometry3d T_ref_sensor = Eigen::Isometry3d::Identity();
    if (sensor.mount.name != reference) {
      if (extrinsics == "initial") {
        T_ref_sensor = ref.T_base_sensor_init.inverse() * sensor.T_base_sensor_init;
      } else if (extrinsics == "truth") {
        T_ref_sensor = ref.mount.T_base_sensor.inverse() * sensor.mount.T_base_sensor;
      } else {
        const ResultRow* row = nullptr;
        for (const auto& r : o.rows) {
          if (r.registration.source == sensor.mount.name &&
              registration::to_string(r.registration.method) == extrinsics) {
            row = &r;
          }
        }
        if (row == nullptr) continue;
        T_ref_sensor = row->registration.T_reference_source;  // composed along the tree
      }
    }
    for (const auto& p : sensor.scan) {
      const Eigen::Vector3d q = T_ref_sensor * p.getVector3fMap().cast<double>();
      out.cloud->push_back(registration::Point(q.x(), q.y(), q.z()));
      out.sensor_index.push_back(static_cast<int>(s));
    }
  }
  return out;
}

const SimulatedSensor& ExperimentOutcome::sensor(const std::string& name) const {
  for (const auto& s : sensors) {
    if (s.mount.name == name) return s;
  }
  throw std::out_of_range("no simulated sensor named '" + name + "'");
}

std::string pair_kind(sim::Density a, sim::Density b) {
  if (a != b) return "sparse-dense";
  return a == sim::Density::kDense ? "dense-dense" : "sparse-sparse";
}

std::vector<SimulatedSensor> simulate_sensors(const ExperimentConfig& config, const scenes::Scene& scene,
                                              const core::ProgressFn& progress) {
  const sim::RayCaster caster(scene);
  core::StageProgress simulated(progress, "sensors simulated", config.rig.sensors.size());
  std::vector<SimulatedSensor> sensors;
  for (const auto& mount : config.rig.sensors) {
    SimulatedSensor s;
    s.mount = mount;
    sim::ScanRequest request;
    request.model = mount.model;
    request.window = mount.window;
    request.T_world_sensor = config.T_world_base * mount.T_base_sensor;
    request.T_base_sensor = mount.T_base_sensor;
    request.motion = config.motion;
    request.noise_seed = core::derive_seed(config.seed, core::stream_id("range-noise/" + mount.name));
    s.scan = sim::simulate_scan(caster, scene, request);
    s.T_base_sensor_init = sim::perturb(mount.T_base_sensor, config.initial_error, config.seed, mount.name);
    sensors.push_back(std::move(s));
    simulated.tick();
  }
  return sensors;
}

namespace {

// The run's first step: every sensor's scan, deskewed when the experiment asks for it.
void simulate(const ExperimentConfig& config, const scenes::Scene& scene, ExperimentOutcome& out,
              const core::ProgressFn& progress) {
  out.sensors = simulate_sensors(config, scene, progress);
  if (config.deskew && config.motion.moving()) {
    // As a LiDAR odometry front end would: every point into its sensor's frame at t = 0.
    for (auto& s : out.sensors) s.scan = core::deskew(s.scan, config.motion, s.mount.T_base_sensor);
  }
}

// The pipeline on the simulated clouds, from the perturbed extrinsics: it sees no truth.
registration::StarResult register_sensors(const ExperimentConfig& config, const ExperimentOutcome& out,
                                          const core::ProgressFn& progress) {
  std::vector<registration::SensorCloud> clouds;
  for (const auto& s : out.sensors) clouds.push_back({s.mount.name, xyz_of(s.scan), s.T_base_sensor_init});
  // The verdict judges each correction against the initial error this experiment draws.
  registration::PipelineSettings pipeline = config.pipeline;
  pipeline.registration.convergence.prior_rotation_sigma_rad = config.initial_error.rotation_sigma_rad;
  pipeline.registration.convergence.prior_translation_sigma_m = config.initial_error.translation_sigma_m;
  // ... and asks of the surfaces' own minimum what success asks of truth.
  pipeline.registration.convergence.max_refine_rotation_rad = config.success.max_rotation_rad;
  pipeline.registration.convergence.max_refine_translation_m = config.success.max_translation_m;
  return registration::register_star(clouds, pipeline, progress);
}

// One registration against truth: its pose errors (and the initial one's) and its
// point-to-plane error on the region it registered.
ResultRow score_result(const ExperimentOutcome& out, const registration::PairRegistration& reg) {
  const SimulatedSensor& source = out.sensor(reg.source);
  const SimulatedSensor& target = out.sensor(reg.target);
  ResultRow row;
  row.registration = reg;
  row.pair_kind = pair_kind(source.mount.model.density, target.mount.model.density);
  row.T_target_source_gt = target.mount.T_base_sensor.inverse() * source.mount.T_base_sensor;
  const Eigen::Isometry3d T_init = target.T_base_sensor_init.inverse() * source.T_base_sensor_init;
  row.initial_error = metrics::pose_error(row.T_target_source_gt, T_init);
  row.error = metrics::pose_error(row.T_target_source_gt, reg.T_target_source);
  row.success = row.error.rotation_rad <= out.config.success.max_rotation_rad &&
                row.error.translation_m <= out.config.success.max_translation_m;
  const SimulatedSensor& reference = out.sensor(reg.reference);
  row.reference_error =
      metrics::pose_error(reference.mount.T_base_sensor.inverse() * source.mount.T_base_sensor, reg.T_reference_source);
  if (out.evaluation.point_to_plane) {
    row.point_to_plane = metrics::pair_point_to_plane_error(detail::prepared_pair(out.star, reg),
                                                            reg.T_target_base_source_base, out.config.point_to_plane);
  }
  return row;
}

// Each pair's point-to-plane error under the truth, on the points every method is scored on:
// no estimate can be expected below it.
void score_floors(ExperimentOutcome& out) {
  for (const auto& pair : out.star.pairs) {
    const SimulatedSensor& source = out.sensor(pair.source);
    const SimulatedSensor& target = out.sensor(pair.target);
    const Eigen::Isometry3d T_target_source_gt = target.mount.T_base_sensor.inverse() * source.mount.T_base_sensor;
    const Eigen::Isometry3d C_gt = target.T_base_sensor_init * T_target_source_gt * source.T_base_sensor_init.inverse();
    const metrics::SymmetricPointToPlaneError floor =
        metrics::pair_point_to_plane_error(pair, C_gt, out.config.point_to_plane);
    for (auto& row : out.rows) {
      if (row.registration.source == pair.source) row.truth_point_to_plane = floor;
    }
  }
}

// The scene's analytic planes that either cloud hit, in the target sensor's frame.
std::map<int, metrics::TruthPlane> truth_planes(const scenes::Scene& scene, const Eigen::Isometry3d& T_target_world,
                                                const EvalCloud& tgt, const EvalCloud& src) {
  std::map<int, metrics::TruthPlane> truth;
  for (const EvalCloud* c : {&tgt, &src}) {
    for (std::size_t i = 0; i < c->plane_ids.size(); ++i) {
      const int id = c->plane_ids[i];
      if (id < 0 || id >= static_cast<int>(scene.planes().size()) || truth.count(id)) continue;
      const scenes::Plane& plane = scene.planes()[id];
      metrics::TruthPlane t;
      t.normal = T_target_world.linear() * plane.normal;
      t.offset = plane.offset - t.normal.dot(T_target_world.translation());
      t.label = c->labels[i];
      truth[id] = t;
    }
  }
  return truth;
}

// Planar consistency of the primary method's estimate, on the truth planes and on RANSAC's.
void score_planes(const ExperimentOutcome& out, const scenes::Scene& scene, const registration::PreparedPair& pair,
                  const ResultRow& primary, PairEvaluation& e) {
  const ExperimentConfig& config = out.config;
  const SimulatedSensor& source = out.sensor(pair.source);
  const SimulatedSensor& target = out.sensor(pair.target);
  // Both clouds in the target's frame, the points the pipeline's crop kept.
  const double leaf = config.pipeline.voxel_leaf_m;
  const EvalCloud tgt = eval_cloud(target.scan, Eigen::Isometry3d::Identity(), pair.target_kept, leaf);
  const EvalCloud src = eval_cloud(source.scan, primary.registration.T_target_source, pair.source_kept, leaf);
  const Eigen::Isometry3d T_target_world = (config.T_world_base * target.mount.T_base_sensor).inverse();
  const std::map<int, metrics::TruthPlane> truth = truth_planes(scene, T_target_world, tgt, src);
  e.planes_truth = metrics::planar_consistency_truth(src.cloud, src.plane_ids, tgt.cloud, tgt.plane_ids, truth,
                                                     config.planar_consistency);
  e.planes_ransac = metrics::planar_consistency_ransac(src.cloud, tgt.cloud, config.planar_consistency, tgt.labels);
}

// The pair's Cramer-Rao bound, and a warning for each direction it cannot observe.
void score_bound(ExperimentOutcome& out, const scenes::Scene& scene, const registration::PreparedPair& pair,
                 PairEvaluation& e) {
  const SimulatedSensor& source = out.sensor(pair.source);
  const SimulatedSensor& target = out.sensor(pair.target);
  const Eigen::Isometry3d& T_world_base = out.config.T_world_base;
  e.bound = metrics::two_cloud_accuracy_bound(bound_samples(source, source, scene, T_world_base, pair.source_kept),
                                              bound_samples(target, source, scene, T_world_base, pair.target_kept),
                                              out.config.accuracy_bound);
  for (const auto& w : e.bound.weak_directions) out.warnings.push_back(e.source + " -> " + e.target + ": " + w.message);
  if (!e.bound.valid && e.bound.weak_directions.empty()) {
    out.warnings.push_back(e.source + " -> " + e.target + ": no accuracy bound: " + e.bound.reason);
  }
}

// One pair's truth-based evaluation: its accuracy bound and its planar consistency.
PairEvaluation score_pair(ExperimentOutcome& out, const scenes::Scene& scene, const registration::PreparedPair& pair) {
  const ExperimentConfig& config = out.config;
  const SimulatedSensor& source = out.sensor(pair.source);
  const SimulatedSensor& target = out.sensor(pair.target);
  PairEvaluation e;
  e.source = pair.source;
  e.target = pair.target;
  e.pair_kind = pair_kind(source.mount.model.density, target.mount.model.density);
  if (out.evaluation.accuracy_bound) score_bound(out, scene, pair, e);
  if (!out.evaluation.planar_consistency) return e;
  const ResultRow* primary = nullptr;
  for (const auto& r : out.rows) {
    if (r.registration.source == pair.source && r.registration.method == config.primary_method) primary = &r;
  }
  if (primary != nullptr) {
    score_planes(out, scene, pair, *primary, e);
    if (e.planes_truth.empty() && e.planes_ransac.empty()) {
      out.warnings.push_back(e.source + " -> " + e.target + ": no plane seen by both sensors");
    }
  }
  return e;
}

// Each sensor's points that the crop of any of its pairs kept. The map metrics are taken there:
// elsewhere each sensor is alone and the map is the same under every set of extrinsics.
std::vector<std::vector<char>> overlap_masks(const ExperimentOutcome& out) {
  std::vector<std::vector<char>> in_overlap(out.sensors.size());
  for (std::size_t s = 0; s < out.sensors.size(); ++s) in_overlap[s].assign(out.sensors[s].scan.size(), 0);
  for (const auto& pair : out.star.pairs) {
    for (std::size_t s = 0; s < out.sensors.size(); ++s) {
      const std::string& name = out.sensors[s].mount.name;
      if (name == pair.source)
        for (int i : pair.source_kept) in_overlap[s][static_cast<std::size_t>(i)] = 1;
      if (name == pair.target)
        for (int i : pair.target_kept) in_overlap[s][static_cast<std::size_t>(i)] = 1;
    }
  }
  return in_overlap;
}

// Map quality of the merged overlap under the initial extrinsics, each method's and the truth:
// the same points under every set.
std::vector<MapEvaluation> score_maps(const ExperimentOutcome& out, const core::ProgressFn& progress) {
  std::vector<std::string> map_extrinsics = {"initial"};
  for (auto method : out.config.pipeline.methods) map_extrinsics.push_back(registration::to_string(method));
  map_extrinsics.push_back("truth");
  const std::vector<std::vector<char>> in_overlap = overlap_masks(out);
  core::StageProgress scored(progress, "maps scored", map_extrinsics.size());
  std::vector<MapEvaluation> maps;
  for (const auto& name : map_extrinsics) {
    const MergedCloud merged = merged_cloud(out, name);
    registration::Cloud overlap;
    std::vector<std::size_t> next(out.sensors.size(), 0);  // merged_cloud keeps each scan's order
    for (std::size_t k = 0; k < merged.cloud->size(); ++k) {
      const auto s = static_cast<std::size_t>(merged.sensor_index[k]);
      if (in_overlap[s][next[s]++]) overlap.push_back((*merged.cloud)[k]);
    }
    maps.push_back({name, metrics::map_quality(overlap, out.config.map_quality)});
    scored.tick();
  }
  return maps;
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ExperimentOutcome run_experiment(const ExperimentConfig& config, const EvaluationSet& evaluation,
                                 const core::ProgressFn& progress) {
  ExperimentOutcome out;
  out.config = config;
  out.evaluation = evaluation;
  const auto start = std::chrono::steady_clock::now();
  const scenes::Scene scene = scenes::build_scene(config.scene, &out.scene_warnings);
  simulate(config, scene, out, progress);
  out.simulation_ms = ms_since(start);

  out.star = register_sensors(config, out, progress);
  for (const auto& reg : out.star.registrations) out.rows.push_back(score_result(out, reg));
  if (evaluation.fixed_point) detail::run_fixed_point(out, progress);
  if (evaluation.point_to_plane) score_floors(out);

  const auto eval_start = std::chrono::steady_clock::now();
  if (evaluation.accuracy_bound || evaluation.planar_consistency) {
    core::StageProgress scored(progress, "pairs scored", out.star.pairs.size());
    for (const auto& pair : out.star.pairs) {
      out.pairs.push_back(score_pair(out, scene, pair));
      scored.tick();
    }
  }
  if (evaluation.map_quality) out.maps = score_maps(out, progress);
  out.evaluation_ms = ms_since(eval_start);
  return out;
}

}  // namespace granary::experiment
