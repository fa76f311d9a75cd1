// Cross-LiDAR planar consistency (Wu et al. 2026, section 2.5.6): representative planes (wall,
// floor / grain, equipment) seen by both sensors of a registered pair are fitted in each sensor's
// cloud by RANSAC (PCL SACSegmentation); per plane the angle between the two fitted normals and
// the mean distance of the source's points to the target's plane tell how well the registration
// put the two views of the same surface together (docs/metrics.md).
//
// Both clouds are given in one frame (the source already moved by the estimate). Planes are found
// either truth-free (RANSAC on the target, the source's points near each target plane fitted
// again) or, in simulation, by the points' true plane ids; with the true planes, each fitted
// plane is also scored against its truth.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "granary/registration/cloud.hpp"

namespace granary::metrics {

struct PlanarConsistencySettings {
  double ransac_distance_m = 0.05;  // inlier band of the RANSAC plane (a few times range noise)
  int ransac_max_iterations = 500;
  std::size_t min_plane_points = 50;  // a plane needs this many inliers in each sensor's cloud
  int max_planes = 8;                 // truth-free: planes extracted from the target, largest first
  // Truth-free association: a source point belongs to a target plane's surface if it is within
  // this distance of the plane and this radius of one of the plane's target inliers.
  double association_distance_m = 0.3;
  double association_radius_m = 0.5;
  double max_normal_angle_deg = 10.0;  // larger: the two fits are of different surfaces, not reported
  int planes_per_class = 1;            // truth route: the best-seen planes of each class (the paper: one)
};

struct FittedPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
  double offset = 0.0;                                // n . x + d = 0
  std::size_t inliers = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // of the inliers
};

// One plane seen by both sensors.
struct PlaneConsistency {
  std::string label;     // "wall", "grain", "equipment", ... (semantic, when known) or
                         // "horizontal" / "vertical" / "inclined" (from the target's normal)
  std::string found_by;  // "ransac" or "truth"
  int truth_plane_id = -1;
  FittedPlane source;
  FittedPlane target;
  double normal_angle_rad = 0.0;             // between the two fitted normals, in [0, pi/2]
  double source_to_target_distance_m = 0.0;  // mean |n_t . p + d_t| over the source's inliers
  double target_to_source_distance_m = 0.0;  // mean |n_s . q + d_s| over the target's inliers
  // Against the true plane (simulation only; NaN otherwise): normal angle and the distance of
  // the true plane from the fit's inlier centroid.
  double source_truth_angle_rad = 0.0;
  double source_truth_offset_m = 0.0;
  double target_truth_angle_rad = 0.0;
  double target_truth_offset_m = 0.0;
};

struct TruthPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // in the clouds' frame
  double offset = 0.0;
  std::string label;  // semantic class name
};

// RANSAC plane of the points `indices` of `cloud` (all points when empty); nullopt when fewer
// than settings.min_plane_points inliers.
std::optional<FittedPlane> fit_plane(const registration::Cloud& cloud, const std::vector<int>& indices,
                                     const PlanarConsistencySettings& settings);

// Mean distance of points `indices` of `cloud` to the plane.
double mean_distance_to_plane(const registration::Cloud& cloud, const std::vector<int>& indices,
                              const Eigen::Vector3d& normal, double offset);

// Angle between two plane normals, sign-free, in [0, pi/2].
double normal_angle_rad(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Truth-free: planes extracted from the target by repeated RANSAC, each fitted again on the
// source points on its surface. `target_labels` (optional, one per target point) names a plane by
// the majority label of its inliers; otherwise it is named by its orientation.
std::vector<PlaneConsistency> planar_consistency_ransac(const registration::Cloud& source,
                                                        const registration::Cloud& target,
                                                        const PlanarConsistencySettings& settings,
                                                        const std::vector<std::string>& target_labels = {});

// Simulation: the planes both clouds hit by truth plane id (per point; -1 = none), at most
// settings.planes_per_class per label, the best seen first; each sensor's points of the plane are
// fitted by RANSAC and compared with each other and with the true plane.
std::vector<PlaneConsistency> planar_consistency_truth(const registration::Cloud& source,
                                                       const std::vector<std::int32_t>& source_plane_ids,
                                                       const registration::Cloud& target,
                                                       const std::vector<std::int32_t>& target_plane_ids,
                                                       const std::map<int, TruthPlane>& truth_planes,
                                                       const PlanarConsistencySettings& settings);

}  // namespace granary::metrics
