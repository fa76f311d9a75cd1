// A k-d tree over 3-D points (nanoflann) for the native engine's neighbour searches. Queries are
// const and safe from many threads; ties resolve the same way whatever the thread count.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

namespace granary::registration {

using Points = std::vector<Eigen::Vector3d>;

class KdTree {
 public:
  // Keeps a reference to points: they must outlive the tree and stay unchanged.
  explicit KdTree(const Points& points);
  ~KdTree();
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  // The nearest point; false when the tree is empty.
  bool nearest(const Eigen::Vector3d& query, std::size_t& index, double& squared_distance_m2) const;
  // Up to k nearest points, nearest first.
  std::vector<std::size_t> nearest_k(const Eigen::Vector3d& query, std::size_t k) const;
  // Every point within radius_m, nearest first.
  std::vector<std::size_t> within(const Eigen::Vector3d& query, double radius_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granary::registration
