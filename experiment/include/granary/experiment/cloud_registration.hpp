// The pipeline on a user's own scans, without truth: load the clouds, register them from the
// coarse extrinsics (or from identity for two clouds already roughly aligned), and report what
// can be measured without truth.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granary/core/lidar_point.hpp"
#include "granary/core/motion.hpp"
#include "granary/core/progress.hpp"
#include "granary/core/extrinsics.hpp"
#include "granary/experiment/pipeline_config.hpp"
#include "granary/metrics/cloud_evaluation.hpp"
#include "granary/metrics/point_to_plane.hpp"
#include "granary/registration/pipeline.hpp"

namespace granary::experiment {

// One cloud to register: the sensor (and frame) it belongs to and its PCD or PLY file.
struct CloudInput {
  std::string name;
  std::string path;
};

struct CloudRegistrationOutcome {
  std::vector<registration::SensorCloud> sensors;  // as loaded, with their initial extrinsics
  core::Extrinsics initial;
  PipelineConfig config;
  registration::StarResult star;
  std::vector<metrics::SymmetricPointToPlaneError> point_to_plane;  // one per star.registrations entry
  core::Extrinsics estimated;                                             // by the primary method
  // The truth-free metrics of the estimate: RANSAC planar consistency and map quality.
  metrics::CloudEvaluationSettings evaluation_settings;
  metrics::CloudEvaluation evaluation;
  core::BaseMotion motion;  // the robot's twist during the scans, removed before registering

  const registration::SensorCloud& sensor(const std::string& name) const;
};

// The start of a pair registered without coarse extrinsics: both clouds at identity in
// `base_frame`. ConfigError (naming --init) for any number of clouds but two.
core::Extrinsics identity_start(const std::vector<CloudInput>& clouds, const std::string& base_frame);

// `initial` holds every cloud's coarse T_base_sensor (`initial_source` names where it came from,
// for errors). Throws ConfigError for input that names no cloud, a sensor missing from the
// extrinsics, a duplicate name or a cloud named like the base frame; PipelineError for clouds
// that cannot be registered. With a moving `motion`, every scan is first deskewed into its
// sensor's frame at its start (the clouds need per-point time, load_timed_scan), through its
// initial extrinsic. `progress` hears of each finished registration.
CloudRegistrationOutcome register_clouds(const std::vector<CloudInput>& clouds, const core::Extrinsics& initial,
                                         const std::string& initial_source, const PipelineConfig& config,
                                         const metrics::PointToPlaneSettings& evaluation = {},
                                         const core::BaseMotion& motion = {}, const core::ProgressFn& progress = {});

nlohmann::json cloud_report_json(const CloudRegistrationOutcome& outcome);

// Methods as rows, per pair: point-to-plane error, time, inlier RMSE and inlier ratio.
std::string cloud_table(const CloudRegistrationOutcome& outcome);

// Writes report.json, report.md (the truth-free metrics), top_view.png, extrinsics_est.yaml
// (+ the .urdf robot and tf2 commands) and merged.ply (every cloud in the base frame by the primary method's
// estimate, coloured per sensor) into `dir`.
void write_cloud_outputs(const CloudRegistrationOutcome& outcome, const std::string& dir);

}  // namespace granary::experiment
