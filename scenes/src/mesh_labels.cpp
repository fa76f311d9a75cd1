#include "mesh_labels.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "granary/core/atomic_file.hpp"
#include "granary/scenes/mesh_file.hpp"

namespace granary::scenes {
namespace {

// "plane ID NX NY NZ D", after its first word.
std::pair<int, Plane> read_plane_line(std::istringstream& s, const std::string& where) {
  int id = 0;
  Plane plane;
  if (!(s >> id >> plane.normal.x() >> plane.normal.y() >> plane.normal.z() >> plane.offset) || id < 0 ||
      !plane.normal.allFinite() || std::abs(plane.normal.norm() - 1.0) > 1e-3) {
    throw SceneFileError(where, "expected 'plane ID NX NY NZ D' with a unit normal");
  }
  plane.normal.normalize();
  return {id, plane};
}

// A class by name or by number.
std::optional<SemanticClass> class_named(const std::string& word) {
  auto named = semantic_class_from_string(word);
  if (!named) {
    try {
      const int number = std::stoi(word);
      for (auto c : all_semantic_classes()) {
        if (static_cast<int>(c) == number) named = c;
      }
    } catch (const std::exception&) {
    }
  }
  return named;
}

// "CLASS [INSTANCE [PLANE_ID]]", after its first word (the class).
FaceTruth read_face_line(const std::string& first, std::istringstream& s, const std::string& where) {
  FaceTruth t;
  const auto named = class_named(first);
  if (!named) throw SceneFileError(where, "expected a class name or number, got '" + first + "'");
  t.semantic = *named;
  if (!(s >> t.instance)) t.instance = 0;
  if (!(s >> t.plane_id)) t.plane_id = kNoPlane;
  if (t.plane_id < kNoPlane) throw SceneFileError(where, "expected a plane id >= -1");
  std::string extra;
  if (s >> extra) throw SceneFileError(where, "expected 'CLASS [INSTANCE [PLANE_ID]]', got more");
  return t;
}

}  // namespace

FileLabels read_label_file(const std::string& path, std::size_t expected_faces) {
  std::ifstream in(path);
  if (!in) throw SceneFileError(path, "cannot open the label file");
  FileLabels labels;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream s(line);
    std::string first;
    if (!(s >> first)) continue;
    const std::string where = path + ":" + std::to_string(line_no);
    if (first == "plane") {
      const auto [id, plane] = read_plane_line(s, where);
      labels.planes[id] = plane;
    } else {
      labels.faces.push_back(read_face_line(first, s, where));
    }
  }
  if (labels.faces.size() != expected_faces) {
    throw SceneFileError(path, "expected one label line per mesh face (" + std::to_string(expected_faces) + "), got " +
                                   std::to_string(labels.faces.size()));
  }
  return labels;
}

void write_label_file(const Scene& scene, const std::string& path) {
  std::ostringstream out;
  out << "# granary face labels: one line per face, in the mesh's face order: CLASS INSTANCE PLANE_ID\n"
      << "# (PLANE_ID -1: not on a planar primitive). Planes: plane ID NX NY NZ D, the plane n.x + d = 0.\n";
  out.precision(17);
  for (std::size_t i = 0; i < scene.planes().size(); ++i) {
    const Plane& p = scene.planes()[i];
    out << "plane " << i << " " << p.normal.x() << " " << p.normal.y() << " " << p.normal.z() << " " << p.offset
        << "\n";
  }
  for (std::size_t f = 0; f < scene.num_faces(); ++f) {
    const FaceTruth t = scene.truth(static_cast<int>(f));
    out << to_string(t.semantic) << " " << t.instance << " " << t.plane_id << "\n";
  }
  core::write_file_atomically(path, out.str());
}

}  // namespace granary::scenes
