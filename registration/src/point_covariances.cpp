#include "granary/registration/point_covariances.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "granary/registration/neighbour_grid.hpp"

namespace granary::registration {
namespace {

// The scatter (n times the covariance) of the neighbours, in one pass in coordinates relative
// to the point whose neighbourhood it is (ORIGIN): they are small there, so the sums of squares
// lose nothing to the cloud's offset from the world's origin, as they would in world coordinates.
Eigen::Matrix3d scatter_of(const Points& points, const std::vector<std::size_t>& near, const Eigen::Vector3d& origin) {
  double sx = 0, sy = 0, sz = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (std::size_t j : near) {
    const double x = points[j].x() - origin.x(), y = points[j].y() - origin.y(), z = points[j].z() - origin.z();
    sx += x;
    sy += y;
    sz += z;
    xx += x * x;
    xy += x * y;
    xz += x * z;
    yy += y * y;
    yz += y * z;
    zz += z * z;
  }
  const double n = static_cast<double>(near.size());
  const Eigen::Vector3d mean(sx / n, sy / n, sz / n);
  Eigen::Matrix3d scatter;
  scatter << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  scatter -= n * mean * mean.transpose();
  return scatter;
}

// The neighbourhood's scatter matrix (its scale does not matter: the plane is rebuilt from the
// eigenvectors alone).
Eigen::Matrix3d neighbourhood_covariance(const Points& points, const KdTree& tree, std::size_t i,
                                         const NeighbourGrid::Nearest& nearest, int k, const NativeSettings& settings,
                                         std::size_t& count) {
  std::vector<std::size_t> near = nearest(static_cast<std::size_t>(k));
  if (settings.neighbourhood == CovarianceNeighbourhood::kRadius) {
    std::vector<std::size_t> ball = tree.within(points[i], settings.covariance_radius_m);
    if (ball.size() > near.size()) near = std::move(ball);
  }
  count = near.size();
  if (near.size() < 3) return Eigen::Matrix3d::Identity();
  Eigen::Matrix3d scatter = scatter_of(points, near, points[i]);
  if (settings.neighbourhood != CovarianceNeighbourhood::kSpanning) return scatter;
  const double min_span_sq = settings.covariance_min_span_m * settings.covariance_min_span_m;
  for (int grown = 2 * k; grown <= 2 * settings.covariance_max_k; grown *= 2) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(scatter, Eigen::EigenvaluesOnly);
    if (eigen.eigenvalues()[1] >= min_span_sq * static_cast<double>(near.size())) break;
    const std::size_t want = static_cast<std::size_t>(std::min(grown, settings.covariance_max_k));
    if (want <= near.size()) break;
    near = nearest(want);
    if (near.size() <= count) break;  // the cloud has no more points
    count = near.size();
    scatter = scatter_of(points, near, points[i]);
  }
  return scatter;
}

}  // namespace

SurfaceModel estimate_surfaces(const Points& points, const KdTree& tree, int k, const NativeSettings& settings) {
  SurfaceModel model;
  model.covariances.assign(points.size(), Eigen::Matrix3d::Identity());
  model.normals.assign(points.size(), Eigen::Vector3d::Zero());
  const NeighbourGrid grid(points, tree, static_cast<std::size_t>(std::max(k, 1)));
  grid.for_each_point([&](std::size_t i, const NeighbourGrid::Nearest& nearest) {
    std::size_t count = 0;
    const Eigen::Matrix3d covariance = neighbourhood_covariance(points, tree, i, nearest, k, settings, count);
    if (count < 3) return;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(covariance);
    const Eigen::Vector3d lambda = eigen.eigenvalues();                   // ascending
    if (lambda[0] > settings.max_normal_ambiguity * lambda[1]) return;  // no clear normal: stays I
    const Eigen::Matrix3d U = eigen.eigenvectors();                       // U.col(0) is the normal
    const Eigen::Vector3d plane(settings.plane_epsilon, 1.0, 1.0);
    model.covariances[i] = U * plane.asDiagonal() * U.transpose();
    model.normals[i] = U.col(0).normalized();
  });
  return model;
}

}  // namespace granary::registration
