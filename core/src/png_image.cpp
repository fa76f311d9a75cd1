#include "granary/core/png_image.hpp"

#include <png.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>

#include "granary/core/atomic_file.hpp"

namespace granary::core {

namespace {

void write_png_file(const std::string& path, const RgbImage& image) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot open the image file for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": libpng could not start");
  }
  // libpng reports errors by longjmp; nothing with a destructor lives between here and the end.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": libpng failed to write the image");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, image.width_px, image.height_px, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 9);
  png_write_info(png, info);
  for (int y = 0; y < image.height_px; ++y) {
    png_write_row(png, const_cast<png_bytep>(&image.rgb[static_cast<std::size_t>(y) * image.width_px * 3]));
  }
  png_write_end(png, nullptr);
  if (std::fflush(file.get()) != 0) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": cannot write the image file");
  }
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file.release()) != 0) throw std::runtime_error(path + ": cannot write the image file");
}

}  // namespace

void write_png(const std::string& path, const RgbImage& image) {
  write_file_atomically(path, [&](const std::string& temp) {
    try {
      write_png_file(temp, image);
    } catch (const std::runtime_error&) {  // its message names the temporary file
      throw std::runtime_error(path + ": cannot write the image file");
    }
  });
}

bool is_whole_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  static const std::string kEnd("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return bytes.size() >= kSignature.size() + kEnd.size() && bytes.compare(0, kSignature.size(), kSignature) == 0 &&
         bytes.compare(bytes.size() - kEnd.size(), kEnd.size(), kEnd) == 0;
}

}  // namespace granary::core
