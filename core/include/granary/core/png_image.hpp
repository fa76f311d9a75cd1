// An 8-bit RGB image and its PNG writer (libpng): the scene renders and the top views.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace granary::core {

struct RgbImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;  // row-major, top row first, 3 bytes a pixel

  RgbImage() = default;
  RgbImage(int width, int height, std::uint8_t fill)
      : width_px(width), height_px(height), rgb(static_cast<std::size_t>(width) * height * 3, fill) {}
  // Pixels outside the image are ignored, so that callers can draw shapes that cross its edge.
  void set(int x, int y, const std::uint8_t colour[3]) {
    if (x < 0 || y < 0 || x >= width_px || y >= height_px) return;
    std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width_px + x) * 3];
    p[0] = colour[0];
    p[1] = colour[1];
    p[2] = colour[2];
  }
};

// Writes `image` as an 8-bit RGB PNG at the highest compression; throws std::runtime_error
// naming the path when the file cannot be written.
void write_png(const std::string& path, const RgbImage& image);

// True when PATH holds a PNG from its signature to its closing IEND chunk: a writer that ran out
// of room (gnuplot does not notice) leaves one cut short.
bool is_whole_png(const std::string& path);

}  // namespace granary::core
