// The point-to-plane error of Wu et al. 2026 (section 2.5.5): for each registered source point,
// a plane is fitted (PCA) to its k nearest target points and the point's distance to it taken;
// the error is the mean over the points that have such a plane (see PointToPlaneSettings); the
// median and the RMSE of the same distances are reported beside it (docs/metrics.md).
//
// A pair is scored both ways round (symmetric_point_to_plane_error): source points on target
// planes and target points on source planes. One direction alone is the objective that
// point-to-plane ICP minimises, so it cannot rank that method fairly against the others.
#pragma once

#include <cstddef>

#include "granary/registration/cloud.hpp"
#include "granary/registration/pipeline.hpp"

namespace granary::metrics {

struct PointToPlaneSettings {
  int k = 30;                            // paper
  double max_neighbor_distance_m = 1.5;  // source points whose nearest target point is farther
                                         // are outside the overlap and are not scored
  // A neighbourhood is a local plane only if it spreads in two directions: the middle
  // eigenvalue of its covariance at least this share of the largest. Neighbours along a single
  // scan ring of a sparse LiDAR are a line, whose fitted "plane" has an arbitrary tilt.
  double min_planar_spread = 0.01;
};

struct PointToPlaneError {
  double mean_m = 0.0;    // the paper's number; NaN when no point was scored
  double median_m = 0.0;  // NaN when no point was scored
  double rmse_m = 0.0;    // NaN when no point was scored
  std::size_t scored_points = 0;
  std::size_t source_points = 0;
  std::size_t not_planar_points = 0;  // within reach of the target, but its neighbours a line
};

PointToPlaneError point_to_plane_error(const registration::Cloud& source_registered, const registration::Cloud& target,
                                       const PointToPlaneSettings& settings);

struct SymmetricPointToPlaneError {
  PointToPlaneError source_to_target;  // source points on local planes of the target
  PointToPlaneError target_to_source;  // target points on local planes of the registered source
  // mean_m, median_m, rmse_m: the average of the two directions' (rmse: the root of the average
  // mean square), NaN when either direction scored nothing; the counts are the two directions'
  // sums. mean_m is the number reported as the pair's point-to-plane error.
  PointToPlaneError symmetric;
};

// Each cloud's points (`*_points`, typically the downsampled clouds that were registered) on
// local planes of the other cloud's surface (`*_surface`, typically the same cloud cropped at
// full resolution), both clouds in one frame.
SymmetricPointToPlaneError symmetric_point_to_plane_error(const registration::Cloud& source_points,
                                                          const registration::Cloud& source_surface,
                                                          const registration::Cloud& target_points,
                                                          const registration::Cloud& target_surface,
                                                          const PointToPlaneSettings& settings);

// A prepared pair after registration: its downsampled clouds on each other's cropped
// full-resolution surface, the source moved by `correction` (RegistrationResult::T_target_source,
// in the base frame).
SymmetricPointToPlaneError pair_point_to_plane_error(const registration::PreparedPair& pair,
                                                     const Eigen::Isometry3d& correction,
                                                     const PointToPlaneSettings& settings);

}  // namespace granary::metrics
