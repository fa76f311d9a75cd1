// Counter-based random numbers: every draw is a pure function of (seed, stream, index), so a
// result never depends on how work is split across threads.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

#include "granary/core/units.hpp"

namespace granary::core {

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
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

}  // namespace granary::core
