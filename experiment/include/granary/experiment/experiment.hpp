// An experiment: a scene, a robot pose in it, a rig with truth, the initial-error model, the
// registration pipeline and the evaluation settings; read from YAML (every field optional, the
// defaults being the paper's situation, also shipped as experiments/default.yaml).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "granary/core/motion.hpp"
#include "granary/metrics/accuracy_bound.hpp"
#include "granary/metrics/map_quality.hpp"
#include "granary/metrics/planar_consistency.hpp"
#include "granary/metrics/point_to_plane.hpp"
#include "granary/registration/pipeline.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/sim/rig.hpp"

namespace granary::experiment {

// A simulated result succeeds when its pairwise T_target_source is within both thresholds of
// the truth (the verdict against truth; `converged` is the truth-free one).
struct SuccessThresholds {
  double max_rotation_rad = 0.5 * core::kPi / 180.0;  // 0.5 deg
  double max_translation_m = 0.05;
};

struct ExperimentConfig {
  std::string name = "default";
  std::string source = "<built-in default>";  // the file it was read from
  std::uint64_t seed = 1;
  scenes::SceneSpec scene;                                         // default: the preset warehouse-equipment
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();  // at t = 0, when every sweep starts
  core::BaseMotion motion;  // the robot's constant twist during the sweeps (none by default)
  bool deskew = false;      // the pipeline removes the motion from each scan before registering
  sim::Rig rig;
  sim::PerturbationSettings initial_error;
  registration::PipelineSettings pipeline;
  registration::Method primary_method = registration::Method::kGicp;  // -> extrinsics_est.yaml
  metrics::PointToPlaneSettings point_to_plane;
  metrics::PlanarConsistencySettings planar_consistency;
  metrics::MapQualitySettings map_quality;
  metrics::AccuracyBoundSettings accuracy_bound;
  SuccessThresholds success;
};

// The text of experiments/default.yaml, compiled in.
const char* default_experiment_yaml();

// Parse and validate; throws ConfigError naming `source_name`, the field and what was expected.
ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source_name);
ExperimentConfig load_experiment(const std::string& path);
ExperimentConfig default_experiment();
// The rig of an experiment file, its sensors on their true mounts: what a photo experiment's
// reference.rig names (photo::RigLoader).
sim::Rig rig_of_experiment_file(const std::string& path);

}  // namespace granary::experiment
