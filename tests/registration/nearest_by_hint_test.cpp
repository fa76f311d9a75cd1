// NearestByHint against the k-d tree: the same nearest point from any hint, good, stale or
// none, for queries near the cloud and far from it.
#include "granary/registration/nearest_by_hint.hpp"

#include <gtest/gtest.h>

#include <random>

namespace granary::registration {
namespace {

Points floor_and_rings(std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.04, 0.04);
  Points points;
  for (int i = 0; i < 50; ++i) {
    for (int j = 0; j < 50; ++j) points.emplace_back(0.1 * i + jitter(rng), 0.1 * j + jitter(rng), 0.01 * jitter(rng));
  }
  for (int a = 0; a < 300; ++a) {
    const double t = 2.0 * M_PI * a / 300.0;
    points.emplace_back(2.5 + 7.0 * std::cos(t), 2.5 + 7.0 * std::sin(t), 0.5);
  }
  return points;
}

TEST(NearestByHintTest, EveryHintGivesTheTreesNearestPoint) {
  std::mt19937 rng(21);
  const Points target = floor_and_rings(rng);
  const KdTree tree(target);
  const NearestByHint nearest(target, tree);
  std::uniform_int_distribution<std::size_t> any(0, target.size() - 1);
  std::normal_distribution<double> step(0.0, 0.03);
  std::uniform_real_distribution<double> far(-12.0, 12.0);
  std::size_t checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::size_t from = any(rng);
    // Near a target point (a source point that has moved a little), or anywhere around.
    const Eigen::Vector3d q = trial % 4 == 3 ? Eigen::Vector3d(far(rng), far(rng), 0.2 * far(rng))
                                             : Eigen::Vector3d(target[from] + Eigen::Vector3d(step(rng), step(rng), step(rng)));
    std::size_t want = 0;
    double want_m2 = 0.0;
    ASSERT_TRUE(tree.nearest(q, want, want_m2));
    // The hint: the point it started from, a random one, the true answer, or none.
    for (std::size_t hint : {from, any(rng), want, NearestByHint::kNoHint}) {
      std::size_t got = 0;
      double got_m2 = 0.0;
      ASSERT_TRUE(nearest.nearest(q, hint, got, got_m2));
      ASSERT_EQ(got_m2, want_m2) << "trial " << trial << ", hint " << hint;
      ASSERT_EQ(got_m2, (target[got] - q).squaredNorm());
      ++checked;
    }
  }
  EXPECT_EQ(checked, 80000u);
}

TEST(NearestByHintTest, SmallTargetsAreAnswered) {
  const Points none;
  const KdTree empty_tree(none);
  std::size_t index = 0;
  double m2 = 0.0;
  EXPECT_FALSE(NearestByHint(none, empty_tree).nearest(Eigen::Vector3d::Zero(), 0, index, m2));

  const Points two = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)};
  const KdTree two_tree(two);
  const NearestByHint nearest(two, two_tree);  // lists longer than the cloud
  ASSERT_TRUE(nearest.nearest(Eigen::Vector3d(0.9, 0.0, 0.0), 0, index, m2));
  EXPECT_EQ(index, 1u);
  EXPECT_NEAR(m2, 0.01, 1e-12);
}

}  // namespace
}  // namespace granary::registration
