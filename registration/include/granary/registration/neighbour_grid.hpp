// The k nearest neighbours of every point of a cloud, within the cloud: the set KdTree::nearest_k
// gives for each point in turn, faster for the k of a covariance (docs/benchmarks.md,
// BM_AllNearest).
//
// A k-d tree pays for a large k in its search: the bound on the k-th distance is loose until k
// points are in, and every insertion keeps them sorted. Here the points are binned into cubic
// cells somewhat wider than a typical k-th neighbour distance; a cell's 27-cell block is gathered
// once for all the points in the cell, and a point's k nearest among the block are its k nearest
// in the cloud whenever the k-th of them is closer than the block's nearest face (no point
// outside the block can then be closer). Points whose k nearest reach past the block (a sparse
// ring, an outlier) are answered by the k-d tree. Distances are ranked in single precision, ties
// (equal there) by the lower index: two candidates for the k-th place within a part in 10^7 of
// each other may be taken the other way round from the tree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "granary/registration/kdtree.hpp"

namespace granary::registration {

class NeighbourGrid {
 public:
  // The k nearest of one point, asked for as often as needed (a neighbourhood that grows).
  class Nearest {
   public:
    // Up to k indices, in no particular order (but the same whatever the thread count).
    std::vector<std::size_t> operator()(std::size_t k) const;

   private:
    friend class NeighbourGrid;
    // A candidate as one integer: its squared distance in single precision (whose bit pattern
    // orders as the value does, for values >= 0) above its index, so that one integer
    // comparison orders candidates by distance and then by index.
    using Candidate = std::uint64_t;
    // The candidates within a squared distance (all of them when there are fewer than k).
    void gather(double below_m2, std::size_t k) const;

    Eigen::Vector3d query_;
    double face_squared_m2_ = 0.0;  // squared distance to the block's nearest face
    const KdTree* tree_ = nullptr;
    const Points* points_ = nullptr;
    const std::vector<double>* squared_m2_ = nullptr;   // to each of the block's points
    const std::vector<std::uint32_t>* block_ = nullptr;  // their indices
    mutable std::vector<Candidate> candidates_;
    // The last k-th distance found in the cell: the next point's k nearest are looked for among
    // the candidates within a margin of it first. A guess only: it prunes nothing that could be
    // among the k nearest, whatever it is (but it orders what is returned).
    mutable double last_kth_m2_ = 0.0;
  };

  // TREE must be built over POINTS; K is the neighbourhood size the cells are sized for.
  NeighbourGrid(const Points& points, const KdTree& tree, std::size_t k);

  // visit(i, nearest) for every point i, in parallel over the cells. Each point's neighbours
  // depend on the cloud alone, not on the thread count or the order of the visits.
  void for_each_point(const std::function<void(std::size_t, const Nearest&)>& visit) const;

  double cell_m() const { return cell_m_; }

 private:
  struct Cell {
    std::int64_t key;
    std::uint32_t begin, end;  // into order_
  };
  std::int64_t key_of(const Eigen::Vector3d& p) const;
  // The points of the 27 cells around cell (cx, cy, cz), appended to BLOCK cell by cell.
  void gather_block(std::int64_t cx, std::int64_t cy, std::int64_t cz, std::vector<std::uint32_t>* block) const;

  const Points& points_;
  const KdTree& tree_;
  double cell_m_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::vector<std::uint32_t> order_;  // point indices, by cell
  std::vector<Cell> cells_;           // by key
};

}  // namespace granary::registration
