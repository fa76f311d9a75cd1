// The grain surface of a store: a height field over the floor plan, levelled at z = 0 and shaped
// by seeded undulation, conical piles and ridges at the angle of repose, and robot tracks.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "granary/scenes/scene.hpp"

namespace granary::scenes {

// Grain poured onto a point: a cone whose flank stands at the angle of repose.
struct GrainPile {
  Eigen::Vector2d center_xy_m = Eigen::Vector2d::Zero();
  double height_m = 3.0;             // apex above the level
  double repose_angle_rad = 0.4712;  // 27 deg: wheat, maize and barley lie at about 25-30 deg
  double base_radius_m() const;      // height / tan(angle)
  double volume_m3() const;          // the cone formula
};

// Grain poured along a line (a conveyor's discharge): a prism with half-cone ends.
struct GrainRidge {
  Eigen::Vector2d start_xy_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_xy_m = Eigen::Vector2d::UnitX();
  double height_m = 2.0;
  double repose_angle_rad = 0.4712;
};

// The two ruts a tracked robot leaves: parallel to start -> end, `gauge_m` apart.
struct RobotTrack {
  Eigen::Vector2d start_xy_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_xy_m = Eigen::Vector2d::UnitX();
  double gauge_m = 1.2;  // between the rut centres
  double rut_width_m = 0.4;
  double depth_m = 0.08;
};

struct GrainSurfaceParams {
  double cell_m = 2.0;                  // grid spacing of the height field
  double undulation_amplitude_m = 0.0;  // 0 = levelled flat
  double undulation_wavelength_m = 6.0;
  std::uint64_t seed = 1;  // of the undulation
  std::vector<GrainPile> piles;
  std::vector<GrainRidge> ridges;
  std::vector<RobotTrack> tracks;
};

// The surface height above the level at (x, y), and which feature shapes it there: 0 the levelled
// surface, 1 + i pile i, 1 + piles + j ridge j, then the tracks.
struct GrainHeight {
  double z_m = 0.0;
  int instance = 0;
};
GrainHeight grain_height(const GrainSurfaceParams& params, const Eigen::Vector2d& xy);

// Validates against the floor rectangle; throws std::invalid_argument "field: expected ...".
void validate_grain_surface(const GrainSurfaceParams& params, const Eigen::Vector2d& min_xy,
                            const Eigen::Vector2d& max_xy);

// Tessellates the height field over the rectangle, facing up. Faces lying exactly on the level get
// the level's plane (returned); shaped faces carry no plane.
int add_grain_surface(Scene& scene, const GrainSurfaceParams& params, const Eigen::Vector2d& min_xy,
                      const Eigen::Vector2d& max_xy);

}  // namespace granary::scenes
