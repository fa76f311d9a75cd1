#include "granary/scenes/grain_surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include "granary/core/units.hpp"

namespace granary::scenes {
namespace {

void require(bool condition, const std::string& field, const std::string& expected) {
  if (!condition) throw std::invalid_argument(field + ": expected " + expected);
}

// SplitMix64: a stateless hash, so each lattice value depends only on (seed, i, j) and the
// surface is the same whatever order or thread builds it.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double lattice(std::uint64_t seed, long long i, long long j) {
  const std::uint64_t h =
      mix(seed ^ mix(static_cast<std::uint64_t>(i) * 0x100000001B3ull ^ mix(static_cast<std::uint64_t>(j))));
  return static_cast<double>(h >> 11) * 0x1.0p-53 * 2.0 - 1.0;  // [-1, 1)
}

// Smooth value noise in [-1, 1]: two octaves of bicubically faded lattice values.
double value_noise(std::uint64_t seed, double u, double v) {
  double sum = 0.0;
  double weight = 0.0;
  double amplitude = 1.0;
  for (int octave = 0; octave < 2; ++octave) {
    const double fu = std::floor(u);
    const double fv = std::floor(v);
    const auto i = static_cast<long long>(fu);
    const auto j = static_cast<long long>(fv);
    auto fade = [](double t) { return t * t * (3.0 - 2.0 * t); };
    const double tu = fade(u - fu);
    const double tv = fade(v - fv);
    const std::uint64_t s = seed + static_cast<std::uint64_t>(octave) * 7919u;
    const double a = lattice(s, i, j) + tu * (lattice(s, i + 1, j) - lattice(s, i, j));
    const double b = lattice(s, i, j + 1) + tu * (lattice(s, i + 1, j + 1) - lattice(s, i, j + 1));
    sum += amplitude * (a + tv * (b - a));
    weight += amplitude;
    amplitude *= 0.5;
    u *= 2.0;
    v *= 2.0;
  }
  return sum / weight;
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

bool inside(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

}  // namespace

double GrainPile::base_radius_m() const { return height_m / std::tan(repose_angle_rad); }

double GrainPile::volume_m3() const {
  const double r = base_radius_m();
  return core::kPi * r * r * height_m / 3.0;
}

GrainHeight grain_height(const GrainSurfaceParams& p, const Eigen::Vector2d& xy) {
  GrainHeight out;
  if (p.undulation_amplitude_m > 0.0) {
    out.z_m = p.undulation_amplitude_m *
              value_noise(p.seed, xy.x() / p.undulation_wavelength_m, xy.y() / p.undulation_wavelength_m);
  }
  int instance = 1;
  for (const auto& pile : p.piles) {
    const double z = pile.height_m - std::tan(pile.repose_angle_rad) * (xy - pile.center_xy_m).norm();
    if (z > out.z_m) out = {z, instance};
    ++instance;
  }
  for (const auto& ridge : p.ridges) {
    const double z =
        ridge.height_m - std::tan(ridge.repose_angle_rad) * distance_to_segment(xy, ridge.start_xy_m, ridge.end_xy_m);
    if (z > out.z_m) out = {z, instance};
    ++instance;
  }
  for (const auto& track : p.tracks) {
    const Eigen::Vector2d along = (track.end_xy_m - track.start_xy_m).normalized();
    const Eigen::Vector2d across(-along.y(), along.x());
    for (double side : {-0.5, 0.5}) {
      const Eigen::Vector2d offset = side * track.gauge_m * across;
      const double d = distance_to_segment(xy, track.start_xy_m + offset, track.end_xy_m + offset);
      if (d < track.rut_width_m / 2) {
        // A rounded rut: full depth on its centre line, none at its edges.
        out.z_m -= track.depth_m * 0.5 * (1.0 + std::cos(2.0 * core::kPi * d / track.rut_width_m));
        out.instance = instance;
      }
    }
    ++instance;
  }
  return out;
}

void validate_grain_surface(const GrainSurfaceParams& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  require(p.cell_m > 0.0 && std::isfinite(p.cell_m), "grain_cell_m", "a positive cell size");
  const double cells = std::ceil((hi.x() - lo.x()) / p.cell_m) * std::ceil((hi.y() - lo.y()) / p.cell_m);
  require(cells <= 4e6, "grain_cell_m", "a cell size giving at most 4 million cells");
  require(p.undulation_amplitude_m >= 0.0 && p.undulation_amplitude_m < 5.0, "grain.undulation_amplitude_m",
          "an amplitude in [0, 5) m");
  require(p.undulation_wavelength_m > 0.0, "grain.undulation_wavelength_m", "a positive wavelength");
  const double min_angle = 10.0 * core::kPi / 180.0;
  const double max_angle = 45.0 * core::kPi / 180.0;
  for (const auto& pile : p.piles) {
    require(pile.height_m > 0.0, "grain.piles.height_m", "a positive height");
    require(pile.repose_angle_rad >= min_angle && pile.repose_angle_rad <= max_angle, "grain.piles.repose_angle_deg",
            "an angle of repose in [10, 45] deg");
    require(inside(pile.center_xy_m, lo, hi), "grain.piles.center_m", "a centre inside the floor");
  }
  for (const auto& ridge : p.ridges) {
    require(ridge.height_m > 0.0, "grain.ridges.height_m", "a positive height");
    require(ridge.repose_angle_rad >= min_angle && ridge.repose_angle_rad <= max_angle, "grain.ridges.repose_angle_deg",
            "an angle of repose in [10, 45] deg");
    require((ridge.end_xy_m - ridge.start_xy_m).norm() > 0.0, "grain.ridges", "distinct start and end");
    require(inside(ridge.start_xy_m, lo, hi) && inside(ridge.end_xy_m, lo, hi), "grain.ridges",
            "ends inside the floor");
  }
  for (const auto& track : p.tracks) {
    require((track.end_xy_m - track.start_xy_m).norm() > 0.0, "grain.tracks", "distinct start and end");
    require(track.gauge_m > track.rut_width_m && track.rut_width_m > 0.0, "grain.tracks.gauge_m",
            "a gauge wider than the rut width");
    require(track.depth_m > 0.0 && track.depth_m < 1.0, "grain.tracks.depth_m", "a depth in (0, 1) m");
  }
}

int add_grain_surface(Scene& scene, const GrainSurfaceParams& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  Plane level;
  level.normal = Eigen::Vector3d::UnitZ();
  level.offset = 0.0;
  const int plane_id = scene.add_plane(level);
  const Eigen::Vector2d extent = hi - lo;
  const int nx = std::max(1, static_cast<int>(std::ceil(extent.x() / p.cell_m - 1e-9)));
  const int ny = std::max(1, static_cast<int>(std::ceil(extent.y() / p.cell_m - 1e-9)));
  std::vector<GrainHeight> h((nx + 1) * (ny + 1));
  auto at = [&](int i, int j) -> Eigen::Vector3d {
    const double x = lo.x() + extent.x() * i / nx;
    const double y = lo.y() + extent.y() * j / ny;
    return {x, y, h[j * (nx + 1) + i].z_m};
  };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      h[j * (nx + 1) + i] = grain_height(p, {lo.x() + extent.x() * i / nx, lo.y() + extent.y() * j / ny});
    }
  }
  auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector2d centroid = ((a + b + c) / 3.0).head<2>();
    const bool flat = a.z() == 0.0 && b.z() == 0.0 && c.z() == 0.0;
    FaceTruth truth{SemanticClass::kGrain, flat ? 0 : grain_height(p, centroid).instance, flat ? plane_id : kNoPlane};
    scene.add_polygon({a, b, c}, truth);
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector3d p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
      if (p00.z() == 0.0 && p10.z() == 0.0 && p11.z() == 0.0 && p01.z() == 0.0) {
        scene.add_polygon({p00, p10, p11, p01}, FaceTruth{SemanticClass::kGrain, 0, plane_id});
      } else {
        add(p00, p10, p11);
        add(p00, p11, p01);
      }
    }
  }
  return plane_id;
}

}  // namespace granary::scenes
