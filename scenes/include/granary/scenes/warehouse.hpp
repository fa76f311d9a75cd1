// The procedural flat (horizontal) grain warehouse: a grain surface levelled at z = 0 (with
// optional undulation, piles, ridges and robot tracks), four walls with openings and gable ends,
// a pitched, arched or flat roof on trusses and purlins, a column grid and equipment.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "granary/scenes/grain_surface.hpp"
#include "granary/scenes/scene.hpp"

namespace granary::scenes {

// The four walls; the numbers are their instance ids (class wall).
enum class WallSide { kSouth = 0, kNorth = 1, kEast = 2, kWest = 3 };  // y = -W/2, +W/2, x = +L/2, -L/2
std::string to_string(WallSide side);

enum class RoofShape { kPitched, kArched, kFlat };
std::string to_string(RoofShape shape);

struct BoxEquipment {
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();  // centre of the footprint, on the grain
  Eigen::Vector3d size_m = Eigen::Vector3d::Ones();    // length x, width y, height z
};

struct DuctEquipment {
  Eigen::Vector2d start_xy_m = Eigen::Vector2d::Zero();  // laid on the grain along start -> end
  Eigen::Vector2d end_xy_m = Eigen::Vector2d::UnitX();
  double radius_m = 0.3;
};

enum class OpeningKind { kDoor, kWindow, kVent };
std::string to_string(OpeningKind kind);

// A rectangular opening in a wall. Doors and vents are closed panels set back behind the wall;
// windows are holes a ray passes through. Position along the wall's own axis (x for south and
// north, y for east and west), measured from the wall's middle.
struct WallOpening {
  WallSide wall = WallSide::kSouth;
  OpeningKind kind = OpeningKind::kDoor;
  double center_m = 0.0;
  double bottom_m = 0.0;  // sill above the grain
  double width_m = 4.0;
  double height_m = 4.0;
};

struct ConveyorEquipment {  // a belt conveyor on legs standing on the grain
  Eigen::Vector3d start_m = Eigen::Vector3d(0, 0, 1);
  Eigen::Vector3d end_m = Eigen::Vector3d(10, 0, 3);
  double width_m = 0.8;
};

struct LadderEquipment {  // a fixed ladder against a wall, from the grain up
  WallSide wall = WallSide::kSouth;
  double position_m = 0.0;  // along the wall, as for openings
  double height_m = 6.0;
  double width_m = 0.5;
};

struct LightEquipment {  // a lamp body hanging under the roof
  Eigen::Vector3d center_m = Eigen::Vector3d(0, 0, 7);
  Eigen::Vector3d size_m = Eigen::Vector3d(0.6, 0.3, 0.15);
};

struct PipeEquipment {
  Eigen::Vector3d start_m = Eigen::Vector3d(0, 0, 5);
  Eigen::Vector3d end_m = Eigen::Vector3d(10, 0, 5);
  double radius_m = 0.1;
};

struct Walkway {  // a deck with a handrail along a wall
  WallSide wall = WallSide::kNorth;
  double start_m = -10.0;  // along the wall, as for openings
  double end_m = 10.0;
  double height_m = 5.0;  // deck surface above the grain
  double width_m = 1.0;
};

// World frame: x along the hall, y across it, z up, origin at the centre of the grain level.
struct WarehouseParams {
  double length_m = 48.0;
  double width_m = 24.0;
  double eave_height_m = 8.0;    // wall height above the grain
  double ridge_height_m = 11.0;  // roof ridge (or crown of the arch) above the grain, along x at y = 0
  RoofShape roof_shape = RoofShape::kPitched;
  int roof_segments = 12;        // facets of an arched roof
  double truss_spacing_m = 0.0;  // 0: no trusses
  double truss_size_m = 0.25;    // chord and rafter cross-section
  int purlins_per_side = 0;
  double column_spacing_m = 8.0;
  double column_size_m = 0.5;
  int interior_column_rows = 0;  // rows of free-standing columns between the side walls
  GrainSurfaceParams grain;
  std::vector<WallOpening> openings;
  std::vector<BoxEquipment> boxes = {
      {{16.0, -4.0, 0.0}, {2.5, 2.0, 2.2}},  // machinery ahead of the default robot pose
      {{14.0, 5.0, 0.0}, {2.0, 2.0, 3.0}},   // a hopper
      {{-2.0, 6.0, 0.0}, {1.2, 2.0, 1.8}},   // a cabinet behind and left of the robot
  };
  std::vector<DuctEquipment> ducts = {
      {{-20.0, 2.5}, {20.0, 2.5}, 0.3},  // aeration duct laid on the grain
  };
  std::vector<ConveyorEquipment> conveyors;
  std::vector<LadderEquipment> ladders;
  std::vector<LightEquipment> lights;
  std::vector<PipeEquipment> pipes;
  std::vector<Walkway> walkways;
  int duct_segments = 24;

  // Throws std::invalid_argument "field: expected ..." when a value is out of range.
  void validate() const;
};

// Instances: walls by WallSide; columns, trusses and purlins, and equipment each numbered from 0
// within their class in the order above (boxes, ducts, conveyors, lights, pipes; then ladders and
// walkways after the trusses and purlins in class structure).
Scene make_warehouse(const WarehouseParams& params);

// The roof profile across the hall, from (y = -W/2, eave) to (y = +W/2, eave), as (y, z) points.
std::vector<Eigen::Vector2d> roof_profile(const WarehouseParams& params);

}  // namespace granary::scenes
