// The nearest target point of a query that has moved a little since its last answer, as a
// registration's source points do from one iteration to the next: looked for first among the
// last answer's own nearest target neighbours, then, when those cannot be shown to hold it, in
// the k-d tree. Exact either way (ties in distance aside):
//
// with j the last answer, d its distance to the query q and r the distance from j to the
// farthest point of its list (every point nearer j than r is in the list), any point n at most d
// from q lies within 2d of j; so when 2d < r, the nearest of q is j or in j's list.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "granary/registration/kdtree.hpp"

namespace granary::registration {

class NearestByHint {
 public:
  static constexpr std::size_t kNoHint = std::numeric_limits<std::size_t>::max();

  // TREE must be built over TARGET; each target point keeps its list_size nearest.
  NearestByHint(const Points& target, const KdTree& tree, std::size_t list_size = 8);

  // The nearest target point of QUERY; HINT is the last answer for the same source point, or
  // kNoHint. False when the target is empty.
  bool nearest(const Eigen::Vector3d& query, std::size_t hint, std::size_t& index, double& squared_m2) const;

 private:
  const Points& target_;
  const KdTree& tree_;
  std::size_t list_size_ = 0;
  std::vector<std::uint32_t> lists_;  // list_size_ per target point (the point itself among them)
  std::vector<double> reach_m2_;      // squared distance to each list's farthest point
};

}  // namespace granary::registration
