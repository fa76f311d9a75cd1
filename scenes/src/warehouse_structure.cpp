#include <algorithm>
#include <cmath>
#include <vector>

#include "granary/scenes/mesh_builder.hpp"
#include "warehouse_parts.hpp"

namespace granary::scenes {

// One row against each side wall, plus free-standing interior rows.
void add_columns(Scene& scene, const WarehouseParams& p) {
  const double hx = p.length_m / 2;
  const double hy = p.width_m / 2;
  const double h = p.eave_height_m;
  int column = 0;
  const double c = p.column_size_m;
  std::vector<double> column_x;
  for (double x = -hx + p.column_spacing_m; p.column_spacing_m > 0 && x < hx - 0.5 * p.column_spacing_m + 1e-9;
       x += p.column_spacing_m) {
    column_x.push_back(x);
  }
  for (double x : column_x) {
    for (double side : {-1.0, 1.0}) {
      // 1 mm off the wall: a face coplanar with the wall would make the hit between them arbitrary.
      const double y_wall = side * (hy - 1e-3);
      const double y_in = y_wall - side * c;
      add_box(scene,
              Eigen::AlignedBox3d(Eigen::Vector3d(x - c / 2, std::min(y_wall, y_in), 0.0),
                                  Eigen::Vector3d(x + c / 2, std::max(y_wall, y_in), h)),
              SemanticClass::kColumn, column++);
    }
    for (int row = 0; row < p.interior_column_rows; ++row) {
      const double y = -hy + p.width_m * (row + 1) / (p.interior_column_rows + 1);
      add_beam(scene, {x, y, std::min(0.0, grain_z(p, x, y)) - 0.5}, {x, y, h}, c, c, Eigen::Vector3d::UnitX(),
               SemanticClass::kColumn, column++);
    }
  }
}

// Trusses across the hall under the roof: a bottom chord at the eaves, rafters under the roof
// and, on a pitched or arched roof, posts from the chord up to the rafters.
int add_trusses(Scene& scene, const WarehouseParams& p, int first_instance) {
  int structure = first_instance;
  if (p.truss_spacing_m <= 0.0) return structure;
  const double hx = p.length_m / 2;
  const double hy = p.width_m / 2;
  const double h = p.eave_height_m;
  const double t = p.truss_size_m;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const auto profile = roof_profile(p);
  for (double x = -hx + p.truss_spacing_m; x < hx - 0.25 * p.truss_spacing_m; x += p.truss_spacing_m) {
    add_beam(scene, {x, -hy, h - t / 2}, {x, hy, h - t / 2}, t, t, up, SemanticClass::kStructure, structure);
    for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
      const Eigen::Vector2d a = profile[k];
      const Eigen::Vector2d b = profile[k + 1];
      if (a.y() == h && b.y() == h) continue;  // a flat roof rests on the bottom chord
      // Rafters stop a section short of the walls: their ends would poke through at the eaves.
      const double ya = k == 0 ? a.x() + t : a.x();
      const double yb = k + 2 == profile.size() ? b.x() - t : b.x();
      add_beam(scene, {x, ya, a.y() - t / 2 - 0.01}, {x, yb, b.y() - t / 2 - 0.01}, t, t, up, SemanticClass::kStructure,
               structure);
      if (k > 0 && a.y() - h > 2 * t) {
        add_beam(scene, {x, a.x(), h}, {x, a.x(), a.y() - t}, t * 0.6, t * 0.6, Eigen::Vector3d::UnitX(),
                 SemanticClass::kStructure, structure);
      }
    }
    ++structure;
  }
  return structure;
}

// Purlins along the hall under the roof, spread evenly along the profile.
int add_purlins(Scene& scene, const WarehouseParams& p, int first_instance) {
  int structure = first_instance;
  const auto profile = roof_profile(p);
  if (p.purlins_per_side <= 0 || profile.size() <= 2) return structure;
  const double hx = p.length_m / 2;
  const double t = p.truss_size_m;
  std::vector<double> length = {0.0};
  for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
    length.push_back(length.back() + (profile[k + 1] - profile[k]).norm());
  }
  const int n = 2 * p.purlins_per_side;
  for (int i = 0; i < n; ++i) {
    const double s = length.back() * (i + 0.5) / n;
    std::size_t k = 0;
    while (k + 2 < length.size() && length[k + 1] < s) ++k;
    const double f = (s - length[k]) / (length[k + 1] - length[k]);
    const Eigen::Vector2d yz = profile[k] + f * (profile[k + 1] - profile[k]);
    const double z = yz.y() - t - 0.06;
    add_beam(scene, {-hx, yz.x(), z}, {hx, yz.x(), z}, 0.12, 0.12, Eigen::Vector3d::UnitZ(), SemanticClass::kStructure,
             structure++);
  }
  return structure;
}

int add_ladders(Scene& scene, const WarehouseParams& p, int first_instance) {
  int structure = first_instance;
  for (const auto& l : p.ladders) {
    const WallFrame w = wall_frame(p, l.wall);
    const double u = w.axis_sign * l.position_m;
    const double off = 0.2;
    for (double s : {-0.5, 0.5}) {
      add_beam(scene, w.at(u + s * l.width_m, 0.0, -off), w.at(u + s * l.width_m, l.height_m, -off), 0.06, 0.06,
               w.inward, SemanticClass::kStructure, structure);
    }
    for (double v = 0.3; v < l.height_m - 0.1; v += 0.3) {
      add_beam(scene, w.at(u - 0.5 * l.width_m, v, -off), w.at(u + 0.5 * l.width_m, v, -off), 0.04, 0.04,
               Eigen::Vector3d::UnitZ(), SemanticClass::kStructure, structure);
    }
    ++structure;
  }
  return structure;
}

int add_walkways(Scene& scene, const WarehouseParams& p, int first_instance) {
  int structure = first_instance;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (const auto& wk : p.walkways) {
    const WallFrame w = wall_frame(p, wk.wall);
    double u0 = w.axis_sign * wk.start_m;
    double u1 = w.axis_sign * wk.end_m;
    if (u0 > u1) std::swap(u0, u1);
    const double deck = 0.1;
    add_beam(scene, w.at(u0, wk.height_m - deck / 2, -wk.width_m / 2),
             w.at(u1, wk.height_m - deck / 2, -wk.width_m / 2), wk.width_m, deck, up, SemanticClass::kStructure,
             structure);
    const double rail = wk.width_m - 0.05;
    add_beam(scene, w.at(u0, wk.height_m + 1.0, -rail), w.at(u1, wk.height_m + 1.0, -rail), 0.05, 0.05, up,
             SemanticClass::kStructure, structure);
    const int posts = std::max(2, static_cast<int>(std::ceil((u1 - u0) / 2.5)) + 1);
    for (int i = 0; i < posts; ++i) {
      const double u = u0 + (u1 - u0) * i / (posts - 1);
      add_beam(scene, w.at(u, wk.height_m, -rail), w.at(u, wk.height_m + 1.0, -rail), 0.05, 0.05, w.inward,
               SemanticClass::kStructure, structure);
    }
    ++structure;
  }
  return structure;
}

}  // namespace granary::scenes
