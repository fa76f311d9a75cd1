// A picture of the network: the scene rendered from above, the cameras' projection centres and
// viewing directions, and the tie points (kept, removed as gross) and check points over it.
#pragma once

#include "granary/core/png_image.hpp"
#include "granary/photo/photo_experiment.hpp"
#include "granary/sim/render.hpp"

namespace granary::photo {

// The top-view render settings that frame the network's cameras and points, WIDTH_PX wide.
sim::RenderSettings network_view(const Network& network, int width_px = 960);

// The render of SCENE under those settings with the network drawn over it (true camera poses,
// the fine estimate's tie points).
core::RgbImage network_image(const PhotoOutcome& outcome, const scenes::Scene& scene, int width_px = 960);

}  // namespace granary::photo
