// An OpenMesh mesh's vertices as Eigen points, for the mesh reader, writer and repair: one
// template for both the triangle meshes of scenes and the polygon meshes OpenMesh reads.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace granary::scenes {

template <class M>
Eigen::Vector3d point_of(const M& mesh, typename M::VertexHandle v) {
  const auto& p = mesh.point(v);
  return {p[0], p[1], p[2]};
}

template <class M>
std::vector<Eigen::Vector3d> face_points(const M& mesh, typename M::FaceHandle f) {
  std::vector<Eigen::Vector3d> v;
  for (auto vh : mesh.fv_range(f)) v.push_back(point_of(mesh, vh));
  return v;
}

}  // namespace granary::scenes
