// A picture of a scene through the Embree ray caster: orthographic, shaded, coloured by semantic
// class, with the roof and back faces cut away so that the inside of a hall shows.
#pragma once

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
};

// Throws std::invalid_argument for a size outside [16, 8192] pixels.
core::RgbImage render_scene(const scenes::Scene& scene, const RenderSettings& settings);

}  // namespace granary::sim
