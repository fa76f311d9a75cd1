#include "granary/registration/neighbour_grid.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace granary::registration {
namespace {

constexpr int kKeyBits = 21;  // per axis: cells are numbered 0 .. 2^21 - 1 from the cloud's corner
constexpr std::int64_t kKeyLimit = (std::int64_t{1} << kKeyBits) - 2;
constexpr std::int64_t kOutside = -1;  // a non-finite point: answered by the tree
constexpr std::size_t kSample = 128;   // points whose k-th distance sizes the cells
// Cell width over the typical k-th neighbour distance. Any width gives the same answers, only
// the time differs: narrow cells send more points, whose k nearest reach past their block, to
// the tree; wide ones cost more distances a point. On registration_bench's clouds
// (BM_AllNearest) 1.3 and 1.6 were about equally fast and 1.0 slower; this lies between.
constexpr double kCellPerKth = 1.5;

bool finite(const Eigen::Vector3d& p) { return p.allFinite(); }

// The median k-th neighbour distance over an even sample of the cloud. A point's block reaches at
// least one cell width beyond it on every side, so a point whose k-th neighbour is nearer than
// that is answered by its block wherever it lies in its cell.
double typical_kth_distance(const Points& points, const KdTree& tree, std::size_t k) {
  std::vector<double> kth;
  const std::size_t step = std::max<std::size_t>(1, points.size() / kSample);
  for (std::size_t i = 0; i < points.size(); i += step) {
    if (!finite(points[i])) continue;
    const std::vector<std::size_t> near = tree.nearest_k(points[i], k);
    if (near.empty()) continue;
    kth.push_back((points[near.back()] - points[i]).norm());
  }
  if (kth.empty()) return 1.0;
  std::nth_element(kth.begin(), kth.begin() + kth.size() / 2, kth.end());
  return kth[kth.size() / 2];
}

}  // namespace

NeighbourGrid::NeighbourGrid(const Points& points, const KdTree& tree, std::size_t k) : points_(points), tree_(tree) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    if (!finite(p)) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (lo.x() > hi.x()) return;  // no finite point: every query goes to the tree
  origin_ = lo;
  cell_m_ = typical_kth_distance(points, tree, std::max<std::size_t>(1, k)) * kCellPerKth;
  // Cells at least a millionth of the cloud's extent (duplicates have a k-th distance of zero),
  // and few enough per axis for the key.
  const double extent = (hi - lo).maxCoeff();
  cell_m_ = std::max({cell_m_, extent * 1e-6, extent / static_cast<double>(kKeyLimit), 1e-9});

  std::vector<std::pair<std::int64_t, std::uint32_t>> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) keyed[i] = {key_of(points[i]), static_cast<std::uint32_t>(i)};
  std::sort(keyed.begin(), keyed.end());
  order_.reserve(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    order_.push_back(keyed[i].second);
    if (cells_.empty() || cells_.back().key != keyed[i].first) {
      cells_.push_back({keyed[i].first, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i)});
    }
    ++cells_.back().end;
  }
}

std::int64_t NeighbourGrid::key_of(const Eigen::Vector3d& p) const {
  if (!finite(p)) return kOutside;
  std::int64_t key = 0;
  for (int a = 2; a >= 0; --a) {
    const auto c = static_cast<std::int64_t>(std::floor((p[a] - origin_[a]) / cell_m_));
    key = (key << kKeyBits) | std::clamp<std::int64_t>(c, 0, kKeyLimit);
  }
  return key;
}

void NeighbourGrid::gather_block(std::int64_t cx, std::int64_t cy, std::int64_t cz,
                                 std::vector<std::uint32_t>* block) const {
  for (std::int64_t kz = cz - 1; kz <= cz + 1; ++kz) {
    for (std::int64_t ky = cy - 1; ky <= cy + 1; ++ky) {
      for (std::int64_t kx = cx - 1; kx <= cx + 1; ++kx) {
        if (kx < 0 || ky < 0 || kz < 0) continue;
        const std::int64_t key = (kz << (2 * kKeyBits)) | (ky << kKeyBits) | kx;
        const auto it = std::lower_bound(cells_.begin(), cells_.end(), key,
                                         [](const Cell& a, std::int64_t b) { return a.key < b; });
        if (it != cells_.end() && it->key == key) {
          block->insert(block->end(), order_.begin() + it->begin, order_.begin() + it->end);
        }
      }
    }
  }
}

void NeighbourGrid::for_each_point(const std::function<void(std::size_t, const Nearest&)>& visit) const {
  const std::int64_t mask = (std::int64_t{1} << kKeyBits) - 1;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells_.size(), 4), [&](const auto& range) {
    std::vector<std::uint32_t> block;
    std::vector<double> x, y, z, squared;
    Nearest nearest;
    nearest.tree_ = &tree_;
    nearest.points_ = &points_;
    nearest.squared_m2_ = &squared;
    nearest.block_ = &block;
    for (std::size_t c = range.begin(); c != range.end(); ++c) {
      const Cell& cell = cells_[c];
      block.clear();
      // The guess starts afresh in every cell, so that a point's answer (its order too) does not
      // depend on which cells the same thread visited before.
      nearest.last_kth_m2_ = 0.0;
      if (cell.key == kOutside) {
        for (std::uint32_t o = cell.begin; o != cell.end; ++o) {
          squared.clear();
          nearest.query_ = points_[order_[o]];
          nearest.face_squared_m2_ = 0.0;
          visit(order_[o], nearest);
        }
        continue;
      }
      const std::int64_t cx = cell.key & mask, cy = (cell.key >> kKeyBits) & mask, cz = cell.key >> (2 * kKeyBits);
      gather_block(cx, cy, cz, &block);
      // The block's coordinates side by side, so that the distances below vectorise.
      const std::size_t n = block.size();
      x.resize(n);
      y.resize(n);
      z.resize(n);
      squared.resize(n);
      for (std::size_t b = 0; b < n; ++b) {
        const Eigen::Vector3d& p = points_[block[b]];
        x[b] = p.x();
        y[b] = p.y();
        z[b] = p.z();
      }
      const Eigen::Vector3d block_lo = origin_ + cell_m_ * Eigen::Vector3d(cx - 1, cy - 1, cz - 1);
      const Eigen::Vector3d block_hi = block_lo + Eigen::Vector3d::Constant(3.0 * cell_m_);
      for (std::uint32_t o = cell.begin; o != cell.end; ++o) {
        const Eigen::Vector3d& q = points_[order_[o]];
        const double qx = q.x(), qy = q.y(), qz = q.z();
        for (std::size_t b = 0; b < n; ++b) {
          const double dx = x[b] - qx, dy = y[b] - qy, dz = z[b] - qz;
          squared[b] = dx * dx + dy * dy + dz * dz;
        }
        // Zero when q lies outside its block (only by rounding at a cell's edge): the tree answers.
        const double face = std::min((q - block_lo).minCoeff(), (block_hi - q).minCoeff());
        nearest.query_ = q;
        nearest.face_squared_m2_ = face > 0.0 ? face * face : 0.0;
        visit(order_[o], nearest);
      }
    }
  });
}

void NeighbourGrid::Nearest::gather(double below_m2, std::size_t k) const {
  const std::vector<double>& d = *squared_m2_;
  const std::vector<std::uint32_t>& index = *block_;
  candidates_.resize(d.size());
  std::size_t kept = 0;
  for (std::size_t b = 0; b < d.size(); ++b) {
    const float f = static_cast<float>(d[b]);
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    candidates_[kept] = (std::uint64_t{bits} << 32) | index[b];
    kept += d[b] < below_m2 ? 1 : 0;
  }
  candidates_.resize(kept);
  if (kept >= k || below_m2 == std::numeric_limits<double>::infinity()) return;
  gather(std::numeric_limits<double>::infinity(), k);
}

std::vector<std::size_t> NeighbourGrid::Nearest::operator()(std::size_t k) const {
  if (k == 0) return {};
  if (squared_m2_->size() >= k) {
    // Every candidate closer than the margin is kept, so when k of them are, the k nearest of
    // the block are among them.
    const double margin = last_kth_m2_ > 0.0 ? 1.3 * last_kth_m2_ : std::numeric_limits<double>::infinity();
    gather(margin, k);
    std::vector<Candidate>& c = candidates_;
    const auto kth = c.begin() + static_cast<std::ptrdiff_t>(k - 1);
    std::nth_element(c.begin(), kth, c.end());
    const double kth_m2 = ((*points_)[static_cast<std::uint32_t>(*kth)] - query_).squaredNorm();
    last_kth_m2_ = kth_m2;
    if (kth_m2 < face_squared_m2_) {
      std::vector<std::size_t> out(k);
      for (std::size_t j = 0; j < k; ++j) out[j] = static_cast<std::uint32_t>(c[j]);
      return out;
    }
  }
  return tree_->nearest_k(query_, k);
}

}  // namespace granary::registration
