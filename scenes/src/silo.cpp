#include "granary/scenes/silo.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "granary/core/units.hpp"
#include "granary/scenes/mesh_builder.hpp"

namespace granary::scenes {
namespace {

void require(bool condition, const std::string& field, const std::string& expected) {
  if (!condition) throw std::invalid_argument(field + ": expected " + expected);
}

// The vertex of azimuth step i (of `segments`) on the circle of `radius` at height z.
Eigen::Vector3d ring(const SiloParams& p, double radius, double z, int i) {
  const int n = p.segments;
  const double phi = 2.0 * core::kPi * (i % n) / n;
  return Eigen::Vector3d(radius * std::cos(phi), radius * std::sin(phi), z);
}

// The radius at the foot of the grain's filling cone (or drawdown funnel).
double cone_radius(const SiloParams& p) { return std::abs(p.surface_cone_height_m) / std::tan(p.repose_angle_rad); }

// The grain surface's height at distance r from the axis.
double grain_z(const SiloParams& p, double r) {
  const double H = p.surface_cone_height_m;
  return H == 0.0 ? 0.0 : H * std::max(0.0, 1.0 - r / cone_radius(p));
}

// Rings every grain_cell_m; the level part on one plane, a cone (or funnel) in the middle.
void add_grain(Scene& scene, const SiloParams& p) {
  const int n = p.segments;
  const double R = p.radius_m;
  Plane level;
  const int level_plane = scene.add_plane(level);
  const double H = p.surface_cone_height_m;
  const int rings = std::max(1, static_cast<int>(std::ceil(R / p.grain_cell_m)));
  std::vector<double> radii;
  for (int k = 0; k <= rings; ++k) radii.push_back(R * k / rings);
  if (H != 0.0 && cone_radius(p) < R) {  // a ring exactly on the cone's foot keeps the level faces planar
    radii.push_back(cone_radius(p));
    std::sort(radii.begin(), radii.end());
    radii.erase(std::unique(radii.begin(), radii.end()), radii.end());
  }
  for (std::size_t k = 0; k + 1 < radii.size(); ++k) {
    const double r0 = radii[k], r1 = radii[k + 1];
    const double z0 = grain_z(p, r0), z1 = grain_z(p, r1);
    const bool flat = z0 == 0.0 && z1 == 0.0;
    const FaceTruth truth{SemanticClass::kGrain, flat ? 0 : 1, flat ? level_plane : kNoPlane};
    for (int i = 0; i < n; ++i) {
      if (r0 == 0.0) {
        scene.add_polygon({ring(p, 0.0, z0, 0), ring(p, r1, z1, i), ring(p, r1, z1, i + 1)}, truth);
      } else {
        scene.add_polygon({ring(p, r0, z0, i), ring(p, r1, z1, i), ring(p, r1, z1, i + 1), ring(p, r0, z0, i + 1)},
                          truth);
      }
    }
  }
}

// The shell facing the axis, each facet a narrow planar strip with its own plane; the conical
// roof (seen from below) or a flat lid, and the hopper (seen from above).
void add_shell(Scene& scene, const SiloParams& p) {
  const int n = p.segments;
  const double R = p.radius_m;
  const double z_top = p.wall_height_m;
  const double z_bottom = -p.depth_below_m;
  const Eigen::Vector3d axis_point(0, 0, 0.5 * (z_top + z_bottom));
  for (int i = 0; i < n; ++i) {
    add_planar_polygon_facing(
        scene, {ring(p, R, z_bottom, i), ring(p, R, z_bottom, i + 1), ring(p, R, z_top, i + 1), ring(p, R, z_top, i)},
        axis_point, SemanticClass::kWall, 0);
  }
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d apex(0, 0, z_top + p.roof_height_m);
    if (p.roof_height_m > 0.0) {
      add_planar_polygon_facing(scene, {ring(p, R, z_top, i), ring(p, R, z_top, i + 1), apex},
                                Eigen::Vector3d(0, 0, z_top), SemanticClass::kRoof, 0);
    }
    const double zb = z_bottom - p.hopper_depth_m;
    add_planar_polygon_facing(scene,
                              {ring(p, R, z_bottom, i), ring(p, R, z_bottom, i + 1),
                               ring(p, p.outlet_radius_m, zb, i + 1), ring(p, p.outlet_radius_m, zb, i)},
                              Eigen::Vector3d(0, 0, z_bottom + 1.0), SemanticClass::kWall, 1);
  }
  if (p.roof_height_m == 0.0) {
    std::vector<Eigen::Vector3d> lid;
    for (int i = n - 1; i >= 0; --i) lid.push_back(ring(p, R, z_top, i));
    add_planar_polygon_facing(scene, lid, Eigen::Vector3d(0, 0, 0), SemanticClass::kRoof, 0);
  }
}

// The ladder up the shell on the +x side, and a hatch on the -y side: the silo is otherwise the
// same from every azimuth, and registration needs something to hold its yaw.
void add_ladder_and_hatch(Scene& scene, const SiloParams& p) {
  const double R = p.radius_m;
  const double z_top = p.wall_height_m;
  if (p.ladder) {
    const double x = R - 0.25;
    for (double s : {-0.25, 0.25}) {
      add_beam(scene, {x, s, grain_z(p, R) - 0.5}, {x, s, z_top}, 0.06, 0.06, Eigen::Vector3d::UnitX(),
               SemanticClass::kStructure, 0);
    }
    for (double z = 0.3; z < z_top; z += 0.3) {
      add_beam(scene, {x, -0.25, z}, {x, 0.25, z}, 0.04, 0.04, Eigen::Vector3d::UnitZ(), SemanticClass::kStructure, 0);
    }
  }
  if (p.hatch) {
    const double y = -(R - 0.15);
    add_box(scene, Eigen::AlignedBox3d(Eigen::Vector3d(-1.0, y - 0.15, 0.0), Eigen::Vector3d(1.0, y + 0.15, 2.2)),
            SemanticClass::kOpening, 0);
  }
}

// Temperature cables at uneven azimuths, so that no rotation about the axis maps them onto
// each other; they end 0.5 m above the grain.
void add_cables(Scene& scene, const SiloParams& p) {
  const double R = p.radius_m;
  for (int i = 0; i < p.cables; ++i) {
    const double phi = 2.0 * core::kPi * (i + 0.15 * i * i) / std::max(1, p.cables) + 0.4;
    const Eigen::Vector3d xy(0.5 * R * std::cos(phi), 0.5 * R * std::sin(phi), 0.0);
    add_cylinder(scene, xy + Eigen::Vector3d(0, 0, grain_z(p, 0.5 * R) + 0.5),
                 xy + Eigen::Vector3d(0, 0, p.wall_height_m), p.cable_radius_m, 12, SemanticClass::kEquipment, i);
  }
}

}  // namespace
void SiloParams::validate() const {
  require(radius_m >= 2.0 && radius_m <= 100.0, "radius_m", "a radius in [2, 100] m");
  require(wall_height_m >= 2.0 && wall_height_m <= 200.0, "wall_height_m", "a height in [2, 200] m");
  require(depth_below_m >= 0.0 && depth_below_m <= 200.0, "depth_below_m", "a depth in [0, 200] m");
  require(roof_height_m >= 0.0 && roof_height_m <= 100.0, "roof_height_m", "a rise in [0, 100] m");
  require(hopper_depth_m > 0.0 && hopper_depth_m <= 100.0, "hopper_depth_m", "a depth in (0, 100] m");
  require(outlet_radius_m > 0.0 && outlet_radius_m < radius_m, "outlet_radius_m", "a radius below radius_m");
  require(repose_angle_rad >= 10.0 * core::kPi / 180 && repose_angle_rad <= 45.0 * core::kPi / 180, "repose_angle_deg",
          "an angle of repose in [10, 45] deg");
  require(std::abs(surface_cone_height_m) <= radius_m * std::tan(repose_angle_rad) &&
              surface_cone_height_m < wall_height_m - 1.0 && -surface_cone_height_m <= depth_below_m,
          "surface_cone_height_m", "a cone no wider than the silo, under the roof and above the hopper");
  require(segments >= 8 && segments <= 1024, "segments", "an integer in [8, 1024]");
  require(cables >= 0 && cables <= 64, "cables", "an integer in [0, 64]");
  require(cable_radius_m > 0.0 && cable_radius_m < 1.0, "cable_radius_m", "a radius in (0, 1) m");
  require(grain_cell_m > 0.05 && grain_cell_m <= radius_m, "grain_cell_m", "a ring spacing in (0.05 m, radius_m]");
}

Scene make_silo(const SiloParams& p) {
  p.validate();
  Scene scene;
  add_grain(scene, p);
  add_shell(scene, p);
  add_ladder_and_hatch(scene, p);
  add_cables(scene, p);
  return scene;
}

}  // namespace granary::scenes
