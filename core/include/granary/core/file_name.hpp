// File-name helpers shared by the readers and writers of every layer.
#pragma once

#include <string>

namespace granary::core {

// The extension of `path`, dot included, in lower case ("scan.PCD" -> ".pcd"; "" if none).
std::string lower_extension(const std::string& path);

}  // namespace granary::core
