// The per-packet physics of the casting loop, shared by its two implementations: the portable one
// (packet_physics.cpp) and the AVX-512 one (packet_physics_avx512.cpp), picked at run time. Both
// are written from the same operations in the same order (IEEE add, multiply, divide, square root,
// compare; no fused multiply-add; no libm call on the common path), so they give the same cloud
// bit for bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "granary/sim/embree_scene.hpp"
#include "granary/sim/lidar_physics.hpp"
#include "granary/core/lidar_point.hpp"
#include "packet_kernel.hpp"

namespace granary::sim::detail {

// 0.5^margin (packet_kernel.hpp's series), for margin in [1, 40].
inline float half_power(float margin) {
  using namespace half_power_terms;
  const float whole = std::floor(margin);
  const float y = ((margin - whole) - 0.5f) * -kLn2;
  float e = kInverseFactorial[kDegree];
  for (int k = kDegree - 1; k >= 0; --k) e = e * y + kInverseFactorial[k];
  return e * kSqrtHalf * std::ldexp(1.0f, -static_cast<int>(whole));
}

inline float reflectivity_of(const ScanSetup& s, int face) {
  return s.reflectivity[std::min<std::uint16_t>(s.faces[face].label(), kMaxClasses)];
}

// Loss by dropout of a return at range^2 r_sq whose reach^2 is r_max_sq >= r_sq: probability
// 0.5^(r_max_sq / r_sq), drawn for only below kDropoutMarginLimit.
inline bool dropout_threshold_applies(float r_max_sq, float r_sq) { return r_max_sq < kDropoutMarginLimit * r_sq; }

// |cos| of the angle between a unit direction and a face's (not unit) normal; 0 for a
// degenerate face. The AVX-512 path computes it in the same order.
inline float cos_incidence(float nx, float ny, float nz, float dx, float dy, float dz) {
  const float norm = std::sqrt(nx * nx + ny * ny + nz * nz);
  const float c = std::abs(nx * dx + ny * dy + nz * dz) / norm;
  return norm > 0.0f ? std::min(c, 1.0f) : 0.0f;
}

}  // namespace granary::sim::detail
