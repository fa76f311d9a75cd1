// Truth-free quality of a merged map (Razlaw et al., ECMR 2015): Mean Map Entropy, the mean over
// map points of the differential entropy of the Gaussian fitted to the point's neighbourhood,
// and Mean Plane Variance, the mean of that neighbourhood's smallest covariance eigenvalue. A
// crisper (better registered) map has the lower of both (docs/metrics.md).
#pragma once

#include <cstddef>

#include "granary/registration/cloud.hpp"

namespace granary::metrics {

struct MapQualitySettings {
  double radius_m = 0.3;                 // neighbourhood radius: three voxel leaves, ~28 points on a plane (our
                                         // choice; the paper text is not at hand, so no value is claimed from it)
  double voxel_leaf_m = 0.1;             // equal-density downsampling first (0: none); the sensors' very
                                         // different densities would otherwise weigh the map
  std::size_t min_neighbors = 10;        // fewer within the radius: the point is not scored
  std::size_t max_query_points = 10000;  // scored points are every s-th map point, s chosen so
                                         // that at most this many are (neighbourhoods use all)
};

struct MapQuality {
  double mean_map_entropy = 0.0;        // nats; NaN when no point was scored
  double mean_plane_variance_m2 = 0.0;  // NaN when no point was scored
  std::size_t map_points = 0;           // after downsampling
  std::size_t scored_points = 0;
  std::size_t sparse_points = 0;  // queried, but fewer than min_neighbors neighbours
};

MapQuality map_quality(const registration::Cloud& merged, const MapQualitySettings& settings);

// 1/2 ln det(2 pi e Sigma): the differential entropy of a 3-D Gaussian.
double gaussian_entropy(double determinant);

}  // namespace granary::metrics
