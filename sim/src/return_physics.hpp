// The physics of one return, defined once, in scalar form: a surface echo's signal, its reach and
// dropout by the link budget, its range noise and the range gate (lidar_physics.hpp states the
// model). The general echo path (general_echo_path.cpp) and the portable packet path
// (packet_physics.cpp) call these functions; the AVX-512 packet path (packet_physics_avx512.cpp)
// may include no such header and mirrors them lane-wise, with the same operations in the same
// order (IEEE add, multiply, divide, square root, compare; no fused multiply-add, the library is
// built with -ffp-contract=off; no libm call on the common path), so every path gives the same
// cloud bit for bit (TheAvx512AndPortablePathsGiveTheSameCloud,
// SingleEchoFastPathAgreesWithTheGeneralPath).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "granary/sim/embree_scene.hpp"
#include "granary/sim/lidar_physics.hpp"
#include "granary/sim/random.hpp"
#include "packet_kernel.hpp"

namespace granary::sim::detail {

// Every function here is forced inline: each runs once an echo in the casting loop's innermost
// loops, where a call would cost more than the function.

// 0.5^margin (packet_kernel.hpp's series), for margin in [1, 40].
__attribute__((always_inline)) inline float half_power(float margin) {
  using namespace half_power_terms;
  const float whole = std::floor(margin);
  const float y = ((margin - whole) - 0.5f) * -kLn2;
  float e = kInverseFactorial[kDegree];
  for (int k = kDegree - 1; k >= 0; --k) e = e * y + kInverseFactorial[k];
  return e * kSqrtHalf * std::ldexp(1.0f, -static_cast<int>(whole));
}

__attribute__((always_inline)) inline float reflectivity_of(const ScanSetup& s, int face) {
  return s.reflectivity[std::min<std::uint16_t>(s.faces[face].label(), kMaxClasses)];
}

// |cos| of the angle between a unit direction and a face's (not unit) normal; 0 for a
// degenerate face.
__attribute__((always_inline)) inline float cos_incidence(float nx, float ny, float nz, float dx, float dy, float dz) {
  const float norm = std::sqrt(nx * nx + ny * ny + nz * nz);
  const float c = std::abs(nx * dx + ny * dy + nz * dz) / norm;
  return norm > 0.0f ? std::min(c, 1.0f) : 0.0f;
}

// A surface echo's signal: the face's reflectivity at that incidence (a point's intensity is
// 100 times it).
__attribute__((always_inline)) inline float echo_signal(const ScanSetup& s, int face, float cos_incidence) {
  return reflectivity_of(s, face) * cos_incidence;
}

// Loss by dropout of a return at range^2 r_sq whose reach^2 is r_max_sq >= r_sq: probability
// 0.5^(r_max_sq / r_sq), drawn for only below kDropoutMarginLimit.
__attribute__((always_inline)) inline bool dropout_threshold_applies(float r_max_sq, float r_sq) {
  return r_max_sq < kDropoutMarginLimit * r_sq;
}

// Whether a surface echo of `signal` at true range `range` returns a point; `range` becomes the
// measured range (meaningful only when it does). In order:
// - reach: r_max^2 = max_range^2 * signal / reference reflectivity, at most the cap^2; an echo
//   beyond it is lost;
// - dropout: within reach, lost with probability 0.5^((r_max / r)^2) (dropout_threshold_applies);
// - range noise of sigma(r) = sigma0 + sigma_per_m * r;
// - the range gate: the measured range must lie in [min_range, cap].
// `draws` is the echo's counter: its beam's index times kSlots, plus the echo's index.
__attribute__((always_inline)) inline bool surface_echo_returns(const ScanSetup& s, float signal, std::uint64_t draws,
                                                                float& range) {
  const float r_max_sq = std::min(s.max_range_sq_per_signal * signal, s.cap_sq);
  const float r_sq = range * range;
  if (r_sq > r_max_sq) return false;
  if (s.dropout && dropout_threshold_applies(r_max_sq, r_sq) &&
      uniform01f_from_bits(counter_bits(s.seed, draws + kDropout)) < half_power(r_max_sq / r_sq)) {
    return false;
  }
  if (s.noisy) range += (s.sigma0 + s.sigma_per_m * range) * fast_normalf(s.seed, draws + kNoise, s.normal_pairs);
  return !(range < s.min_range || range > s.cap);
}

}  // namespace granary::sim::detail
