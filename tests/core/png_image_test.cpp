#include "granary/core/png_image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "../temp_path.hpp"

namespace granary::core {
namespace {

TEST(RgbImageTest, SetIgnoresPixelsOutsideTheImage) {
  RgbImage image(3, 2, 255);
  const std::uint8_t red[3] = {255, 0, 0};
  image.set(2, 1, red);
  image.set(3, 0, red);
  image.set(-1, 1, red);
  EXPECT_EQ(image.rgb.size(), 18u);
  EXPECT_EQ(image.rgb[(1 * 3 + 2) * 3 + 1], 0);  // (2, 1) is red
  int red_pixels = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) red_pixels += image.rgb[i + 1] == 0;
  EXPECT_EQ(red_pixels, 1);
}

TEST(WritePngTest, WritesAPngWithTheImageSize) {
  const std::filesystem::path path = granary::testing::unique_temp_path("granary_png", ".png");
  write_png(path.string(), RgbImage(17, 9, 40));
  std::ifstream in(path, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(header) + 1, 3), "PNG");
  // IHDR: width and height, big-endian, at bytes 16 and 20.
  EXPECT_EQ((header[16] << 24) | (header[17] << 16) | (header[18] << 8) | header[19], 17);
  EXPECT_EQ((header[20] << 24) | (header[21] << 16) | (header[22] << 8) | header[23], 9);
  std::filesystem::remove(path);
}

TEST(WritePngTest, NamesAPathItCannotWrite) {
  try {
    write_png("/nonexistent/dir/x.png", RgbImage(4, 4, 0));
    FAIL() << "expected a std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.png"), std::string::npos);
  }
}

}  // namespace
}  // namespace granary::core
