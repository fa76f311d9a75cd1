// A picture of one image's fine residuals: each kept tie point's observation as a dot and its
// residual vector (projection minus observation) as a line, magnified, on the image's frame.
#pragma once

#include "granary/core/png_image.hpp"
#include "granary/photo/photo_experiment.hpp"

namespace granary::photo {

// The image with the most observations, at most WIDTH_PX wide; residuals drawn MAGNIFY times long.
core::RgbImage residual_image(const PhotoOutcome& outcome, int width_px = 960, double magnify = 50.0);

}  // namespace granary::photo
