// The procedural silo: a vertical cylindrical shell with a conical roof above and a hopper below,
// filled with grain whose surface (z = 0) is levelled or shaped into a cone at the angle of repose.
#pragma once

#include "granary/scenes/scene.hpp"

namespace granary::scenes {

// World frame: z along the silo's axis, origin at the centre of the grain level.
struct SiloParams {
  double radius_m = 10.0;
  double wall_height_m = 14.0;  // shell above the grain level
  double depth_below_m = 4.0;   // shell below the grain level, down to the hopper
  double roof_height_m = 4.0;   // rise of the conical roof above the shell
  double hopper_depth_m = 6.0;  // the hopper cone below the shell, down to its outlet
  double outlet_radius_m = 0.4;
  double surface_cone_height_m = 0.0;  // > 0 a filling cone, < 0 a drawdown funnel, 0 level
  double repose_angle_rad = 0.4712;    // 27 deg
  int segments = 72;                   // facets around the axis
  double grain_cell_m = 1.0;           // ring spacing of the grain surface
  bool ladder = true;                  // an inside ladder on the shell (breaks the symmetry)
  bool hatch = true;                   // a door panel set into the shell at the grain level
  int cables = 4;                      // temperature cables hanging from the roof, at half the radius
  double cable_radius_m = 0.1;

  // Throws std::invalid_argument "field: expected ..." when a value is out of range.
  void validate() const;
};

// Instances: shell 0 and hopper 1 (class wall), roof 0, grain 0, ladder 0 (structure), hatch 0
// (opening), cable i (equipment).
Scene make_silo(const SiloParams& params);

}  // namespace granary::scenes
