#include "granary/scenes/scene_spec.hpp"

#include <filesystem>

namespace granary::scenes {

std::string SceneSpec::describe() const {
  if (kind == Kind::kMeshFile) return "mesh " + mesh.path;
  if (!preset.empty()) return "preset " + preset;
  return kind == Kind::kSilo ? "silo" : "warehouse";
}

Scene build_scene(const SceneSpec& spec, std::vector<std::string>* warnings) {
  switch (spec.kind) {
    case SceneSpec::Kind::kWarehouse:
      return make_warehouse(spec.warehouse);
    case SceneSpec::Kind::kSilo:
      return make_silo(spec.silo);
    case SceneSpec::Kind::kMeshFile:
      break;
  }
  LoadedMesh loaded = load_mesh_file(spec.mesh);
  if (warnings) warnings->insert(warnings->end(), loaded.warnings.begin(), loaded.warnings.end());
  return std::move(loaded.scene);
}

}  // namespace granary::scenes
