// The parts of the warehouse, each adding its faces to a scene (make_warehouse calls them in one
// fixed order), and the wall frame that walls, ladders and walkways are built in.
#pragma once

#include <Eigen/Geometry>

#include "granary/scenes/warehouse.hpp"

namespace granary::scenes {

// A wall as a frame: points are origin + u * along + v * z; `inward` is its visible side.
struct WallFrame {
  Eigen::Vector3d origin;  // middle of the wall's foot
  Eigen::Vector3d along;   // u axis: along x (inward x along = +z, so polygons in (u, v) are CCW)
  Eigen::Vector3d inward;
  double half_length_m;
  double axis_sign;  // u = axis_sign * (position along the world axis)

  Eigen::Vector3d at(double u, double v, double depth = 0.0) const {
    return origin + u * along + v * Eigen::Vector3d::UnitZ() - depth * inward;
  }
};

WallFrame wall_frame(const WarehouseParams& p, WallSide side);

inline double grain_z(const WarehouseParams& p, double x, double y) { return grain_height(p.grain, {x, y}).z_m; }

// The hall shell (warehouse_hall.cpp): a wall with its openings and, on the end walls, its gable;
// the roof facets, seen from below, one plane each.
void add_wall(Scene& scene, const WarehouseParams& p, WallSide side);
void add_roof(Scene& scene, const WarehouseParams& p);

// The frame (warehouse_structure.cpp). Columns are numbered from 0 in class column; the rest are
// class structure, numbered from `first_instance` on, and return the instance after their last.
void add_columns(Scene& scene, const WarehouseParams& p);
int add_trusses(Scene& scene, const WarehouseParams& p, int first_instance);
int add_purlins(Scene& scene, const WarehouseParams& p, int first_instance);
int add_ladders(Scene& scene, const WarehouseParams& p, int first_instance);
int add_walkways(Scene& scene, const WarehouseParams& p, int first_instance);

// Boxes, ducts, conveyors, lights and pipes, numbered from 0 in that order in class equipment
// (warehouse_equipment.cpp).
void add_equipment(Scene& scene, const WarehouseParams& p);

}  // namespace granary::scenes
