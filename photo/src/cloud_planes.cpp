#include "granary/photo/cloud_planes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

namespace granary::photo {

struct CloudPlanes::Index {
  struct Adaptor {
    const std::vector<Eigen::Vector3d>* points;
    std::size_t kdtree_get_point_count() const { return points->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[i][static_cast<Eigen::Index>(d)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>, Adaptor, 3, std::size_t>;
  Adaptor adaptor;
  Tree tree;
  explicit Index(const std::vector<Eigen::Vector3d>* points)
      : adaptor{points}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
};

CloudPlanes::CloudPlanes(std::vector<Eigen::Vector3d> cloud) : cloud_(std::move(cloud)) {
  index_ = std::make_unique<Index>(&cloud_);
  index_->tree.buildIndex();
}

CloudPlanes::~CloudPlanes() = default;

LocalPlane CloudPlanes::fit(const Eigen::Vector3d& query, const PlaneFitSettings& s) const {
  LocalPlane plane;
  const auto k = static_cast<std::size_t>(std::max(3, s.neighbours));
  if (cloud_.size() < k) return plane;
  std::vector<std::size_t> ids(k);
  std::vector<double> d2(k);
  const std::size_t found = index_->tree.knnSearch(query.data(), k, ids.data(), d2.data());
  if (found < k) return plane;
  plane.radius_m = std::sqrt(*std::max_element(d2.begin(), d2.end()));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i : ids) mean += cloud_[i];
  mean /= static_cast<double>(k);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i : ids) cov += (cloud_[i] - mean) * (cloud_[i] - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / static_cast<double>(k));
  plane.centroid = mean;
  plane.normal = eig.eigenvectors().col(0);
  plane.directions[0] = eig.eigenvectors().col(2);
  plane.directions[1] = eig.eigenvectors().col(1);
  plane.rms_m = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
  plane.span_m = std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
  plane.valid = plane.radius_m <= s.max_radius_m && plane.rms_m <= s.max_rms_m && plane.span_m >= s.min_span_m;
  return plane;
}

double normal_angle_rad(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, c));
}

}  // namespace granary::photo
