// A picture of a scene through the Embree ray caster: orthographic, shaded, coloured by semantic
// class, with the roof and back faces cut away so that the inside of a hall shows.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "granary/core/png_image.hpp"
#include "granary/scenes/scene.hpp"

namespace granary::sim {

enum class View { kTop, kSide, kIso };  // from above; from the south (-y); from south-west above
std::string to_string(View view);

struct RenderSettings {
  View view = View::kIso;
  int width_px = 640;
  int height_px = 400;
  Eigen::AlignedBox3d frame;  // the region the picture frames; empty (the default): the scene's bounds
};

// A render's orthographic mapping: the view plane's centre and axes, and its scale.
struct RenderProjection {
  Eigen::Vector3d centre, right, up, direction;  // direction: the way the rays go
  double metres_per_px = 1.0;
  int width_px = 0, height_px = 0;
  // The image position of a world point: x right, y down, pixel (i, j) spans [i, i+1) x [j, j+1).
  Eigen::Vector2d pixel_of(const Eigen::Vector3d& point_world) const;
};

RenderProjection render_projection(const scenes::Scene& scene, const RenderSettings& settings);

// Throws std::invalid_argument for a size outside [16, 8192] pixels.
core::RgbImage render_scene(const scenes::Scene& scene, const RenderSettings& settings);

}  // namespace granary::sim
