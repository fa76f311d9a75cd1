#include "granary/scenes/scene.hpp"

#include <stdexcept>

namespace granary::scenes {

std::string to_string(SemanticClass semantic) {
  switch (semantic) {
    case SemanticClass::kGrain:
      return "grain";
    case SemanticClass::kWall:
      return "wall";
    case SemanticClass::kRoof:
      return "roof";
    case SemanticClass::kColumn:
      return "column";
    case SemanticClass::kEquipment:
      return "equipment";
    case SemanticClass::kStructure:
      return "structure";
    case SemanticClass::kOpening:
      return "opening";
    case SemanticClass::kUnknown:
      break;
  }
  return "unknown";
}

const std::vector<SemanticClass>& all_semantic_classes() {
  static const std::vector<SemanticClass> classes = {
      SemanticClass::kUnknown, SemanticClass::kGrain,     SemanticClass::kWall,      SemanticClass::kRoof,
      SemanticClass::kColumn,  SemanticClass::kEquipment, SemanticClass::kStructure, SemanticClass::kOpening};
  return classes;
}

std::optional<SemanticClass> semantic_class_from_string(const std::string& name) {
  for (auto c : all_semantic_classes()) {
    if (to_string(c) == name) return c;
  }
  return std::nullopt;
}

Scene::Scene() {
  mesh_.add_property(semantic_, "granary_class");
  mesh_.add_property(instance_, "granary_instance");
  mesh_.add_property(plane_id_, "granary_plane");
  mesh_.property(semantic_).set_persistent(true);
  mesh_.property(instance_).set_persistent(true);
  mesh_.property(plane_id_).set_persistent(true);
}

int Scene::add_plane(const Plane& plane) {
  if (planes_.size() >= static_cast<std::size_t>(kMaxPlanes)) {
    throw std::length_error("Scene::add_plane: more than " + std::to_string(kMaxPlanes) + " planes");
  }
  planes_.push_back(plane);
  return static_cast<int>(planes_.size()) - 1;
}

void Scene::add_polygon(const std::vector<Eigen::Vector3d>& vertices, const FaceTruth& truth) {
  if (vertices.size() < 3) throw std::invalid_argument("Scene::add_polygon: fewer than 3 vertices");
  if (truth.plane_id != kNoPlane && (truth.plane_id < 0 || truth.plane_id >= static_cast<int>(planes_.size()))) {
    throw std::invalid_argument("Scene::add_polygon: unknown plane id");
  }
  std::vector<Mesh::VertexHandle> handles;
  handles.reserve(vertices.size());
  for (const auto& v : vertices) handles.push_back(mesh_.add_vertex(Mesh::Point(v.x(), v.y(), v.z())));
  for (std::size_t i = 1; i + 1 < handles.size(); ++i) {
    const auto face = mesh_.add_face(handles[0], handles[i], handles[i + 1]);
    if (!face.is_valid()) throw std::runtime_error("Scene::add_polygon: OpenMesh rejected a face");
    mesh_.property(semantic_, face) = static_cast<int>(truth.semantic);
    mesh_.property(instance_, face) = truth.instance;
    mesh_.property(plane_id_, face) = truth.plane_id;
  }
}

FaceTruth Scene::truth(int face_index) const {
  const auto face = mesh_.face_handle(static_cast<unsigned>(face_index));
  FaceTruth t;
  t.semantic = static_cast<SemanticClass>(mesh_.property(semantic_, face));
  t.instance = mesh_.property(instance_, face);
  t.plane_id = mesh_.property(plane_id_, face);
  return t;
}

Eigen::AlignedBox3d Scene::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh_.vertices()) {
    const auto& p = mesh_.point(v);
    box.extend(Eigen::Vector3d(p[0], p[1], p[2]));
  }
  return box;
}

std::uint64_t Scene::content_hash() const {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto feed = [&h](const void* data, std::size_t n) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
  };
  for (const auto& v : mesh_.vertices()) feed(mesh_.point(v).data(), 3 * sizeof(double));
  for (const auto& f : mesh_.faces()) {
    for (const auto& v : mesh_.fv_range(f)) {
      const int i = v.idx();
      feed(&i, sizeof i);
    }
    const FaceTruth t = truth(f.idx());
    const int fields[3] = {static_cast<int>(t.semantic), t.instance, t.plane_id};
    feed(fields, sizeof fields);
  }
  for (const auto& p : planes_) {
    feed(p.normal.data(), 3 * sizeof(double));
    feed(&p.offset, sizeof p.offset);
  }
  return h;
}

}  // namespace granary::scenes
