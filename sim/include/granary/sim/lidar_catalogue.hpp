// The LiDAR catalogue: sim/catalogue/lidars.yaml (every value with its datasheet source), compiled
// in; model files and pattern CSVs of one's own; per-sensor overrides of a model's fields. A
// model file or override that cannot be used throws ConfigError ("FILE[:LINE]: FIELD: expected
// ...", granary/sim/config_reader.hpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "granary/core/config_reader.hpp"
#include "granary/sim/lidar_model.hpp"

namespace granary::sim {

// The text of sim/catalogue/lidars.yaml.
const char* lidar_catalogue_yaml();

// The catalogue's model names, in file order, and a model by name.
std::vector<std::string> lidar_model_names();
std::optional<LidarModel> lidar_model_by_name(const std::string& name);

// A model from a YAML file (the fields of one catalogue entry, plus `name`) or a pattern CSV
// (time_s, azimuth_deg, zenith_deg[, ring] per line; docs/sensors.md). Relative `pattern_csv`
// paths inside a YAML file are relative to that file.
LidarModel load_lidar_model(const std::string& path);
// A catalogue name, or else a path (.yaml, .yml, .csv) relative to `base_dir`.
LidarModel resolve_lidar_model(const std::string& name_or_path, const std::string& base_dir, const std::string& file,
                               int line, const std::string& field);

// Applies a map of overrides (the physics fields of a model file, plus integration_time_s and
// columns) to `model`; `field` is the dotted path of the map for messages.
void apply_lidar_overrides(LidarModel& model, const YAML::Node& overrides, const std::string& file,
                           const std::string& field);

}  // namespace granary::sim
