// Internal: reading a scene block with the strict MapReader, shared by experiment files, scene
// files and the compiled-in presets.
#pragma once

#include <string>

#include "granary/scenes/scene_spec.hpp"
#include "granary/core/config_reader.hpp"

namespace granary::eval::detail {

// Reads `r` (a scene map) over `spec`: `preset` replaces it first, then every field given
// overrides; relative mesh paths are resolved against `base_dir`. Rejects unknown fields.
void read_scene_block(core::MapReader& r, scenes::SceneSpec& spec, const std::string& base_dir);

}  // namespace granary::eval::detail
