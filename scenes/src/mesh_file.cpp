#include "granary/scenes/mesh_file.hpp"

#include "mesh_points.hpp"

namespace granary::scenes {

SceneFileError::SceneFileError(const std::string& file, const std::string& message)
    : std::runtime_error(file + ": " + message) {}

std::array<std::uint8_t, 3> class_colour(SemanticClass semantic) {
  switch (semantic) {
    case SemanticClass::kGrain:
      return {222, 184, 92};
    case SemanticClass::kWall:
      return {150, 160, 175};
    case SemanticClass::kRoof:
      return {110, 125, 150};
    case SemanticClass::kColumn:
      return {200, 80, 60};
    case SemanticClass::kEquipment:
      return {60, 150, 210};
    case SemanticClass::kStructure:
      return {230, 130, 40};
    case SemanticClass::kOpening:
      return {90, 190, 90};
    case SemanticClass::kUnknown:
      break;
  }
  return {200, 200, 200};
}

std::map<SemanticClass, double> area_per_class(const Scene& scene) {
  std::map<SemanticClass, double> area;
  const Mesh& mesh = scene.mesh();
  for (const auto& f : mesh.faces()) {
    const std::vector<Eigen::Vector3d> v = face_points(mesh, f);
    area[scene.truth(f.idx()).semantic] += 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
  }
  return area;
}

}  // namespace granary::scenes
