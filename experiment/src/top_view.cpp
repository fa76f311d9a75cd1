#include "granary/experiment/top_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "granary/core/png_image.hpp"

namespace granary::experiment {

std::vector<int> sensor_colour(int sensor_index) {
  static const int palette[][3] = {{214, 39, 40},  {31, 119, 180},  {44, 160, 44},
                                   {255, 127, 14}, {148, 103, 189}, {140, 86, 75}};
  const int* c = palette[std::abs(sensor_index) % 6];
  return {c[0], c[1], c[2]};
}

std::string sensor_colour_name(int sensor_index) {
  static const char* names[] = {"red", "blue", "green", "orange", "purple", "brown"};
  return names[std::abs(sensor_index) % 6];
}

void write_top_view_png(const std::string& path, const registration::Cloud& cloud, const std::vector<int>& sensor_index,
                        const TopViewSettings& s) {
  if (sensor_index.size() != cloud.size()) throw std::invalid_argument("top view: one sensor index per point expected");
  double min_x = s.half_extent_m, max_x = -s.half_extent_m, min_y = s.half_extent_m, max_y = -s.half_extent_m;
  for (const auto& p : cloud) {
    if (p.z > s.max_z_m || std::abs(p.x) > s.half_extent_m || std::abs(p.y) > s.half_extent_m) continue;
    min_x = std::min<double>(min_x, p.x);
    max_x = std::max<double>(max_x, p.x);
    min_y = std::min<double>(min_y, p.y);
    max_y = std::max<double>(max_y, p.y);
  }
  if (max_x < min_x) min_x = max_x = min_y = max_y = 0.0;  // nothing to draw: a blank image
  const int width = std::max(1, static_cast<int>(std::ceil((max_x - min_x) / s.metres_per_pixel)) + 1);
  const int height = std::max(1, static_cast<int>(std::ceil((max_y - min_y) / s.metres_per_pixel)) + 1);
  core::RgbImage image(width, height, 255);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    if (p.z > s.max_z_m || std::abs(p.x) > s.half_extent_m || std::abs(p.y) > s.half_extent_m) continue;
    const std::vector<int> c = sensor_colour(sensor_index[i]);
    const std::uint8_t colour[3] = {static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
                                    static_cast<std::uint8_t>(c[2])};
    const int x = static_cast<int>(std::lround((p.x - min_x) / s.metres_per_pixel));
    const int y = height - 1 - static_cast<int>(std::lround((p.y - min_y) / s.metres_per_pixel));
    image.set(x, y, colour);
  }
  core::write_png(path, image);
}

}  // namespace granary::experiment
