#include "granary/photo/reference_cloud.hpp"

#include <cmath>

#include "granary/core/random.hpp"
#include "granary/core/units.hpp"

namespace granary::photo {
namespace {

// The rays of one gnomonic grid about AXIS (a cube face when the half angle is 45 degrees).
void add_face(const Eigen::Vector3d& origin, const Eigen::Matrix3d& R, double half_angle_rad, double step_rad,
              std::vector<sim::Ray>* rays) {
  const int n = static_cast<int>(std::ceil(half_angle_rad / step_rad));
  for (int i = -n; i < n; ++i) {
    for (int j = -n; j < n; ++j) {
      sim::Ray ray;
      ray.origin = origin.cast<float>();
      const Eigen::Vector3d d(std::tan((i + 0.5) * step_rad), std::tan((j + 0.5) * step_rad), 1.0);
      ray.direction = (R * d.normalized()).cast<float>();
      rays->push_back(ray);
    }
  }
}

Eigen::Matrix3d frame_looking_along(const Eigen::Vector3d& z_axis) {
  const Eigen::Vector3d z = z_axis.normalized();
  const Eigen::Vector3d e = std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = e.cross(z).normalized();
  Eigen::Matrix3d R;
  R << x, z.cross(x), z;
  return R;
}

}  // namespace

ReferenceScanSettings reference_scan_settings(const NetworkSettings& network) {
  ReferenceScanSettings s;
  s.seed = core::derive_seed(network.seed, core::stream_id("photo.reference_scan"));
  if (network.preset == NetworkPreset::kUav) {
    // A mobile mapper along the hall's axis at 2 m: five scan positions of a full sphere.
    for (double x : {-18.0, -9.0, 0.0, 9.0, 18.0}) s.stations_m.emplace_back(x, 0.0, 2.0);
    s.full_sphere = true;
    s.angular_step_rad = 8e-3;
    return s;
  }
  // A terrestrial scanner on the cameras' side, above them, and a second from the other flank.
  s.look_at_m = network.target_m;
  s.stations_m = {network.target_m + Eigen::Vector3d(-4.0, 7.0, 2.0),
                  network.target_m + Eigen::Vector3d(4.0, 7.0, 2.0)};
  return s;
}

std::vector<Eigen::Vector3d> simulate_reference_scan(const ReferenceScanSettings& s, const sim::RayCaster& caster) {
  std::vector<Eigen::Vector3d> cloud;
  for (std::size_t k = 0; k < s.stations_m.size(); ++k) {
    const Eigen::Vector3d& o = s.stations_m[k];
    std::vector<sim::Ray> rays;
    if (s.full_sphere) {
      const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitX(),  -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                       -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitZ()};
      for (const Eigen::Vector3d& axis : axes)
        add_face(o, frame_looking_along(axis), 0.25 * core::kPi, s.angular_step_rad, &rays);
    } else {
      add_face(o, frame_looking_along(s.look_at_m - o), s.half_angle_deg * core::kPi / 180.0, s.angular_step_rad,
               &rays);
    }
    std::vector<sim::RayHit> hits;
    caster.cast(rays, hits);
    const std::uint64_t stream = core::derive_seed(s.seed, k);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      if (!hits[i].hit || hits[i].range_m > s.max_range_m) continue;
      const double range = hits[i].range_m + s.range_noise_m * core::standard_normal(stream, i);
      cloud.push_back(o + range * rays[i].direction.cast<double>());
    }
  }
  return cloud;
}

}  // namespace granary::photo
