#include "granary/sim/random.hpp"

#include <array>
#include <boost/math/special_functions/erf.hpp>

namespace granary::sim {
namespace {

constexpr int kCells = kNormalCells;

// The standard normal quantile, exact (Boost).
double quantile(double u) { return -1.4142135623730951 * boost::math::erfc_inv(2.0 * u); }

double frac_of(std::uint64_t bits) {
  return (static_cast<double>((bits >> 11) & ((1ULL << 41) - 1)) + 0.5) * (1.0 / 2199023255552.0);
}

}  // namespace

const float* normal_quantile_pairs() {
  static const std::array<float, 2 * kCells> pairs = [] {
    std::array<double, kCells + 1> q{};
    for (int i = 1; i < kCells; ++i) q[i] = quantile(static_cast<double>(i) / kCells);
    std::array<float, 2 * kCells> p{};
    for (int i = 0; i < kCells; ++i) {
      p[2 * i] = static_cast<float>(q[i]);
      p[2 * i + 1] = static_cast<float>(q[i + 1] - q[i]);
    }
    return p;
  }();
  return pairs.data();
}

double normal_tail(std::uint64_t bits) {  // the two outermost cells, exactly
  const auto cell = static_cast<int>(bits >> 52);
  // The upper cell by symmetry: (cell + frac) / kCells itself can round to 1, whose quantile is
  // infinite; 1 - frac is exact.
  if (cell == kCells - 1) return -quantile((1.0 - frac_of(bits)) / kCells);
  return quantile((cell + frac_of(bits)) / kCells);
}

}  // namespace granary::sim
