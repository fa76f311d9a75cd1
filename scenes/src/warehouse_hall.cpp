#include <algorithm>
#include <cmath>
#include <vector>

#include "granary/scenes/mesh_builder.hpp"
#include "warehouse_parts.hpp"

namespace granary::scenes {
namespace {

double opening_depth_m(OpeningKind kind) {
  switch (kind) {
    case OpeningKind::kDoor:
      return 0.15;
    case OpeningKind::kVent:
      return 0.10;
    case OpeningKind::kWindow:
      return 0.25;
  }
  return 0.1;
}

// An opening as a rectangle in its wall's (u, v).
struct Hole {
  double u0, u1, v0, v1;
  const WallOpening* opening;
};

std::vector<Hole> holes_in(const WarehouseParams& p, WallSide side, const WallFrame& w) {
  std::vector<Hole> holes;
  for (const auto& o : p.openings) {
    if (o.wall != side) continue;
    const double uc = w.axis_sign * o.center_m;
    holes.push_back({uc - o.width_m / 2, uc + o.width_m / 2, o.bottom_m, o.bottom_m + o.height_m, &o});
  }
  return holes;
}

void unique_sorted(std::vector<double>& x) {
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
}

// The wall rectangle below the eaves, cut into cells on one plane around its openings.
void add_wall_cells(Scene& scene, const WarehouseParams& p, const WallFrame& w, const std::vector<Hole>& holes,
                    int instance, int plane_id) {
  std::vector<double> us = {-w.half_length_m, w.half_length_m};
  std::vector<double> vs = {0.0, p.eave_height_m};
  for (const auto& h : holes) {
    us.insert(us.end(), {h.u0, h.u1});
    vs.insert(vs.end(), {h.v0, h.v1});
  }
  unique_sorted(us);
  unique_sorted(vs);
  for (std::size_t i = 0; i + 1 < us.size(); ++i) {
    for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
      const double uc = 0.5 * (us[i] + us[i + 1]);
      const double vc = 0.5 * (vs[j] + vs[j + 1]);
      bool in_hole = false;
      for (const auto& h : holes) in_hole |= uc > h.u0 && uc < h.u1 && vc > h.v0 && vc < h.v1;
      if (in_hole) continue;
      add_polygon_on_plane(
          scene, {w.at(us[i], vs[j]), w.at(us[i + 1], vs[j]), w.at(us[i + 1], vs[j + 1]), w.at(us[i], vs[j + 1])},
          SemanticClass::kWall, instance, plane_id);
    }
  }
}

// Each opening: reveals from the wall back to its depth; doors and vents closed by a panel.
void add_openings(Scene& scene, const WarehouseParams& p, const WallFrame& w, const std::vector<Hole>& holes) {
  for (const auto& h : holes) {
    const double d = opening_depth_m(h.opening->kind);
    const Eigen::Vector3d centre = w.at(0.5 * (h.u0 + h.u1), 0.5 * (h.v0 + h.v1), d / 2);
    const int opening_instance = static_cast<int>(&*h.opening - &p.openings[0]);
    auto reveal = [&](double ua, double va, double ub, double vb) {
      add_planar_polygon_facing(scene, {w.at(ua, va), w.at(ub, vb), w.at(ub, vb, d), w.at(ua, va, d)}, centre,
                                SemanticClass::kOpening, opening_instance);
    };
    reveal(h.u0, h.v0, h.u0, h.v1);
    reveal(h.u1, h.v0, h.u1, h.v1);
    reveal(h.u0, h.v1, h.u1, h.v1);
    reveal(h.u0, h.v0, h.u1, h.v0);
    if (h.opening->kind != OpeningKind::kWindow) {
      add_planar_polygon(scene, {w.at(h.u0, h.v0, d), w.at(h.u1, h.v0, d), w.at(h.u1, h.v1, d), w.at(h.u0, h.v1, d)},
                         SemanticClass::kOpening, opening_instance);
    }
  }
}

// The gable above the eaves of an end wall, on the wall's plane, follows the roof profile.
void add_gable(Scene& scene, const WarehouseParams& p, const WallFrame& w, int instance, int plane_id) {
  const auto profile = roof_profile(p);
  std::vector<Eigen::Vector3d> poly;
  poly.push_back(w.at(-w.half_length_m, p.eave_height_m));
  poly.push_back(w.at(w.half_length_m, p.eave_height_m));
  std::vector<Eigen::Vector3d> top(profile.size());
  for (std::size_t k = 0; k < profile.size(); ++k) top[k] = {w.origin.x(), profile[k].x(), profile[k].y()};
  // Walk the profile from the u = +half end to the u = -half end, skipping both eave points.
  if (w.axis_sign > 0) std::reverse(top.begin(), top.end());
  for (std::size_t k = 1; k + 1 < top.size(); ++k) poly.push_back(top[k]);
  add_polygon_on_plane(scene, poly, SemanticClass::kWall, instance, plane_id);
}

}  // namespace

WallFrame wall_frame(const WarehouseParams& p, WallSide side) {
  const double hx = p.length_m / 2;
  const double hy = p.width_m / 2;
  WallFrame w;
  switch (side) {
    case WallSide::kSouth:
      w.origin = {0, -hy, 0};
      w.inward = Eigen::Vector3d::UnitY();
      w.half_length_m = hx;
      break;
    case WallSide::kNorth:
      w.origin = {0, hy, 0};
      w.inward = -Eigen::Vector3d::UnitY();
      w.half_length_m = hx;
      break;
    case WallSide::kEast:
      w.origin = {hx, 0, 0};
      w.inward = -Eigen::Vector3d::UnitX();
      w.half_length_m = hy;
      break;
    case WallSide::kWest:
      w.origin = {-hx, 0, 0};
      w.inward = Eigen::Vector3d::UnitX();
      w.half_length_m = hy;
      break;
  }
  w.along = Eigen::Vector3d::UnitZ().cross(w.inward);
  const Eigen::Vector3d axis =
      (side == WallSide::kSouth || side == WallSide::kNorth) ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  w.axis_sign = w.along.dot(axis);
  return w;
}

std::vector<Eigen::Vector2d> roof_profile(const WarehouseParams& p) {
  const double hy = p.width_m / 2;
  const double h = p.eave_height_m;
  const double r = p.ridge_height_m;
  if (p.roof_shape == RoofShape::kFlat || r <= h) return {{-hy, h}, {hy, h}};
  if (p.roof_shape == RoofShape::kPitched) return {{-hy, h}, {0.0, r}, {hy, h}};
  // A circular arc through both eaves and the crown.
  const double rise = r - h;
  const double radius = (hy * hy + rise * rise) / (2.0 * rise);
  const double centre_z = r - radius;
  const double half_angle = std::asin(std::min(1.0, hy / radius));
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k <= p.roof_segments; ++k) {
    const double a = -half_angle + 2.0 * half_angle * k / p.roof_segments;
    out.push_back({radius * std::sin(a), centre_z + radius * std::cos(a)});
  }
  out.front() = {-hy, h};
  out.back() = {hy, h};
  return out;
}

void add_wall(Scene& scene, const WarehouseParams& p, WallSide side) {
  const WallFrame w = wall_frame(p, side);
  const int instance = static_cast<int>(side);
  Plane plane;
  plane.normal = w.inward;
  plane.offset = -w.inward.dot(w.origin);
  const int plane_id = scene.add_plane(plane);
  const std::vector<Hole> holes = holes_in(p, side, w);
  add_wall_cells(scene, p, w, holes, instance, plane_id);
  add_openings(scene, p, w, holes);
  if ((side == WallSide::kEast || side == WallSide::kWest) && p.ridge_height_m > p.eave_height_m) {
    add_gable(scene, p, w, instance, plane_id);
  }
}

void add_roof(Scene& scene, const WarehouseParams& p) {
  const double hx = p.length_m / 2;
  const auto profile = roof_profile(p);
  for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
    const Eigen::Vector2d a = profile[k];
    const Eigen::Vector2d b = profile[k + 1];
    add_planar_polygon(scene, {{-hx, a.x(), a.y()}, {-hx, b.x(), b.y()}, {hx, b.x(), b.y()}, {hx, a.x(), a.y()}},
                       SemanticClass::kRoof, static_cast<int>(k));
  }
}

}  // namespace granary::scenes
