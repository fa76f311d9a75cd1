#include "granary/core/file_name.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace granary::core {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace granary::core
