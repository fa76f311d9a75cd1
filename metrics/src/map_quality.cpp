#include "granary/metrics/map_quality.hpp"

#include <pcl/common/centroid.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "granary/core/units.hpp"
#include "granary/registration/preprocess.hpp"

namespace granary::metrics {

double gaussian_entropy(double determinant) {
  constexpr double two_pi_e = 2.0 * core::kPi * 2.718281828459045;
  return 0.5 * std::log(two_pi_e * two_pi_e * two_pi_e * determinant);
}

MapQuality map_quality(const registration::Cloud& merged, const MapQualitySettings& settings) {
  MapQuality out;
  out.mean_map_entropy = std::numeric_limits<double>::quiet_NaN();
  out.mean_plane_variance_m2 = out.mean_map_entropy;
  const registration::Cloud::Ptr map =
      settings.voxel_leaf_m > 0.0
          ? registration::voxel_downsample(merged, settings.voxel_leaf_m, "evaluation.map_voxel_leaf_m")
          : pcl::make_shared<registration::Cloud>(merged);
  out.map_points = map->size();
  if (map->empty()) return out;

  pcl::KdTreeFLANN<registration::Point> tree;
  tree.setInputCloud(map);
  const std::size_t max_query = std::max<std::size_t>(settings.max_query_points, 1);
  const std::size_t stride = (map->size() + max_query - 1) / max_query;
  std::vector<int> index;
  std::vector<float> sq_distance;
  double entropy_sum = 0.0;
  double variance_sum = 0.0;
  for (std::size_t i = 0; i < map->size(); i += stride) {
    const int found = tree.radiusSearch((*map)[i], settings.radius_m, index, sq_distance);
    if (found < static_cast<int>(std::max<std::size_t>(settings.min_neighbors, 4))) {
      ++out.sparse_points;
      continue;
    }
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    Eigen::Vector4d centroid = Eigen::Vector4d::Zero();
    pcl::computeMeanAndCovarianceMatrix(*map, index, covariance, centroid);  // normalised by N
    const Eigen::Vector3d eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues();
    const double determinant = eigenvalues.prod();
    if (!(determinant > 0.0)) {  // exactly flat neighbourhood: entropy -infinity, not a number
      ++out.sparse_points;
      continue;
    }
    entropy_sum += gaussian_entropy(determinant);
    variance_sum += std::max(eigenvalues[0], 0.0);
    ++out.scored_points;
  }
  if (out.scored_points > 0) {
    out.mean_map_entropy = entropy_sum / out.scored_points;
    out.mean_plane_variance_m2 = variance_sum / out.scored_points;
  }
  return out;
}

}  // namespace granary::metrics
