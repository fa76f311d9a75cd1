#include "granary/registration/point_covariances.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>

namespace granary::registration {
namespace {

std::vector<std::size_t> neighbourhood(const Points& points, const KdTree& tree, std::size_t i, int k,
                                       const NativeSettings& settings) {
  std::vector<std::size_t> near = tree.nearest_k(points[i], static_cast<std::size_t>(k));
  if (settings.neighbourhood == CovarianceNeighbourhood::kRadius) {
    std::vector<std::size_t> ball = tree.within(points[i], settings.covariance_radius_m);
    if (ball.size() > near.size()) near = std::move(ball);
  }
  return near;
}

}  // namespace

SurfaceModel estimate_surfaces(const Points& points, const KdTree& tree, int k, const NativeSettings& settings) {
  SurfaceModel model;
  model.covariances.assign(points.size(), Eigen::Matrix3d::Identity());
  model.normals.assign(points.size(), Eigen::Vector3d::Zero());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 64), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const std::vector<std::size_t> near = neighbourhood(points, tree, i, k, settings);
      if (near.size() < 3) continue;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (std::size_t j : near) mean += points[j];
      mean /= static_cast<double>(near.size());
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      for (std::size_t j : near) covariance += (points[j] - mean) * (points[j] - mean).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
      eigen.computeDirect(covariance);
      const Eigen::Vector3d lambda = eigen.eigenvalues();                   // ascending
      if (lambda[0] > settings.max_normal_ambiguity * lambda[1]) continue;  // no clear normal: stays I
      const Eigen::Matrix3d U = eigen.eigenvectors();                       // U.col(0) is the normal
      const Eigen::Vector3d plane(settings.plane_epsilon, 1.0, 1.0);
      model.covariances[i] = U * plane.asDiagonal() * U.transpose();
      model.normals[i] = U.col(0).normalized();
    }
  });
  return model;
}

}  // namespace granary::registration
