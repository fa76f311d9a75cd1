#include "granary/registration/kdtree.hpp"

#include <nanoflann.hpp>

namespace granary::registration {
namespace {

struct PointsAdaptor {
  const Points& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox&) const {
    return false;
  }
};

using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>, PointsAdaptor, 3,
                                                  std::size_t>;

}  // namespace

struct KdTree::Impl {
  explicit Impl(const Points& points)
      : adaptor{points}, index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
  PointsAdaptor adaptor;
  Index index;
};

KdTree::KdTree(const Points& points) : impl_(std::make_unique<Impl>(points)) {}
KdTree::~KdTree() = default;

bool KdTree::nearest(const Eigen::Vector3d& query, std::size_t& index, double& squared_distance_m2) const {
  if (impl_->adaptor.points.empty()) return false;
  return impl_->index.knnSearch(query.data(), 1, &index, &squared_distance_m2) == 1;
}

std::vector<std::size_t> KdTree::nearest_k(const Eigen::Vector3d& query, std::size_t k) const {
  std::vector<std::size_t> indices(k);
  std::vector<double> squared(k);
  const std::size_t found = impl_->index.knnSearch(query.data(), k, indices.data(), squared.data());
  indices.resize(found);
  return indices;
}

std::vector<std::size_t> KdTree::within(const Eigen::Vector3d& query, double radius_m) const {
  std::vector<std::pair<std::size_t, double>> matches;
  impl_->index.radiusSearch(query.data(), radius_m * radius_m, matches, nanoflann::SearchParams(32, 0.0f, true));
  std::vector<std::size_t> indices;
  indices.reserve(matches.size());
  for (const auto& m : matches) indices.push_back(m.first);
  return indices;
}

}  // namespace granary::registration
