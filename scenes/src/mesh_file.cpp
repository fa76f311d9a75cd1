// OpenMesh's IO header must precede the mesh kernel headers (its readers register per mesh type).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include "granary/scenes/mesh_file.hpp"

#include "granary/core/file_name.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>
#include <unistd.h>

namespace granary::scenes {
namespace {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;
namespace fs = std::filesystem;

struct Triangle {
  std::array<Eigen::Vector3d, 3> v;
  FaceTruth truth;
};

// Vertices at the same position (to 1 um) are one vertex: the key of a welded vertex.
using VertexKey = std::tuple<long long, long long, long long>;
VertexKey key_of(const Eigen::Vector3d& p) {
  return {std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6)};
}

struct FileLabels {
  std::vector<FaceTruth> faces;
  std::map<int, Plane> planes;
};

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
      int id = 0;
      Plane plane;
      if (!(s >> id >> plane.normal.x() >> plane.normal.y() >> plane.normal.z() >> plane.offset) || id < 0 ||
          !plane.normal.allFinite() || std::abs(plane.normal.norm() - 1.0) > 1e-3) {
        throw SceneFileError(where, "expected 'plane ID NX NY NZ D' with a unit normal");
      }
      plane.normal.normalize();
      labels.planes[id] = plane;
      continue;
    }
    FaceTruth t;
    auto named = semantic_class_from_string(first);
    if (!named) {
      try {
        const int number = std::stoi(first);
        for (auto c : all_semantic_classes()) {
          if (static_cast<int>(c) == number) named = c;
        }
      } catch (const std::exception&) {
      }
    }
    if (!named) throw SceneFileError(where, "expected a class name or number, got '" + first + "'");
    t.semantic = *named;
    if (!(s >> t.instance)) t.instance = 0;
    if (!(s >> t.plane_id)) t.plane_id = kNoPlane;
    if (t.plane_id < kNoPlane) throw SceneFileError(where, "expected a plane id >= -1");
    std::string extra;
    if (s >> extra) throw SceneFileError(where, "expected 'CLASS [INSTANCE [PLANE_ID]]', got more");
    labels.faces.push_back(t);
  }
  if (labels.faces.size() != expected_faces) {
    throw SceneFileError(path, "expected one label line per mesh face (" + std::to_string(expected_faces) +
                                   "), got " + std::to_string(labels.faces.size()));
  }
  return labels;
}

std::optional<SemanticClass> class_of_colour(const OpenMesh::Vec3uc& c) {
  for (auto s : all_semantic_classes()) {
    const auto k = class_colour(s);
    if (c[0] == k[0] && c[1] == k[1] && c[2] == k[2]) return s;
  }
  return std::nullopt;
}

// The best plane through points, oriented along `normal_hint`; and its worst distance.
std::pair<Plane, double> fit_plane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& normal_hint) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  Plane plane;
  plane.normal = solver.eigenvectors().col(0);
  if (plane.normal.dot(normal_hint) < 0) plane.normal = -plane.normal;
  plane.offset = -plane.normal.dot(mean);
  double worst = 0.0;
  for (const auto& p : points) worst = std::max(worst, std::abs(plane.signed_distance(p)));
  return {plane, worst};
}

bool non_finite_token(const std::string& token) {
  std::string t;
  for (char c : token) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!t.empty() && (t[0] == '-' || t[0] == '+')) t.erase(0, 1);
  return t.rfind("nan", 0) == 0 || t == "inf" || t == "infinity";
}

// A coordinate no real mesh has, standing in for NaN in a repaired copy (it fits a float, so it
// survives readers that parse single precision; OpenMesh also copies vertices of faces it cannot
// connect, so the mark must travel with the coordinate, not the index).
constexpr const char* kNanStandIn = "3.0e38";
bool is_stand_in(double x) { return std::abs(x) >= 1.0e38; }

// OpenMesh's ASCII readers stop at a "nan" coordinate and return an empty mesh. To repair rather
// than reject, the vertex records holding one are found here and their tokens replaced by a
// stand-in in a copy that OpenMesh reads. Returns the repaired text (empty when nothing needed
// repair) and the vertex indices.
std::pair<std::string, std::set<std::size_t>> non_finite_vertices(const std::string& path, const std::string& ext) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::string low = text.substr(0, std::min<std::size_t>(text.size(), 1 << 20));
  std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return std::tolower(c); });
  if (text.find_first_of(std::string("\0", 1)) != std::string::npos && ext != ".obj") return {};  // binary
  if (low.find("nan") == std::string::npos && low.find("inf") == std::string::npos &&
      text.size() <= low.size()) {
    return {};
  }
  std::istringstream lines(text);
  std::ostringstream out;
  std::set<std::size_t> bad;
  std::string line;
  std::size_t vertex = 0;
  long long vertices_left = -1;  // OFF and PLY: vertex lines still to come (-1: not yet in them)
  bool in_header = ext == ".ply" || ext == ".off";
  bool counts_next = false;
  while (std::getline(lines, line)) {
    std::istringstream tokens(line);
    std::vector<std::string> tok;
    for (std::string t; tokens >> t;) tok.push_back(t);
    bool is_vertex = false;
    if (ext == ".obj") {
      is_vertex = !tok.empty() && tok[0] == "v";
    } else if (ext == ".stl") {
      is_vertex = !tok.empty() && tok[0] == "vertex";
    } else if (in_header) {
      if (ext == ".ply") {
        if (tok.size() == 3 && tok[0] == "element" && tok[1] == "vertex") vertices_left = std::stoll(tok[2]);
        if (!tok.empty() && tok[0] == "end_header") in_header = false;
      } else if (!tok.empty() && tok[0][0] != '#') {
        if (counts_next || tok[0] != "OFF") {
          vertices_left = std::stoll(tok[0]);
          in_header = false;
        } else if (tok.size() > 1) {  // "OFF nv nf ne" on one line
          vertices_left = std::stoll(tok[1]);
          in_header = false;
        } else {
          counts_next = true;
        }
      }
    } else if (vertices_left > 0 && !tok.empty() && tok[0][0] != '#') {
      is_vertex = true;
      --vertices_left;
    }
    bool repaired = false;
    if (is_vertex) {
      for (auto& t : tok) {
        if (non_finite_token(t)) {
          t = kNanStandIn;
          repaired = true;
        }
      }
      if (repaired) bad.insert(vertex);
      ++vertex;
    }
    if (repaired) {
      for (const auto& t : tok) out << t << ' ';
      out << '\n';
    } else {
      out << line << '\n';
    }
  }
  if (bad.empty()) return {};
  if (ext == ".stl") {
    throw SceneFileError(path, std::to_string(bad.size()) +
                                   " vertices with NaN or infinite coordinates; an STL's facets cannot be repaired "
                                   "vertex by vertex: fix or re-export the file");
  }
  return {out.str(), bad};
}

template <class M>
Eigen::Vector3d point_of(const M& mesh, typename M::VertexHandle v) {
  const auto& p = mesh.point(v);
  return {p[0], p[1], p[2]};
}

}  // namespace

SceneFileError::SceneFileError(const std::string& file, const std::string& message)
    : std::runtime_error(file + ": " + message) {}

std::array<std::uint8_t, 3> class_colour(SemanticClass semantic) {
  switch (semantic) {
    case SemanticClass::kGrain: return {222, 184, 92};
    case SemanticClass::kWall: return {150, 160, 175};
    case SemanticClass::kRoof: return {110, 125, 150};
    case SemanticClass::kColumn: return {200, 80, 60};
    case SemanticClass::kEquipment: return {60, 150, 210};
    case SemanticClass::kStructure: return {230, 130, 40};
    case SemanticClass::kOpening: return {90, 190, 90};
    case SemanticClass::kUnknown: break;
  }
  return {200, 200, 200};
}

std::map<SemanticClass, double> area_per_class(const Scene& scene) {
  std::map<SemanticClass, double> area;
  const Mesh& mesh = scene.mesh();
  for (const auto& f : mesh.faces()) {
    std::vector<Eigen::Vector3d> v;
    for (auto vh : mesh.fv_range(f)) v.push_back(point_of(mesh, vh));
    area[scene.truth(f.idx()).semantic] += 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
  }
  return area;
}

LoadedMesh load_mesh_file(const MeshFileOptions& options) {
  const std::string& path = options.path;
  const std::string ext = core::lower_extension(path);
  if (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".off") {
    throw SceneFileError(path, "expected a mesh file ending in .obj, .ply, .stl or .off");
  }
  if (!fs::is_regular_file(path)) throw SceneFileError(path, "cannot open the mesh file");
  if (fs::file_size(path) == 0) throw SceneFileError(path, "the mesh file is empty");
  if (!(options.unit_scale_m > 0.0) || !std::isfinite(options.unit_scale_m)) {
    throw SceneFileError(path, "expected a positive unit scale");
  }

  const auto [repaired_text, repaired_vertices] = non_finite_vertices(path, ext);
  std::string read_path = path;
  if (!repaired_text.empty()) {
    static std::atomic<int> counter{0};  // meshes may be loaded from several threads
    read_path = (fs::temp_directory_path() / ("granary_repaired_" + std::to_string(::getpid()) + "_" +
                                              std::to_string(counter++) + ext))
                    .string();
    std::ofstream(read_path, std::ios::binary) << repaired_text;
  }
  PolyMesh poly;
  poly.request_face_colors();
  OpenMesh::IO::Options io = OpenMesh::IO::Options::FaceColor;
  if (ext == ".ply") io += OpenMesh::IO::Options::Custom;
  {
    // OpenMesh reports its reasons on its own log stream; granary says which file failed.
    omerr().disable();
    omlog().disable();
    const bool ok = OpenMesh::IO::read_mesh(poly, read_path, io);
    if (read_path != path) fs::remove(read_path);
    omerr().enable();
    omlog().enable();
    if (!ok) throw SceneFileError(path, "cannot read the mesh (malformed " + ext.substr(1) + " file?)");
  }
  if (poly.n_faces() == 0) throw SceneFileError(path, "the mesh has no faces");

  LoadedMesh out;
  MeshDiagnostics& d = out.diagnostics;
  d.vertices = poly.n_vertices();
  d.faces = poly.n_faces();
  for (const auto& e : poly.edges()) d.open_edges += poly.is_boundary(e) ? 1 : 0;

  // Labels, by priority: a label file, granary's PLY face properties, class face colours.
  std::vector<FaceTruth> labels(poly.n_faces());
  std::map<int, Plane> file_planes;
  d.label_source = "none";
  OpenMesh::FPropHandleT<int> cls, inst, pid;
  if (!options.labels_path.empty()) {
    FileLabels fl = read_label_file(options.labels_path, poly.n_faces());
    labels = std::move(fl.faces);
    file_planes = std::move(fl.planes);
    d.label_source = "label file";
  } else if (poly.get_property_handle(cls, "granary_class")) {
    const bool has_inst = poly.get_property_handle(inst, "granary_instance");
    const bool has_pid = poly.get_property_handle(pid, "granary_plane");
    for (const auto& f : poly.faces()) {
      FaceTruth& t = labels[f.idx()];
      const int c = poly.property(cls, f);
      for (auto s : all_semantic_classes()) {
        if (static_cast<int>(s) == c) t.semantic = s;
      }
      if (has_inst) t.instance = poly.property(inst, f);
      if (has_pid) t.plane_id = std::max(kNoPlane, poly.property(pid, f));
    }
    d.label_source = "face properties";
  } else if (io.face_has_color()) {
    bool any = false;
    for (const auto& f : poly.faces()) {
      if (const auto c = class_of_colour(poly.color(f))) {
        labels[f.idx()].semantic = *c;
        any = true;
      }
    }
    if (any) d.label_source = "face colours";
  }

  // Units, up axis and finiteness of every vertex.
  std::vector<Eigen::Vector3d> points(poly.n_vertices());
  std::vector<bool> finite(poly.n_vertices());
  for (const auto& v : poly.vertices()) {
    Eigen::Vector3d p = point_of(poly, v);
    if (is_stand_in(p.x()) || is_stand_in(p.y()) || is_stand_in(p.z())) p.setConstant(std::nan(""));
    p *= options.unit_scale_m;
    if (options.up_axis == UpAxis::kY) p = Eigen::Vector3d(p.x(), -p.z(), p.y());
    points[v.idx()] = p;
    finite[v.idx()] = p.allFinite();
    d.nan_vertices += finite[v.idx()] ? 0 : 1;
  }

  // OpenMesh copies the vertices of faces it cannot connect: count the file's own records.
  if (!repaired_vertices.empty()) d.nan_vertices = repaired_vertices.size();

  // Fan-triangulate every face; drop those on NaN vertices, degenerate and repeated triangles.
  std::vector<Triangle> triangles;
  std::set<std::array<VertexKey, 3>> seen;
  for (const auto& f : poly.faces()) {
    std::vector<int> ids;
    bool ok = true;
    for (auto v : poly.fv_range(f)) {
      ids.push_back(v.idx());
      ok = ok && finite[v.idx()];
    }
    if (!ok || ids.size() < 3) {
      ++d.nan_faces;
      continue;
    }
    for (std::size_t i = 1; i + 1 < ids.size(); ++i) {
      Triangle t{{points[ids[0]], points[ids[i]], points[ids[i + 1]]}, labels[f.idx()]};
      const Eigen::Vector3d n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
      const double longest = std::max({(t.v[1] - t.v[0]).norm(), (t.v[2] - t.v[1]).norm(), (t.v[0] - t.v[2]).norm()});
      if (!(n.norm() > 1e-9 * std::max(1.0, longest * longest)) || n.norm() < 1e-12) {
        ++d.degenerate_faces;
        continue;
      }
      std::array<VertexKey, 3> key = {key_of(t.v[0]), key_of(t.v[1]), key_of(t.v[2])};
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second) {
        ++d.duplicate_faces;
        continue;
      }
      triangles.push_back(t);
    }
  }
  if (triangles.empty()) {
    throw SceneFileError(path, "no usable faces (" + std::to_string(d.nan_faces) + " on NaN vertices, " +
                                   std::to_string(d.degenerate_faces) + " degenerate)");
  }

  // Plane ids: the file's plane, or one fitted to the faces; kept only where every face lies on it.
  std::map<int, std::vector<Eigen::Vector3d>> plane_points;
  std::map<int, Eigen::Vector3d> plane_normals;
  for (const auto& t : triangles) {
    if (t.truth.plane_id == kNoPlane) continue;
    for (const auto& v : t.v) plane_points[t.truth.plane_id].push_back(v);
    auto [it, inserted] = plane_normals.emplace(t.truth.plane_id, Eigen::Vector3d::Zero());
    it->second += (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
  }
  std::map<int, int> new_id;
  for (const auto& [id, pts] : plane_points) {
    Plane plane;
    double worst = 0.0;
    if (file_planes.count(id)) {
      plane = file_planes[id];
      for (const auto& p : pts) worst = std::max(worst, std::abs(plane.signed_distance(p)));
    } else {
      std::tie(plane, worst) = fit_plane(pts, plane_normals[id]);
    }
    if (worst < 1e-3) {
      new_id[id] = out.scene.add_plane(plane);
    } else {
      ++d.dropped_planes;
    }
  }
  for (auto& t : triangles) {
    if (t.truth.plane_id != kNoPlane) {
      const auto it = new_id.find(t.truth.plane_id);
      t.truth.plane_id = it == new_id.end() ? kNoPlane : it->second;
    }
    out.scene.add_polygon({t.v[0], t.v[1], t.v[2]}, t.truth);
  }
  d.triangles = triangles.size();

  auto warn = [&](std::size_t n, const std::string& what) {
    if (n > 0) out.warnings.push_back(path + ": " + std::to_string(n) + " " + what);
  };
  warn(d.nan_vertices, "vertices with NaN or infinite coordinates (their faces removed)");
  warn(d.degenerate_faces, "degenerate faces removed");
  warn(d.duplicate_faces, "duplicate faces removed");
  warn(d.dropped_planes, "plane ids removed: their faces do not lie on one plane within 1 mm");
  return out;
}

namespace {

// The scene's triangles with shared vertices, for writing and for counting open edges.
Mesh welded(const Scene& scene, std::vector<int>* source_face = nullptr) {
  const Mesh& soup = scene.mesh();
  Mesh out;
  std::map<VertexKey, Mesh::VertexHandle> index;
  for (const auto& f : soup.faces()) {
    std::array<Mesh::VertexHandle, 3> h;
    int k = 0;
    for (auto v : soup.fv_range(f)) {
      const Eigen::Vector3d p = point_of(soup, v);
      auto [it, inserted] = index.emplace(key_of(p), Mesh::VertexHandle());
      if (inserted) it->second = out.add_vertex(Mesh::Point(p.x(), p.y(), p.z()));
      h[k++] = it->second;
    }
    if (h[0] == h[1] || h[1] == h[2] || h[0] == h[2]) continue;
    omerr().disable();
    auto face = out.add_face(h[0], h[1], h[2]);
    omerr().enable();
    if (!face.is_valid()) {  // non-manifold here: keep the triangle with vertices of its own
      std::array<Mesh::VertexHandle, 3> own;
      for (int i = 0; i < 3; ++i) own[i] = out.add_vertex(out.point(h[i]));
      face = out.add_face(own[0], own[1], own[2]);
    }
    if (source_face) source_face->push_back(f.idx());
  }
  return out;
}

}  // namespace

MeshDiagnostics check_scene(const Scene& scene) {
  MeshDiagnostics d;
  const Mesh mesh = welded(scene);
  d.vertices = mesh.n_vertices();
  d.faces = d.triangles = scene.num_faces();
  for (const auto& e : mesh.edges()) d.open_edges += mesh.is_boundary(e) ? 1 : 0;
  std::set<std::array<VertexKey, 3>> seen;
  for (const auto& f : scene.mesh().faces()) {
    std::vector<Eigen::Vector3d> v;
    for (auto vh : scene.mesh().fv_range(f)) v.push_back(point_of(scene.mesh(), vh));
    if (!(v[0].allFinite() && v[1].allFinite() && v[2].allFinite())) ++d.nan_faces;
    if ((v[1] - v[0]).cross(v[2] - v[0]).norm() < 1e-12) ++d.degenerate_faces;
    std::array<VertexKey, 3> key = {key_of(v[0]), key_of(v[1]), key_of(v[2])};
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) ++d.duplicate_faces;
  }
  d.label_source = "generated";
  return d;
}

void write_label_file(const Scene& scene, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the label file");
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
  if (!out) throw std::runtime_error(path + ": cannot write the label file");
}

std::vector<std::string> write_scene_mesh(const Scene& scene, const std::string& path) {
  const std::string ext = core::lower_extension(path);
  if (ext != ".obj" && ext != ".ply") throw SceneFileError(path, "expected an output file ending in .obj or .ply");
  std::vector<int> source_face;
  Mesh mesh = welded(scene, &source_face);
  mesh.request_face_colors();
  OpenMesh::FPropHandleT<int> cls, inst, pid;
  mesh.add_property(cls, "granary_class");
  mesh.add_property(inst, "granary_instance");
  mesh.add_property(pid, "granary_plane");
  for (auto h : {cls, inst, pid}) mesh.property(h).set_persistent(true);
  for (const auto& f : mesh.faces()) {
    const FaceTruth t = scene.truth(source_face[f.idx()]);
    const auto c = class_colour(t.semantic);
    mesh.set_color(f, Mesh::Color(c[0], c[1], c[2]));
    mesh.property(cls, f) = static_cast<int>(t.semantic);
    mesh.property(inst, f) = t.instance;
    mesh.property(pid, f) = t.plane_id;
  }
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
  if (!ok) throw std::runtime_error(path + ": cannot write the mesh");
  // The label file is in the written face order, so that it pairs with the mesh file.
  Scene ordered;
  for (const auto& p : scene.planes()) ordered.add_plane(p);
  for (const auto& f : mesh.faces()) {
    std::vector<Eigen::Vector3d> v;
    for (auto vh : mesh.fv_range(f)) v.push_back(point_of(mesh, vh));
    ordered.add_polygon(v, scene.truth(source_face[f.idx()]));
  }
  write_label_file(ordered, path + ".labels");
  std::vector<std::string> written = {path, path + ".labels"};
  if (ext == ".obj" && fs::exists(fs::path(path).replace_extension(".mtl"))) {
    written.push_back(fs::path(path).replace_extension(".mtl").string());
  }
  return written;
}

}  // namespace granary::scenes
