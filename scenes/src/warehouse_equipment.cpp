#include <algorithm>
#include <cmath>

#include "granary/scenes/mesh_builder.hpp"
#include "warehouse_parts.hpp"

namespace granary::scenes {
namespace {

// The belt, and pairs of legs down to the grain at most about 4 m apart.
void add_conveyor(Scene& scene, const WarehouseParams& p, const ConveyorEquipment& cv, int instance) {
  const double belt = 0.25;
  add_beam(scene, cv.start_m, cv.end_m, cv.width_m, belt, Eigen::Vector3d::UnitZ(), SemanticClass::kEquipment,
           instance);
  const Eigen::Vector3d axis = cv.end_m - cv.start_m;
  const Eigen::Vector2d across = Eigen::Vector2d(-axis.y(), axis.x()).normalized() * (cv.width_m / 2 - 0.05);
  const int legs = std::max(2, static_cast<int>(std::ceil(axis.head<2>().norm() / 4.0)) + 1);
  for (int i = 0; i < legs; ++i) {
    const Eigen::Vector3d at = cv.start_m + axis * (0.05 + 0.9 * i / (legs - 1));
    for (double s : {-1.0, 1.0}) {
      const Eigen::Vector2d xy = at.head<2>() + s * across;
      const double foot = grain_z(p, xy.x(), xy.y()) - 0.2;
      const double top = at.z() - belt / 2;
      if (top - foot > 0.1) {
        add_beam(scene, {xy.x(), xy.y(), foot}, {xy.x(), xy.y(), top}, 0.08, 0.08, Eigen::Vector3d::UnitX(),
                 SemanticClass::kEquipment, instance);
      }
    }
  }
}

}  // namespace

void add_equipment(Scene& scene, const WarehouseParams& p) {
  int equipment = 0;
  for (const auto& b : p.boxes) {
    const Eigen::Vector3d half(b.size_m.x() / 2, b.size_m.y() / 2, 0.0);
    add_box(scene, Eigen::AlignedBox3d(b.center_m - half, b.center_m + half + Eigen::Vector3d(0, 0, b.size_m.z())),
            SemanticClass::kEquipment, equipment++);
  }
  for (const auto& d : p.ducts) {
    add_cylinder(scene,
                 {d.start_xy_m.x(), d.start_xy_m.y(), grain_z(p, d.start_xy_m.x(), d.start_xy_m.y()) + d.radius_m},
                 {d.end_xy_m.x(), d.end_xy_m.y(), grain_z(p, d.end_xy_m.x(), d.end_xy_m.y()) + d.radius_m}, d.radius_m,
                 p.duct_segments, SemanticClass::kEquipment, equipment++);
  }
  for (const auto& cv : p.conveyors) add_conveyor(scene, p, cv, equipment++);
  for (const auto& l : p.lights) {
    add_box(scene, Eigen::AlignedBox3d(l.center_m - l.size_m / 2, l.center_m + l.size_m / 2), SemanticClass::kEquipment,
            equipment++, true);
  }
  for (const auto& pipe : p.pipes) {
    add_cylinder(scene, pipe.start_m, pipe.end_m, pipe.radius_m, 12, SemanticClass::kEquipment, equipment++);
  }
}

}  // namespace granary::scenes
