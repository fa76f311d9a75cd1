// YAML text parsed the way every granary config file is read: a syntax error and a key written
// twice in one map are both ConfigErrors naming the file and line. yaml-cpp itself keeps both
// copies of a duplicated key and answers lookups with one of them, so without this check a
// repeated field would be silently ignored.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace granary::core {

// The document of `text`; `source_name` is the file (or label) errors name.
YAML::Node parse_yaml(const std::string& text, const std::string& source_name);

}  // namespace granary::core
