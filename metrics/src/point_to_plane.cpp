#include "granary/metrics/point_to_plane.hpp"

#include <pcl/common/centroid.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace granary::metrics {

PointToPlaneError point_to_plane_error(const registration::Cloud& source, const registration::Cloud& target,
                                       const PointToPlaneSettings& settings) {
  PointToPlaneError out;
  out.source_points = source.size();
  out.mean_m = std::numeric_limits<double>::quiet_NaN();
  out.median_m = out.mean_m;
  out.rmse_m = out.mean_m;
  if (source.empty() || target.size() < static_cast<std::size_t>(std::max(settings.k, 3))) return out;

  pcl::KdTreeFLANN<registration::Point> tree;
  tree.setInputCloud(pcl::make_shared<registration::Cloud>(target));
  std::vector<int> index(settings.k);
  std::vector<float> sq_distance(settings.k);
  const double max_sq = settings.max_neighbor_distance_m * settings.max_neighbor_distance_m;
  std::vector<double> distances;
  distances.reserve(source.size());
  for (const auto& p : source) {
    const int found = tree.nearestKSearch(p, settings.k, index, sq_distance);
    if (found < 3 || sq_distance[0] > max_sq) continue;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    Eigen::Vector4d centroid = Eigen::Vector4d::Zero();
    index.resize(found);
    pcl::computeMeanAndCovarianceMatrix(target, index, covariance, centroid);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    index.resize(settings.k);
    const Eigen::Vector3d eigenvalues = solver.eigenvalues();  // ascending
    if (!(eigenvalues[1] >= settings.min_planar_spread * eigenvalues[2])) {
      ++out.not_planar_points;
      continue;
    }
    const Eigen::Vector3d normal = solver.eigenvectors().col(0);  // smallest eigenvalue
    distances.push_back(std::abs(normal.dot(p.getVector3fMap().cast<double>() - centroid.head<3>())));
  }
  out.scored_points = distances.size();
  if (distances.empty()) return out;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (double d : distances) {
    sum += d;
    sum_sq += d * d;
  }
  out.mean_m = sum / distances.size();
  out.rmse_m = std::sqrt(sum_sq / distances.size());
  const std::size_t mid = distances.size() / 2;
  std::nth_element(distances.begin(), distances.begin() + mid, distances.end());
  out.median_m = distances[mid];
  if (distances.size() % 2 == 0) {
    out.median_m = 0.5 * (out.median_m + *std::max_element(distances.begin(), distances.begin() + mid));
  }
  return out;
}

SymmetricPointToPlaneError symmetric_point_to_plane_error(const registration::Cloud& source_points,
                                                          const registration::Cloud& source_surface,
                                                          const registration::Cloud& target_points,
                                                          const registration::Cloud& target_surface,
                                                          const PointToPlaneSettings& settings) {
  SymmetricPointToPlaneError out;
  out.source_to_target = point_to_plane_error(source_points, target_surface, settings);
  out.target_to_source = point_to_plane_error(target_points, source_surface, settings);
  const PointToPlaneError& a = out.source_to_target;
  const PointToPlaneError& b = out.target_to_source;
  PointToPlaneError& s = out.symmetric;
  s.scored_points = a.scored_points + b.scored_points;
  s.source_points = a.source_points + b.source_points;
  s.not_planar_points = a.not_planar_points + b.not_planar_points;
  s.mean_m = 0.5 * (a.mean_m + b.mean_m);  // NaN propagates: a direction with no score
  s.median_m = 0.5 * (a.median_m + b.median_m);
  s.rmse_m = std::sqrt(0.5 * (a.rmse_m * a.rmse_m + b.rmse_m * b.rmse_m));
  return out;
}

SymmetricPointToPlaneError pair_point_to_plane_error(const registration::PreparedPair& pair,
                                                     const Eigen::Isometry3d& correction,
                                                     const PointToPlaneSettings& settings) {
  const auto source_points = registration::transformed(*pair.source_base, correction);
  const auto source_surface = registration::transformed(*pair.source_cropped_base, correction);
  return symmetric_point_to_plane_error(*source_points, *source_surface, *pair.target_base, *pair.target_cropped_base,
                                        settings);
}

}  // namespace granary::metrics
