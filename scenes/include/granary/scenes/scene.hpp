// A scene is a triangle mesh (OpenMesh) whose every face carries its truth: semantic class,
// instance id and, for faces on a planar primitive, the id of that primitive's analytic plane.
#pragma once

#include <Eigen/Geometry>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cstdint>
#include <vector>

#include "granary/scenes/semantic_class.hpp"

namespace granary::scenes {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// The plane n . x + d = 0, with |n| = 1 and n pointing to the side the surface is seen from.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;  // d, metres

  double signed_distance(const Eigen::Vector3d& point) const { return normal.dot(point) + offset; }
};

inline constexpr int kNoPlane = -1;
// The most planes a scene holds, ids 0 .. kMaxPlanes - 1: the ray caster keeps a face's plane id
// in 24 bits of one word with its class (sim/embree_scene.hpp's FaceRecord).
inline constexpr int kMaxPlanes = 1 << 23;

struct FaceTruth {
  SemanticClass semantic = SemanticClass::kUnknown;
  int instance = 0;         // which wall, which column, which piece of equipment
  int plane_id = kNoPlane;  // index into Scene::planes(), or kNoPlane
};

class Scene {
 public:
  Scene();

  // Registers an analytic plane and returns its id; throws std::length_error past kMaxPlanes.
  int add_plane(const Plane& plane);

  // Adds a polygon (convex, vertices counter-clockwise seen from the visible side) as a fan of
  // triangles sharing the polygon's own vertices.
  void add_polygon(const std::vector<Eigen::Vector3d>& vertices, const FaceTruth& truth);

  const Mesh& mesh() const { return mesh_; }
  const std::vector<Plane>& planes() const { return planes_; }
  std::size_t num_faces() const { return mesh_.n_faces(); }
  FaceTruth truth(int face_index) const;

  Eigen::AlignedBox3d bounds() const;

  // A hash of every vertex, face and truth (FNV-1a): equal scenes hash equal, on any machine.
  std::uint64_t content_hash() const;

 private:
  Mesh mesh_;
  std::vector<Plane> planes_;
  // Named OpenMesh face properties, so that a mesh writer can carry them.
  OpenMesh::FPropHandleT<int> semantic_;
  OpenMesh::FPropHandleT<int> instance_;
  OpenMesh::FPropHandleT<int> plane_id_;
};

}  // namespace granary::scenes
