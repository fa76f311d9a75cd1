// Scene specs from YAML: a preset of the catalogue (scenes/presets/, compiled in), an
// experiment's `scene:` block (a preset with overrides, generator fields, or a mesh path) or a
// SCENE.yaml file holding the same fields. Errors are ConfigErrors naming file and field.
#pragma once

#include <string>

#include "granary/core/config_reader.hpp"
#include "granary/scenes/scene_spec.hpp"

namespace granary::scenes {

// The preset's spec; throws ConfigError listing the presets for an unknown name.
SceneSpec preset_scene(const std::string& name);

SceneSpec parse_scene_yaml(const std::string& yaml_text, const std::string& source_name);
SceneSpec load_scene_yaml(const std::string& path);

// A command-line scene argument: a preset name, a SCENE.yaml, or a mesh file (OBJ, PLY, STL, OFF).
SceneSpec scene_spec_from_argument(const std::string& argument);

// Reads `r` (a scene map) over `spec`: `preset` replaces it first, then every field given
// overrides; relative mesh paths are resolved against `base_dir`. Rejects unknown fields. The
// one reader of a scene block, shared by experiment files, scene files and the presets.
void read_scene_block(core::MapReader& r, SceneSpec& spec, const std::string& base_dir);

// "metres per unit" of a unit name: m, dm, cm, mm, in, ft; 0 for an unknown name.
double metres_per_unit(const std::string& unit);

}  // namespace granary::scenes
