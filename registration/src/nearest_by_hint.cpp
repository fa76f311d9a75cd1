#include "granary/registration/nearest_by_hint.hpp"

#include <algorithm>

#include "granary/registration/neighbour_grid.hpp"

namespace granary::registration {

NearestByHint::NearestByHint(const Points& target, const KdTree& tree, std::size_t list_size)
    : target_(target), tree_(tree), list_size_(std::min(list_size, target.size())) {
  if (list_size_ == 0) return;
  lists_.resize(target.size() * list_size_);
  reach_m2_.assign(target.size(), 0.0);
  const NeighbourGrid grid(target, tree, list_size_);
  grid.for_each_point([&](std::size_t j, const NeighbourGrid::Nearest& nearest) {
    const std::vector<std::size_t> near = nearest(list_size_);
    double reach = 0.0;
    for (std::size_t n = 0; n < list_size_; ++n) {
      lists_[j * list_size_ + n] = static_cast<std::uint32_t>(near[n]);
      reach = std::max(reach, (target_[near[n]] - target_[j]).squaredNorm());
    }
    // Less a part in 10^6: the grid ranks in single precision, so a point a part in 10^7 nearer
    // than the list's farthest may have been left out.
    reach_m2_[j] = reach * (1.0 - 1e-6);
  });
}

bool NearestByHint::nearest(const Eigen::Vector3d& query, std::size_t hint, std::size_t& index,
                            double& squared_m2) const {
  if (hint < target_.size() && list_size_ > 0) {
    const double hint_m2 = (target_[hint] - query).squaredNorm();
    if (4.0 * hint_m2 < reach_m2_[hint]) {
      const std::uint32_t* list = &lists_[hint * list_size_];
      std::size_t best = hint;
      double best_m2 = hint_m2;
      for (std::size_t n = 0; n < list_size_; ++n) {
        const double d2 = (target_[list[n]] - query).squaredNorm();
        if (d2 < best_m2 || (d2 == best_m2 && list[n] < best)) {
          best = list[n];
          best_m2 = d2;
        }
      }
      index = best;
      squared_m2 = best_m2;
      return true;
    }
  }
  return tree_.nearest(query, index, squared_m2);
}

}  // namespace granary::registration
