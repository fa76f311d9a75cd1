// The photo side of a sweep spec (`photo:` instead of `experiment:`): where its experiment comes
// from, and one trial's experiment. Internal to studies/.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "granary/core/config_reader.hpp"
#include "granary/photo/photo_experiment.hpp"

namespace granary::studies {

// `photo`: close-range or uav (a preset's text), or a photo experiment file relative to BASE_DIR,
// whose directory becomes *PHOTO_BASE_DIR (else BASE_DIR). Fails through R.
std::string read_photo_text(core::MapReader& r, const std::string& base_dir, std::string* photo_base_dir);

// One cell's photo experiment DOC at SEED; a ConfigError names CELL_SOURCE and the field.
photo::PhotoExperiment photo_trial(YAML::Node doc, std::uint64_t seed, const std::string& cell_source,
                                   const std::string& photo_base_dir);

}  // namespace granary::studies
