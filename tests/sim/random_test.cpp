// The casting loop's single-precision draws (random.hpp) against their definitions: uniforms
// strictly inside (0, 1), the tabulated normal against the exact quantile, and the moments of a
// million counter-based normals.
#include "granary/sim/random.hpp"

#include <gtest/gtest.h>

#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <cstdint>

namespace granary::sim {
namespace {

double exact_quantile(double u) { return -std::sqrt(2.0) * boost::math::erfc_inv(2.0 * u); }

// The normal the bits stand for: the cell (top 12 bits) plus a fraction of the next `digits`
// bits (23 inside, 41 in the outermost cells), by symmetry in the upper half, where u itself
// would lose the digits that matter.
double normal_of(std::uint64_t bits, int digits) {
  const double cell = static_cast<double>(bits >> 52);
  const std::uint64_t mask = (1ULL << digits) - 1;
  const double frac = (static_cast<double>((bits >> (52 - digits)) & mask) + 0.5) / static_cast<double>(mask + 1);
  if (cell >= kNormalCells / 2) return -exact_quantile((kNormalCells - cell - frac) / kNormalCells);
  return exact_quantile((cell + frac) / kNormalCells);
}

TEST(RandomTest, SinglePrecisionUniformsStayStrictlyInsideTheUnitInterval) {
  EXPECT_GT(uniform01f_from_bits(0), 0.0f);
  EXPECT_LT(uniform01f_from_bits(~0ULL), 1.0f);
  EXPECT_FLOAT_EQ(uniform01f_from_bits(1ULL << 63), 0.5f + 0.5f / 8388608.0f);
}

TEST(RandomTest, TabulatedNormalFollowsTheExactQuantile) {
  const float* pairs = normal_quantile_pairs();
  double tail = 0.0, near_tail = 0.0, inside = 0.0;  // worst absolute errors
  for (std::uint64_t cell = 0; cell < kNormalCells; ++cell) {
    // The cell's ends and interior; the last, every fraction bit set, made the exact upper tail
    // infinite before it went by symmetry.
    for (std::uint64_t step : {0ULL, 1ULL << 40, 1ULL << 50, (1ULL << 52) - 1}) {
      const std::uint64_t bits = (cell << 52) | step;
      const bool outermost = cell == 0 || cell == kNormalCells - 1;
      const double error = std::abs(normalf_from_bits(bits, pairs) - normal_of(bits, outermost ? 41 : 23));
      const double u = (static_cast<double>(cell) + 0.5) / kNormalCells;
      double& worst = outermost ? tail : (std::abs(u - 0.5) > 0.49 ? near_tail : inside);
      worst = std::max(worst, error);
    }
  }
  EXPECT_LT(tail, 1e-6);        // exact, to float
  EXPECT_LT(near_tail, 0.015);  // linear within the steep cells beyond 2.3 sigma
  EXPECT_LT(inside, 5e-5);      // and within 2.3 sigma
}

TEST(RandomTest, CounterBasedNormalsHaveZeroMeanAndUnitVariance) {
  const float* pairs = normal_quantile_pairs();
  const std::uint64_t seed = core::derive_seed(11, core::stream_id("random_test"));
  const int n = 1000000;
  double sum = 0.0, sum_sq = 0.0, beyond_three = 0.0;
  for (int i = 0; i < n; ++i) {
    const double g = fast_normalf(seed, static_cast<std::uint64_t>(i), pairs);
    sum += g, sum_sq += g * g;
    beyond_three += std::abs(g) > 3.0;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.005);
  EXPECT_NEAR(sum_sq / n - mean * mean, 1.0, 0.006);
  EXPECT_NEAR(beyond_three / n, 0.0027, 0.0004);  // P(|g| > 3) of a standard normal
}

}  // namespace
}  // namespace granary::sim
