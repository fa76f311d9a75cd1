// Evaluation of given clouds and extrinsics, without a simulator: the truth-free metrics
// (point-to-plane error, RANSAC planar consistency, map quality of the merged cloud) of every
// sensor against a reference, and the pose errors when true extrinsics are given. What
// `granary evaluate` runs, and what a registration of real clouds can call on its result.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "granary/metrics/map_quality.hpp"
#include "granary/metrics/planar_consistency.hpp"
#include "granary/metrics/point_to_plane.hpp"
#include "granary/metrics/pose_error.hpp"
#include "granary/registration/cloud.hpp"

namespace granary::metrics {

struct NamedCloud {
  std::string name;                     // the sensor (and its frame)
  registration::Cloud::ConstPtr cloud;  // in the sensor's own frame
};

struct CloudEvaluationSettings {
  double voxel_leaf_m = 0.1;  // both clouds of a pair are voxel-downsampled first (the paper's leaf)
  PointToPlaneSettings point_to_plane;
  PlanarConsistencySettings planar_consistency;
  MapQualitySettings map_quality;
};

struct SensorEvaluation {
  std::string sensor;
  std::string target;  // the reference
  Eigen::Isometry3d T_target_source_est = Eigen::Isometry3d::Identity();
  SymmetricPointToPlaneError point_to_plane;
  std::vector<PlaneConsistency> planes;  // truth-free (RANSAC)
  std::optional<Eigen::Isometry3d> T_target_source_gt;
  std::optional<PoseError> error;  // when truth was given
};

struct CloudEvaluation {
  std::string reference;
  std::vector<SensorEvaluation> sensors;  // every cloud but the reference, in the given order
  MapQuality map_estimated;               // merged under the given extrinsics
  std::optional<MapQuality> map_truth;    // merged under the truth, when given
  registration::Cloud::Ptr merged;        // under the given extrinsics, reference frame
  std::vector<int> merged_sensor_index;   // index into the clouds, per merged point
};

// T_base_sensor per sensor name. Throws std::invalid_argument naming the sensor when a cloud has
// no extrinsic or the reference is not among the clouds.
CloudEvaluation evaluate_clouds(const std::vector<NamedCloud>& clouds,
                                const std::map<std::string, Eigen::Isometry3d>& T_base_sensor_est,
                                const std::string& reference,
                                const std::map<std::string, Eigen::Isometry3d>* T_base_sensor_gt,
                                const CloudEvaluationSettings& settings);

}  // namespace granary::metrics
