// The `--cloud NAME=FILE` argument of `granary register` and `granary evaluate`.
#pragma once

#include <string>

#include "granary/experiment/cloud_registration.hpp"

namespace granary::apps {

// Throws core::ConfigError naming --cloud for anything but NAME=FILE with both parts non-empty.
experiment::CloudInput parse_cloud_argument(const std::string& argument);

}  // namespace granary::apps
