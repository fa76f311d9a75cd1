// A top view of a merged cloud, one colour per sensor, written as PNG: the quick visual check of
// a registration (doubled walls before, single walls after).
#pragma once

#include <string>
#include <vector>

#include "granary/registration/cloud.hpp"

namespace granary::experiment {

struct TopViewSettings {
  double metres_per_pixel = 0.05;
  double max_z_m = 3.0;         // points higher than this (the roof) would hide the floor plan
  double half_extent_m = 40.0;  // the view is clipped to |x|, |y| <= this around the origin
};

// Colour of sensor i in the top views (RGB), cycling through a small palette.
std::vector<int> sensor_colour(int sensor_index);
std::string sensor_colour_name(int sensor_index);  // "red", "blue", ...

// Draws the points (x right, y up in the image) in the order given; `sensor_index` per point
// picks its colour. Throws std::runtime_error naming the path when it cannot be written.
void write_top_view_png(const std::string& path, const registration::Cloud& cloud, const std::vector<int>& sensor_index,
                        const TopViewSettings& settings = {});

}  // namespace granary::experiment
