#include "granary/sim/lidar_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace granary::sim {
namespace {

// Plain strings for the field and what it expects: a frame validates its model, and a check that
// passes builds no string.
void require(bool condition, const std::string& model, const char* field, const char* expected) {
  if (!condition) throw std::invalid_argument(model + "." + field + ": expected " + expected);
}

}  // namespace

double RisleyPrism::deviation() const {
  if (deviation_rad > 0.0) return deviation_rad;
  // Normal incidence on the flat face, refraction out of the wedge face (Snell).
  return std::asin(refractive_index * std::sin(wedge_angle_rad)) - wedge_angle_rad;
}

void LidarPhysics::validate(const std::string& name) const {
  require(min_range_m >= 0 && max_range_m > min_range_m && std::isfinite(max_range_m), name, "max_range_m",
          "a finite range above min_range_m >= 0");
  require(max_range_reflectivity > 0 && max_range_reflectivity <= 1, name, "max_range_reflectivity",
          "a reflectivity in (0, 1]");
  require(range_cap_m >= max_range_m && std::isfinite(range_cap_m), name, "range_cap_m",
          "a finite range >= max_range_m");
  require(range_noise_sigma_m >= 0 && std::isfinite(range_noise_sigma_m), name, "range_noise_sigma_m",
          "a non-negative number");
  require(range_noise_per_m >= 0 && range_noise_per_m < 1, name, "range_noise_per_m", "a number in [0, 1)");
  require(angular_jitter_sigma_rad >= 0 && angular_jitter_sigma_rad < 0.1, name, "angular_jitter_sigma_deg",
          "a non-negative angle below 5.7 deg");
  for (double r : reflectivity) require(r >= 0 && r <= 1, name, "reflectivity", "values in [0, 1]");
  require(beam_divergence_rad >= 0 && beam_divergence_rad < 0.1, name, "beam_divergence_deg",
          "a non-negative angle below 5.7 deg");
  require(divergence_subrays >= 2 && divergence_subrays <= 16, name, "divergence_subrays", "between 2 and 16 sub-rays");
  require(echo_separation_m > 0, name, "echo_separation_m", "a positive distance");
  require(dust_rate_per_m >= 0 && dust_rate_per_m < 10, name, "dust_rate_per_m", "a rate in [0, 10) per metre");
  require(max_returns >= 1 && max_returns <= 3, name, "max_returns", "1, 2 or 3");
}

std::string to_string(ReturnRule rule) {
  switch (rule) {
    case ReturnRule::kFirst:
      return "first";
    case ReturnRule::kStrongest:
      return "strongest";
    default:
      return "mean";
  }
}

void LidarModel::validate() const {
  require(!name.empty(), "lidar", "name", "a non-empty name");
  physics.validate(name);
  if (pattern == ScanPattern::kSpinning) {
    require(!spinning.elevations_rad.empty() && spinning.elevations_rad.size() <= 65535, name, "elevations_deg",
            "between 1 and 65535 lasers");
    for (double e : spinning.elevations_rad) {
      require(std::abs(e) < core::kPi / 2, name, "elevations_deg", "angles strictly within (-90, 90)");
    }
    require(spinning.columns > 0, name, "columns", "a positive number of firings per revolution");
    require(spinning.period_s > 0, name, "period_s", "a positive revolution period");
    require(beams_per_frame() <= kMaxBeamsPerFrame, name, "columns",
            "lasers x columns of at most 1e7 beams per frame (docs/limits.md)");
  } else if (pattern == ScanPattern::kRisley) {
    const double d1 = risley.prism1.deviation();
    const double d2 = risley.prism2.deviation();
    require(std::isfinite(d1) && std::isfinite(d2) && d1 >= 0 && d2 >= 0, name, "prisms",
            "wedges that refract (n sin(wedge) < 1) or positive deviations");
    double widest = 0;
    for (const auto& e : risley.emitter_offsets_rad) widest = std::max(widest, e.norm());
    require(!risley.emitter_offsets_rad.empty() && d1 + d2 + widest < 1.75, name, "prisms",
            "at least one emitter and a total deflection below 100 deg");
    require(risley.point_rate_hz > 0, name, "point_rate_hz", "a positive rate");
    require(risley.integration_time_s > 0 && beams_per_frame() <= kMaxBeamsPerFrame, name, "integration_time_s",
            "a positive time giving at most 1e7 beams per frame (docs/limits.md)");
  } else {
    require(!table.directions.empty() && table.directions.size() == table.time_s.size() &&
                table.rings.size() == table.directions.size(),
            name, "pattern_csv", "at least one beam");
    require(table.integration_time_s >= 0, name, "integration_time_s", "a non-negative time");
    require(beams_per_frame() <= kMaxBeamsPerFrame, name, "pattern_csv",
            "at most 1e7 beams per frame (docs/limits.md)");
  }
}

double LidarModel::beams_per_frame() const {
  if (pattern == ScanPattern::kSpinning) return static_cast<double>(spinning.elevations_rad.size()) * spinning.columns;
  if (pattern == ScanPattern::kRisley) return std::floor(risley.point_rate_hz * risley.integration_time_s);
  return static_cast<double>(table.directions.size());
}

double LidarModel::frame_time_s() const {
  if (pattern == ScanPattern::kSpinning) return spinning.period_s;
  if (pattern == ScanPattern::kRisley) return risley.integration_time_s;
  if (table.integration_time_s > 0) return table.integration_time_s;
  return table.time_s.empty() ? 0.0 : static_cast<double>(table.time_s.back());
}

bool AzimuthWindow::contains(double azimuth_rad) const {
  if (full()) return true;
  double a = std::fmod(azimuth_rad - min_rad, 2 * core::kPi);
  if (a < 0) a += 2 * core::kPi;
  return a <= max_rad - min_rad;
}

std::string to_string(Density density) { return density == Density::kDense ? "dense" : "sparse"; }

}  // namespace granary::sim
