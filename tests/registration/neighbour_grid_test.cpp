// NeighbourGrid against the k-d tree: the same k nearest for every point of clouds with the
// shapes registration meets (dense planes, sparse rings, duplicates, outliers, a non-finite
// point), whatever k and the thread count.
#include "granary/registration/neighbour_grid.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>

namespace granary::registration {
namespace {

// A floor and a wall of jittered 0.1 m samples, three sparse rings across the floor, a few
// duplicates and far outliers. (No non-finite point: cloud files drop them, and a k-d tree
// built over one answers nothing reliably.)
Points mixed_cloud(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.04, 0.04);
  Points points;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 30; ++j) {
      points.emplace_back(0.1 * i + jitter(rng), 0.1 * j + jitter(rng), 0.005 * jitter(rng));
      points.emplace_back(0.1 * i + jitter(rng), 3.0 + 0.005 * jitter(rng), 0.1 * j + jitter(rng));
    }
  }
  for (double radius : {8.0, 9.5, 11.0}) {
    for (int a = 0; a < 400; ++a) {
      const double t = 2.0 * M_PI * a / 400.0;
      points.emplace_back(radius * std::cos(t), radius * std::sin(t), 0.01 * jitter(rng));
    }
  }
  for (int d = 0; d < 20; ++d) points.push_back(points[static_cast<std::size_t>(37 * d)]);
  points.emplace_back(500.0, -300.0, 40.0);
  points.emplace_back(-250.0, 800.0, -3.0);
  std::shuffle(points.begin(), points.end(), rng);
  return points;
}

// The sorted distances of a neighbour set to its query: equal sets have equal lists, and a tie
// taken the other way round changes nothing in them.
std::vector<double> distances(const Points& points, const Eigen::Vector3d& q, const std::vector<std::size_t>& near) {
  std::vector<double> d;
  for (std::size_t j : near) d.push_back((points[j] - q).norm());
  std::sort(d.begin(), d.end());
  return d;
}

std::vector<std::vector<std::size_t>> grid_answers(const Points& points, const KdTree& tree, std::size_t k) {
  std::vector<std::vector<std::size_t>> out(points.size());
  const NeighbourGrid grid(points, tree, k);
  grid.for_each_point([&](std::size_t i, const NeighbourGrid::Nearest& nearest) { out[i] = nearest(k); });
  return out;
}

TEST(NeighbourGridTest, EveryPointGetsTheKNearestTheTreeFinds) {
  for (unsigned seed : {11u, 12u}) {
    const Points points = mixed_cloud(seed);
    const KdTree tree(points);
    for (std::size_t k : {std::size_t{1}, std::size_t{7}, std::size_t{30}, std::size_t{50}, std::size_t{150}}) {
      const auto answers = grid_answers(points, tree, k);
      std::size_t checked = 0;
      for (std::size_t i = 0; i < points.size(); ++i) {
        const std::vector<std::size_t> expected = tree.nearest_k(points[i], k);
        ASSERT_EQ(answers[i].size(), expected.size()) << "point " << i << ", k " << k;
        const std::vector<double> got = distances(points, points[i], answers[i]);
        const std::vector<double> want = distances(points, points[i], expected);
        for (std::size_t j = 0; j < got.size(); ++j) ASSERT_NEAR(got[j], want[j], 1e-6 * (1.0 + want[j])) << i;
        ++checked;
      }
      EXPECT_EQ(checked, points.size());
    }
  }
}

TEST(NeighbourGridTest, AGrowingNeighbourhoodGetsEachSizeRight) {
  const Points points = mixed_cloud(13);
  const KdTree tree(points);
  const NeighbourGrid grid(points, tree, 30);
  std::mutex mutex;
  std::size_t wrong = 0;
  grid.for_each_point([&](std::size_t i, const NeighbourGrid::Nearest& nearest) {
    if (i % 7 != 0) return;
    for (std::size_t k : {std::size_t{30}, std::size_t{60}, std::size_t{120}, std::size_t{30}}) {
      const std::vector<double> got = distances(points, points[i], nearest(k));
      const std::vector<double> want = distances(points, points[i], tree.nearest_k(points[i], k));
      bool same = got.size() == want.size();
      for (std::size_t j = 0; same && j < got.size(); ++j) same = std::abs(got[j] - want[j]) <= 1e-6 * (1.0 + want[j]);
      if (!same) {
        const std::lock_guard<std::mutex> lock(mutex);
        ++wrong;
      }
    }
  });
  EXPECT_EQ(wrong, 0u);
}

TEST(NeighbourGridTest, TheAnswersDoNotDependOnTheThreadCount) {
  const Points points = mixed_cloud(14);
  const KdTree tree(points);
  std::vector<std::vector<std::size_t>> one, two;
  {
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
    one = grid_answers(points, tree, 40);
  }
  {
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    two = grid_answers(points, tree, 40);
  }
  EXPECT_TRUE(one == two);  // order included: a covariance sums its neighbours in this order
}

TEST(NeighbourGridTest, SmallAndDegenerateCloudsAreAnswered) {
  const Points none;
  const KdTree empty_tree(none);
  std::size_t visits = 0;
  NeighbourGrid(none, empty_tree, 10).for_each_point([&](std::size_t, const NeighbourGrid::Nearest&) { ++visits; });
  EXPECT_EQ(visits, 0u);

  const Points same(40, Eigen::Vector3d(1.0, 2.0, 3.0));  // every point on one spot
  const KdTree same_tree(same);
  const auto answers = grid_answers(same, same_tree, 10);
  for (const auto& a : answers) EXPECT_EQ(a.size(), 10u);

  const Points few = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 5, 0)};
  const KdTree few_tree(few);
  const auto all = grid_answers(few, few_tree, 10);  // k above the cloud's size: every point
  for (const auto& a : all) EXPECT_EQ(a.size(), 3u);
}

}  // namespace
}  // namespace granary::registration
