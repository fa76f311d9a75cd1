// Runs one experiment end to end: build the scene, simulate every LiDAR of the rig, perturb the
// truth into the initial extrinsics, register the star, and score every result against truth.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "granary/core/lidar_point.hpp"
#include "granary/core/progress.hpp"
#include "granary/experiment/evaluation_set.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/metrics/accuracy_bound.hpp"
#include "granary/metrics/map_quality.hpp"
#include "granary/metrics/planar_consistency.hpp"
#include "granary/metrics/point_to_plane.hpp"
#include "granary/metrics/pose_error.hpp"
#include "granary/registration/pipeline.hpp"
#include "granary/scenes/scene.hpp"

namespace granary::experiment {

struct SimulatedSensor {
  sim::SensorMount mount;  // mount.T_base_sensor is the truth
  Eigen::Isometry3d T_base_sensor_init = Eigen::Isometry3d::Identity();
  core::Scan scan;  // sensor frame
};

// A method started at the truth of its pair (the fixed-point test): where it stops, and how far
// that is from the truth (its drift).
struct FixedPoint {
  registration::RegistrationResult result;
  metrics::PoseError drift;
};

struct ResultRow {
  registration::PairRegistration registration;
  std::string pair_kind;  // "sparse-dense", "sparse-sparse", "dense-dense"
  Eigen::Isometry3d T_target_source_gt = Eigen::Isometry3d::Identity();
  metrics::PoseError initial_error;    // of T_target_source before registration
  metrics::PoseError error;            // of the estimated T_target_source
  metrics::PoseError reference_error;  // of the estimated T_reference_source (= error when target is the reference)
  metrics::SymmetricPointToPlaneError point_to_plane;
  std::optional<FixedPoint> fixed_point;  // when the evaluation asks for it
  // The metric's floor: the same points and settings with the source moved by the truth.
  metrics::SymmetricPointToPlaneError truth_point_to_plane;
  bool success = false;  // error within the experiment's success thresholds
};

// What the truth and the clouds of one registered pair say beyond the per-method rows.
struct PairEvaluation {
  std::string source;
  std::string target;
  std::string pair_kind;
  // Cramer-Rao bound of T_target_source from the source's returns on known planes within the
  // pair's crop box (source frame: the frame of the pose error E).
  metrics::AccuracyBound bound;
  // Planar consistency of the primary method's estimate, both clouds in the target's frame:
  // by truth plane ids (each fit also against the true plane) and truth-free by RANSAC.
  std::vector<metrics::PlaneConsistency> planes_truth;
  std::vector<metrics::PlaneConsistency> planes_ransac;
};

// Truth-free quality of the merged map (reference + every source moved by one set of extrinsics).
struct MapEvaluation {
  std::string extrinsics;  // "initial", a method name ("gicp", ...), or "truth"
  metrics::MapQuality quality;
};

struct ExperimentOutcome {
  ExperimentConfig config;
  EvaluationSet evaluation;  // what was computed: the report holds only these metrics
  std::vector<SimulatedSensor> sensors;
  registration::StarResult star;
  std::vector<ResultRow> rows;
  std::vector<PairEvaluation> pairs;  // star order; empty without bound and planar consistency
  std::vector<MapEvaluation> maps;    // initial, each method, truth; empty without map quality
  std::vector<std::string> warnings;  // e.g. "rear -> top: translation along x is unobservable ..."
  double simulation_ms = 0.0;
  double evaluation_ms = 0.0;               // planar consistency, map quality and the bound
  std::vector<std::string> scene_warnings;  // repairs made to a loaded mesh

  const SimulatedSensor& sensor(const std::string& name) const;
};

// "sparse-dense" for a sparse and a dense sensor in either order, and so on.
std::string pair_kind(sim::Density a, sim::Density b);

// Every LiDAR of the rig simulated in the experiment's scene and its initial extrinsic drawn:
// the first stage of run_experiment, and all of `granary simulate`.
std::vector<SimulatedSensor> simulate_sensors(const ExperimentConfig& config, const scenes::Scene& scene,
                                              const core::ProgressFn& progress = {});

// Computes the pose errors and the metrics of `evaluation` (by default every one). `progress`
// hears each stage in turn: "sensors simulated", "registrations", "fixed-point runs" (with the
// fixed-point test), "pairs scored" (with the bound or planar consistency), "maps scored".
ExperimentOutcome run_experiment(const ExperimentConfig& config, const EvaluationSet& evaluation = {},
                                 const core::ProgressFn& progress = {});

// The merged cloud of `outcome` in the reference's frame with each source moved by its
// T_target_source under `extrinsics` ("initial", a method name, or "truth"), and for each point
// the index of its sensor in outcome.sensors. Used by the map metrics and the top views.
struct MergedCloud {
  registration::Cloud::Ptr cloud;
  std::vector<int> sensor_index;
};
MergedCloud merged_cloud(const ExperimentOutcome& outcome, const std::string& extrinsics);

}  // namespace granary::experiment
