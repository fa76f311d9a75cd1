// Angles: SI (radians) inside granary, degrees only at its edges, with `_deg` in the name.
#pragma once

namespace granary::core {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace granary::core
