// Repair of a mesh file as it is read: NaN coordinates patched so that OpenMesh reads the rest,
// degenerate and repeated triangles dropped, plane ids kept only where their faces are planar;
// and the welding of a scene's triangle soup, for writing and for checking.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "granary/scenes/mesh_file.hpp"

namespace granary::scenes {

struct Triangle {
  std::array<Eigen::Vector3d, 3> v;
  FaceTruth truth;
};

struct RepairedText {
  std::string text;                // empty when nothing needed repair
  std::set<std::size_t> vertices;  // the vertex records that held a non-finite coordinate
};

// OpenMesh's ASCII readers stop at a "nan" coordinate and return an empty mesh. To repair rather
// than reject, the vertex records holding one are found here and their tokens replaced by a
// stand-in in a copy for OpenMesh to read. An STL's are a SceneFileError: its facets repeat
// their vertices, so there is no vertex to drop.
RepairedText repair_non_finite_vertices(const std::string& path, const std::string& ext);

// Whether a coordinate OpenMesh read is the stand-in for a non-finite one.
bool is_stand_in(double x);

// Drops triangles of (near) zero area and repeats of an earlier triangle, keeping the order;
// counts both in `d`.
void drop_degenerate_and_duplicate(std::vector<Triangle>& triangles, MeshDiagnostics& d);

// Keeps a plane id where every face carrying it lies within 1 mm of its plane (the label file's,
// or else one fitted to the faces): the plane is added to `scene` and the id becomes the scene's.
// Other ids are removed from their faces and counted in `d.dropped_planes`.
void keep_planar_plane_ids(std::vector<Triangle>& triangles, const std::map<int, Plane>& file_planes, Scene& scene,
                           MeshDiagnostics& d);

// One line per kind of repair, naming the file.
std::vector<std::string> repair_warnings(const std::string& path, const MeshDiagnostics& d);

// The scene's triangles with shared vertices, for writing and for counting open edges;
// `source_face` (optional) gets the scene face of each welded face.
Mesh welded(const Scene& scene, std::vector<int>* source_face = nullptr);

}  // namespace granary::scenes
