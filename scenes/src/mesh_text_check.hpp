// The checks an OBJ, OFF or STL mesh passes before OpenMesh reads it. OpenMesh's readers drop
// what they cannot read without a word (a face naming a missing vertex, a vertex line cut short,
// a file that ends inside its data) and allocate what an OFF header declares, so a malformed
// mesh would load as a smaller one. PLY meshes are checked by core::check_ply_header.
#pragma once

#include <string>

namespace granary::scenes {

// Throws SceneFileError naming the file, the line and the record for a mesh that is malformed.
// Non-finite coordinates pass: mesh_repair drops their faces with a warning.
void check_mesh_text(const std::string& path, const std::string& ext);

}  // namespace granary::scenes
