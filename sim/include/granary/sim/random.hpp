// Counter-based random numbers: every draw is a pure function of (seed, stream, index), so a
// result never depends on how work is split across threads.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

namespace granary::sim {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A stable 64-bit id for a named stream (FNV-1a), so streams can be named by sensor.
inline std::uint64_t stream_id(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return h;
}

inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(splitmix64(seed) ^ stream);
}

// Uniform in (0, 1), never 0, for draw `index` of a stream.
inline double uniform01(std::uint64_t stream_seed, std::uint64_t index) {
  const std::uint64_t bits = splitmix64(stream_seed ^ splitmix64(index)) >> 11;  // 53 bits
  return (static_cast<double>(bits) + 0.5) * (1.0 / 9007199254740992.0);
}

// Standard normal draw `index` of a stream (Box-Muller on two counter-based uniforms).
inline double standard_normal(std::uint64_t stream_seed, std::uint64_t index) {
  const double u1 = uniform01(stream_seed, 2 * index);
  const double u2 = uniform01(stream_seed, 2 * index + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

// The fast path of the ray-casting loop: one splitmix64 round per draw (SplitMix64 itself, with
// the counter as its state), a few nanoseconds each.
inline std::uint64_t counter_bits(std::uint64_t stream_seed, std::uint64_t index) {
  return splitmix64(stream_seed + index * 0x9e3779b97f4a7c15ULL);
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
