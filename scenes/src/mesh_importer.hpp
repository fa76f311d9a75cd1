// OpenMesh's importer, minus two ways a malformed file breaks it: OpenMesh's PLY reader sets the
// colour (and normal, status) of a face it could not add (a complex face, handle -1), which
// writes before the start of the face property arrays; and a float colour outside [0, 1] (OFF)
// is cast to a byte, which is undefined. Such faces are skipped, as OpenMesh skips the faces
// themselves, and float colours are clamped.
#pragma once

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <cmath>

namespace granary::scenes {

template <class M>
class GuardedImporter : public OpenMesh::IO::ImporterT<M> {
 public:
  using Base = OpenMesh::IO::ImporterT<M>;
  using Base::Base;
  using Base::set_color;
  using Base::set_normal;
  using Base::set_status;

  void set_normal(OpenMesh::FaceHandle f, const OpenMesh::Vec3f& n) override {
    if (f.is_valid()) Base::set_normal(f, n);
  }
  void set_normal(OpenMesh::FaceHandle f, const OpenMesh::Vec3d& n) override {
    if (f.is_valid()) Base::set_normal(f, n);
  }
  void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec3uc& c) override {
    if (f.is_valid()) Base::set_color(f, c);
  }
  void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec4uc& c) override {
    if (f.is_valid()) Base::set_color(f, c);
  }
  void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec3f& c) override {
    if (f.is_valid()) Base::set_color(f, OpenMesh::Vec3f(unit(c[0]), unit(c[1]), unit(c[2])));
  }
  void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec4f& c) override {
    if (f.is_valid()) Base::set_color(f, OpenMesh::Vec4f(unit(c[0]), unit(c[1]), unit(c[2]), unit(c[3])));
  }
  void set_status(OpenMesh::FaceHandle f, const OpenMesh::Attributes::StatusInfo& s) override {
    if (f.is_valid()) Base::set_status(f, s);
  }

 private:
  static float unit(float x) { return std::isfinite(x) ? std::clamp(x, 0.0f, 1.0f) : 0.0f; }
};

// OpenMesh::IO::read_mesh with the guarded importer.
template <class M>
bool read_mesh_guarded(M& mesh, const std::string& path, OpenMesh::IO::Options& options) {
  mesh.clear();
  GuardedImporter<M> importer(mesh);
  return OpenMesh::IO::IOManager().read(path, importer, options);
}

}  // namespace granary::scenes
