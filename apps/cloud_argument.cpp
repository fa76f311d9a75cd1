#include "cloud_argument.hpp"

#include "granary/core/config_error.hpp"

namespace granary::apps {

experiment::CloudInput parse_cloud_argument(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == argument.size()) {
    throw core::ConfigError("--cloud", 0, "", "expected NAME=FILE.pcd|ply, got '" + argument + "'");
  }
  return {argument.substr(0, eq), argument.substr(eq + 1)};
}

}  // namespace granary::apps
