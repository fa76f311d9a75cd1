// OpenMesh's IO header must precede the mesh kernel headers (its writers register per mesh type).
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "granary/scenes/mesh_file.hpp"

#include "granary/core/atomic_file.hpp"
#include "granary/core/file_name.hpp"
#include "mesh_labels.hpp"
#include "mesh_points.hpp"
#include "mesh_repair.hpp"

#include <filesystem>
#include <stdexcept>

namespace granary::scenes {
namespace {

namespace fs = std::filesystem;

// Each face's class as its colour and its truth in granary's face properties, which the PLY
// writer carries.
void add_truth_properties(const Scene& scene, const std::vector<int>& source_face, Mesh& mesh) {
  mesh.request_face_colors();
  OpenMesh::FPropHandleT<int> cls, inst, pid;
  mesh.add_property(cls, kClassProperty);
  mesh.add_property(inst, kInstanceProperty);
  mesh.add_property(pid, kPlaneProperty);
  for (auto h : {cls, inst, pid}) mesh.property(h).set_persistent(true);
  for (const auto& f : mesh.faces()) {
    const FaceTruth t = scene.truth(source_face[f.idx()]);
    const auto c = class_colour(t.semantic);
    mesh.set_color(f, Mesh::Color(c[0], c[1], c[2]));
    mesh.property(cls, f) = static_cast<int>(t.semantic);
    mesh.property(inst, f) = t.instance;
    mesh.property(pid, f) = t.plane_id;
  }
}

void write_openmesh(const Mesh& mesh, const std::string& path, const std::string& shown, const std::string& ext) {
  OpenMesh::IO::Options io = OpenMesh::IO::Options::FaceColor;
  if (ext == ".ply") io += OpenMesh::IO::Options::Custom;  // ASCII: OpenMesh reads custom properties only so
  // OpenMesh's writers log progress and failures on their own streams; granary says which file.
  omlog().disable();
  omout().disable();
  omerr().disable();
  const bool ok = OpenMesh::IO::write_mesh(mesh, path, io, 10);
  omlog().enable();
  omout().enable();
  omerr().enable();
  if (!ok) throw std::runtime_error(shown + ": cannot write the mesh");
}

// The scene as written, face by face, so that its label file pairs with the mesh file.
Scene in_written_order(const Scene& scene, const Mesh& mesh, const std::vector<int>& source_face) {
  Scene ordered;
  for (const auto& p : scene.planes()) ordered.add_plane(p);
  for (const auto& f : mesh.faces()) ordered.add_polygon(face_points(mesh, f), scene.truth(source_face[f.idx()]));
  return ordered;
}

}  // namespace

std::vector<std::string> write_scene_mesh(const Scene& scene, const std::string& path) {
  const std::string ext = core::lower_extension(path);
  if (ext != ".obj" && ext != ".ply") throw SceneFileError(path, "expected an output file ending in .obj or .ply");
  std::vector<int> source_face;
  Mesh mesh = welded(scene, &source_face);
  add_truth_properties(scene, source_face, mesh);
  if (ext == ".ply") {
    core::write_file_atomically(path, [&](const std::string& temp) { write_openmesh(mesh, temp, path, ext); });
  } else {
    write_openmesh(mesh, path, path, ext);  // OBJ writes its .mtl beside, named after the file: in place
  }
  write_label_file(in_written_order(scene, mesh, source_face), path + ".labels");
  std::vector<std::string> written = {path, path + ".labels"};
  if (ext == ".obj" && fs::exists(fs::path(path).replace_extension(".mtl"))) {
    written.push_back(fs::path(path).replace_extension(".mtl").string());
  }
  return written;
}

}  // namespace granary::scenes
