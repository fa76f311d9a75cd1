#include "granary/registration/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include "granary/core/units.hpp"

namespace granary::registration {
namespace {}  // namespace

void FootprintSettings::validate() const {
  if (!(azimuth_bin_rad > 0.0 && azimuth_bin_rad <= core::kPi / 4)) {
    throw std::invalid_argument("azimuth_bin_deg: expected a bin in (0, 45] deg");
  }
  if (!(angular_margin_rad >= 0.0 && angular_margin_rad < core::kPi / 4)) {
    throw std::invalid_argument("angular_margin_deg: expected a margin in [0, 45) deg");
  }
  if (!(range_margin_m >= 0.0) || !std::isfinite(range_margin_m)) {
    throw std::invalid_argument("range_margin_m: expected a non-negative distance");
  }
}

SensorFootprint SensorFootprint::from_cloud(const Cloud& cloud_sensor, const FootprintSettings& settings) {
  settings.validate();
  SensorFootprint fp;
  fp.settings_ = settings;
  fp.bins_.resize(static_cast<std::size_t>(std::ceil(2 * core::kPi / settings.azimuth_bin_rad)));
  const double bin_count = static_cast<double>(fp.bins_.size());
  for (const auto& p : cloud_sensor) {
    const double range = std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
    if (!std::isfinite(range) || range <= 0.0) continue;
    const double azimuth = std::atan2(double(p.y), double(p.x));
    const double elevation = std::asin(std::clamp(double(p.z) / range, -1.0, 1.0));
    const auto index =
        static_cast<std::size_t>(std::min(bin_count - 1, std::floor((azimuth + core::kPi) / settings.azimuth_bin_rad)));
    Bin& bin = fp.bins_[index];
    if (!bin.occupied) {
      bin = {true, elevation, elevation, range};
    } else {
      bin.elevation_min_rad = std::min(bin.elevation_min_rad, elevation);
      bin.elevation_max_rad = std::max(bin.elevation_max_rad, elevation);
      bin.range_max_m = std::max(bin.range_max_m, range);
    }
    ++fp.points_;
  }
  return fp;
}

bool SensorFootprint::sees(const Eigen::Vector3d& p_sensor) const {
  if (bins_.empty()) return false;
  const double range = p_sensor.norm();
  if (!std::isfinite(range) || range <= 0.0) return false;
  const double azimuth = std::atan2(p_sensor.y(), p_sensor.x());
  const double elevation = std::asin(std::clamp(p_sensor.z() / range, -1.0, 1.0));
  const long count = static_cast<long>(bins_.size());
  // The angular margin in azimuth widens as the point nears the sensor's pole.
  const double cos_elevation = std::max(std::cos(elevation), 1e-3);
  const double azimuth_margin = std::min(core::kPi, settings_.angular_margin_rad / cos_elevation);
  const long first = static_cast<long>(std::floor((azimuth - azimuth_margin + core::kPi) / settings_.azimuth_bin_rad));
  const long last = static_cast<long>(std::floor((azimuth + azimuth_margin + core::kPi) / settings_.azimuth_bin_rad));
  for (long i = first; i <= std::min(last, first + count - 1); ++i) {
    const Bin& bin = bins_[static_cast<std::size_t>(((i % count) + count) % count)];
    if (!bin.occupied) continue;
    if (elevation < bin.elevation_min_rad - settings_.angular_margin_rad) continue;
    if (elevation > bin.elevation_max_rad + settings_.angular_margin_rad) continue;
    if (range > bin.range_max_m + settings_.range_margin_m) continue;
    return true;
  }
  return false;
}

double SensorFootprint::solid_angle_sr() const {
  double sr = 0.0;
  for (const Bin& bin : bins_) {
    if (bin.occupied) {
      sr += settings_.azimuth_bin_rad * (std::sin(bin.elevation_max_rad) - std::sin(bin.elevation_min_rad));
    }
  }
  return sr;
}

double SensorFootprint::density_per_sr() const {
  const double sr = solid_angle_sr();
  return sr > 0.0 ? static_cast<double>(points_) / sr : 0.0;
}

std::vector<int> points_seen_by(const Cloud& cloud_base, const SensorFootprint& viewer,
                                const Eigen::Isometry3d& T_base_viewer) {
  const Eigen::Isometry3d T_viewer_base = T_base_viewer.inverse();
  std::vector<int> seen;
  for (std::size_t i = 0; i < cloud_base.size(); ++i) {
    const auto& p = cloud_base[i];
    if (viewer.sees(T_viewer_base * Eigen::Vector3d(p.x, p.y, p.z))) seen.push_back(static_cast<int>(i));
  }
  return seen;
}

}  // namespace granary::registration
