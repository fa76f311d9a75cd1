// The per-face truth as mesh files carry it beside the geometry: the label file (docs/scenes.md),
// read here and written by write_label_file, and the names of granary's PLY face properties.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "granary/scenes/scene.hpp"

namespace granary::scenes {

inline constexpr const char* kClassProperty = "granary_class";
inline constexpr const char* kInstanceProperty = "granary_instance";
inline constexpr const char* kPlaneProperty = "granary_plane";

struct FileLabels {
  std::vector<FaceTruth> faces;  // in the mesh's face order
  std::map<int, Plane> planes;   // by the file's plane id
};

// Throws SceneFileError naming the file and line of a malformed entry, or when the file does not
// hold one label line per mesh face.
FileLabels read_label_file(const std::string& path, std::size_t expected_faces);

}  // namespace granary::scenes
