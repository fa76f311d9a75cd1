// Strict reading of granary's YAML files (LiDAR models, experiments, scenes, sweeps): every read
// names its dotted field path, and unknown keys are rejected so that a typo is an error, not a
// silently ignored setting. Errors are ConfigError, one line naming file, line and field.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "granary/core/config_error.hpp"

namespace granary::core {

class MapReader {
 public:
  MapReader(const std::string& file, const YAML::Node& node, const std::string& path);

  bool has(const std::string& key) const;
  YAML::Node node(const std::string& key);  // marks the key as read
  std::string field(const std::string& key) const;

  double number(const std::string& key, double fallback);
  // In [lo, hi], else "expected <expected>, got ...".
  double number(const std::string& key, double fallback, double lo, double hi, const std::string& expected);
  double positive(const std::string& key, double fallback);
  // Positive and at most `max_value` (a limit of docs/limits.md).
  double positive(const std::string& key, double fallback, double max_value);
  double non_negative(const std::string& key, double fallback);
  int integer(const std::string& key, int fallback, int min_value);
  int integer(const std::string& key, int fallback, int min_value, int max_value);
  // A list of finite numbers: exactly `size` of them, or any non-empty list for size 0. Required.
  std::vector<double> numbers(const std::string& key, std::size_t size);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback);
  Eigen::Vector2d vec2(const std::string& key, const Eigen::Vector2d& fallback);

  // Throws for the first key that was never read.
  void reject_unknown() const;

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  [[noreturn]] void fail_at(const YAML::Node& at, const std::string& field, const std::string& expected) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
};

// Runs a component's own validate(), turning its "field: expected ..." into a ConfigError.
template <class Validate>
void validated(MapReader& r, Validate&& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const auto colon = what.find(": ");
    if (colon == std::string::npos) r.fail("", what);
    r.fail(what.substr(0, colon), what.substr(colon + 2));
  }
}

// Requires `node` to be a YAML map (or absent); names the field otherwise.
MapReader child_map(MapReader& parent, const std::string& key);

}  // namespace granary::core
