// The ray-casting loop's draws: one splitmix64 round per draw, and single-precision uniforms and
// normals from the same bits, on top of the counter-based generator of granary/core/random.hpp.
#pragma once

#include <cstdint>

#include "granary/core/random.hpp"

namespace granary::sim {

// The fast path of the ray-casting loop: one splitmix64 round per draw (SplitMix64 itself, with
// the counter as its state), a few nanoseconds each.
inline std::uint64_t counter_bits(std::uint64_t stream_seed, std::uint64_t index) {
  return core::splitmix64(stream_seed + index * 0x9e3779b97f4a7c15ULL);
}
inline double fast_uniform01(std::uint64_t stream_seed, std::uint64_t index) {
  return (static_cast<double>(counter_bits(stream_seed, index) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

// Single precision from the same bits, for the casting loop's packets (its AVX-512 path computes
// the same floats): a uniform in (0, 1) from the top 23 bits, every step exact.
inline float uniform01f_from_bits(std::uint64_t bits) {
  return (static_cast<float>(bits >> 41) + 0.5f) * (1.0f / 8388608.0f);
}
// A standard normal by the tabulated inverse CDF: the top 12 bits pick one of 4096 cells, the
// next 23 interpolate linearly within it; the two outermost cells are exact (normal_tail).
// The table holds each cell's (quantile, step to the next) as float pairs.
constexpr int kNormalCells = 4096;
const float* normal_quantile_pairs();
double normal_tail(std::uint64_t bits);
inline float normalf_from_bits(std::uint64_t bits, const float* pairs) {
  const auto cell = static_cast<int>(bits >> 52);
  if (cell == 0 || cell == kNormalCells - 1) return static_cast<float>(normal_tail(bits));
  const float frac = (static_cast<float>((bits >> 29) & 0x7fffff) + 0.5f) * (1.0f / 8388608.0f);
  return pairs[2 * cell] + frac * pairs[2 * cell + 1];
}
inline float fast_normalf(std::uint64_t stream_seed, std::uint64_t index, const float* pairs) {
  return normalf_from_bits(counter_bits(stream_seed, index), pairs);
}

}  // namespace granary::sim
