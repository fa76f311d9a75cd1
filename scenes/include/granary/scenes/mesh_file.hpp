// User meshes and scene files: OBJ, PLY, STL and OFF through OpenMesh IO, with per-face labels
// from a label file, PLY face properties or class face colours; checking, repairing and writing.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "granary/scenes/scene.hpp"

namespace granary::scenes {

// A mesh or label file that cannot be used: what() is "FILE: what is wrong".
class SceneFileError : public std::runtime_error {
 public:
  SceneFileError(const std::string& file, const std::string& message);
};

enum class UpAxis { kZ, kY };  // kY: modelling tools' Y-up, turned to z-up (x, y, z) -> (x, -z, y)

struct MeshFileOptions {
  std::string path;
  std::string labels_path;    // optional label file (docs/scenes.md); overrides labels in the mesh
  double unit_scale_m = 1.0;  // metres per file unit (0.001 for a mesh in millimetres)
  UpAxis up_axis = UpAxis::kZ;
};

// What a mesh file holds and what is wrong with it, counted as read (before repair).
struct MeshDiagnostics {
  std::size_t vertices = 0;
  std::size_t faces = 0;             // the file's faces (polygons)
  std::size_t triangles = 0;         // kept, after triangulation and repair
  std::size_t nan_vertices = 0;      // vertices with a non-finite coordinate
  std::size_t nan_faces = 0;         // faces dropped because they use one
  std::size_t degenerate_faces = 0;  // triangles of (near) zero area, dropped
  std::size_t duplicate_faces = 0;   // triangles repeating another's three vertices, dropped
  std::size_t open_edges = 0;        // edges with a face on one side only
  std::size_t dropped_planes = 0;    // plane ids whose faces do not lie on one plane, removed
  std::string label_source;          // "label file", "face properties", "face colours" or "none"
};

struct LoadedMesh {
  Scene scene;
  MeshDiagnostics diagnostics;
  std::vector<std::string> warnings;  // one line per repair, naming the file
};

LoadedMesh load_mesh_file(const MeshFileOptions& options);

// Open edges, degenerate and duplicate faces of a scene's own mesh (its vertices welded first).
MeshDiagnostics check_scene(const Scene& scene);

// Writes OBJ or PLY (by extension): vertices welded, class as face colour; PLY (ASCII) also carries
// the face properties granary_class, granary_instance, granary_plane; a label file with the
// planes goes beside the mesh as PATH.labels. Returns the files written. An unsupported
// extension is a SceneFileError; a file that cannot be written a std::runtime_error.
std::vector<std::string> write_scene_mesh(const Scene& scene, const std::string& path);
void write_label_file(const Scene& scene, const std::string& path);

// The colour of each class in written meshes and rendered images.
std::array<std::uint8_t, 3> class_colour(SemanticClass semantic);

// Area per class, m^2.
std::map<SemanticClass, double> area_per_class(const Scene& scene);

}  // namespace granary::scenes
