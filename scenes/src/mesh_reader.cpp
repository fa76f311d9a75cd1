// OpenMesh's IO header must precede the mesh kernel headers (its readers register per mesh type).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include "granary/scenes/mesh_file.hpp"

#include "granary/core/cloud_file.hpp"
#include "granary/core/cloud_header_check.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/file_name.hpp"
#include "mesh_importer.hpp"
#include "mesh_labels.hpp"
#include "mesh_points.hpp"
#include "mesh_repair.hpp"
#include "mesh_text_check.hpp"
#include "off_header_check.hpp"

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

namespace granary::scenes {
namespace {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;
namespace fs = std::filesystem;

// The mesh file's extension, once the file and the options are known to be usable.
std::string checked_extension(const MeshFileOptions& options) {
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
  if (ext == ".ply") {  // OpenMesh loops for ever on a header without end_header, and trusts counts
    try {
      core::check_ply_header(path);
    } catch (const core::ConfigError& e) {
      const std::string where = e.line > 0 ? "line " + std::to_string(e.line) + ": " : "";
      throw SceneFileError(path, where + (e.field.empty() ? "" : e.field + ": ") + e.message);
    }
  }
  if (ext == ".off") check_off_header(path);  // OpenMesh reserves what the counts declare
  check_mesh_text(path, ext);
  return ext;
}

// Reads `path` into `poly`, from a temporary copy holding `repaired_text` when that is not empty.
// Returns what OpenMesh found in the file (face colours or not).
OpenMesh::IO::Options read_poly_mesh(const std::string& path, const std::string& ext, const std::string& repaired_text,
                                     PolyMesh& poly) {
  std::string read_path = path;
  if (!repaired_text.empty()) {
    static std::atomic<int> counter{0};  // meshes may be loaded from several threads
    read_path = (fs::temp_directory_path() /
                 ("granary_repaired_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ext))
                    .string();
    std::ofstream(read_path, std::ios::binary) << repaired_text;
  }
  poly.request_face_colors();
  OpenMesh::IO::Options io = OpenMesh::IO::Options::FaceColor;
  if (ext == ".ply") io += OpenMesh::IO::Options::Custom;
  // OpenMesh reports its reasons on its own log stream; granary says which file failed.
  omerr().disable();
  omlog().disable();
  const bool ok = read_mesh_guarded(poly, read_path, io);
  if (read_path != path) fs::remove(read_path);
  omerr().enable();
  omlog().enable();
  if (!ok) throw SceneFileError(path, "cannot read the mesh (malformed " + ext.substr(1) + " file?)");
  if (poly.n_faces() == 0) throw SceneFileError(path, "the mesh has no faces");
  return io;
}

std::optional<SemanticClass> class_of_colour(const OpenMesh::Vec3uc& c) {
  for (auto s : all_semantic_classes()) {
    const auto k = class_colour(s);
    if (c[0] == k[0] && c[1] == k[1] && c[2] == k[2]) return s;
  }
  return std::nullopt;
}

// granary's own PLY face properties, as write_scene_mesh writes them.
std::vector<FaceTruth> labels_of_face_properties(const PolyMesh& poly, OpenMesh::FPropHandleT<int> cls) {
  std::vector<FaceTruth> labels(poly.n_faces());
  OpenMesh::FPropHandleT<int> inst, pid;
  const bool has_inst = poly.get_property_handle(inst, kInstanceProperty);
  const bool has_pid = poly.get_property_handle(pid, kPlaneProperty);
  for (const auto& f : poly.faces()) {
    FaceTruth& t = labels[f.idx()];
    const int c = poly.property(cls, f);
    for (auto s : all_semantic_classes()) {
      if (static_cast<int>(s) == c) t.semantic = s;
    }
    if (has_inst) t.instance = poly.property(inst, f);
    if (has_pid) t.plane_id = std::max(kNoPlane, poly.property(pid, f));
  }
  return labels;
}

// Labels, by priority: a label file, granary's PLY face properties, class face colours; the
// source goes to d.label_source.
FileLabels face_labels(const PolyMesh& poly, const OpenMesh::IO::Options& io, const std::string& labels_path,
                       MeshDiagnostics& d) {
  FileLabels labels;
  labels.faces.resize(poly.n_faces());
  d.label_source = "none";
  OpenMesh::FPropHandleT<int> cls;
  if (!labels_path.empty()) {
    labels = read_label_file(labels_path, poly.n_faces());
    d.label_source = "label file";
  } else if (poly.get_property_handle(cls, kClassProperty)) {
    labels.faces = labels_of_face_properties(poly, cls);
    d.label_source = "face properties";
  } else if (io.face_has_color()) {
    bool any = false;
    for (const auto& f : poly.faces()) {
      if (const auto c = class_of_colour(poly.color(f))) {
        labels.faces[f.idx()].semantic = *c;
        any = true;
      }
    }
    if (any) d.label_source = "face colours";
  }
  return labels;
}

// Every vertex in metres with z up; NaN for each coordinate of a vertex the file has no finite
// position for.
std::vector<Eigen::Vector3d> vertex_points(const PolyMesh& poly, const MeshFileOptions& options) {
  std::vector<Eigen::Vector3d> points(poly.n_vertices());
  for (const auto& v : poly.vertices()) {
    Eigen::Vector3d p = point_of(poly, v);
    if (is_stand_in(p.x()) || is_stand_in(p.y()) || is_stand_in(p.z())) p.setConstant(std::nan(""));
    p *= options.unit_scale_m;
    if (options.up_axis == UpAxis::kY) p = Eigen::Vector3d(p.x(), -p.z(), p.y());
    if (p.allFinite() && p.cwiseAbs().maxCoeff() > core::kMaxCoordinateM) {
      throw SceneFileError(options.path, "vertex " + std::to_string(v.idx()) + ": expected coordinates within " +
                                             std::to_string(static_cast<long long>(core::kMaxCoordinateM)) + " m");
    }
    points[v.idx()] = p;
  }
  return points;
}

// Every face as a fan of triangles with the face's labels; faces on a NaN vertex, or of fewer than
// three vertices, are dropped and counted in d.nan_faces.
std::vector<Triangle> fan_triangles(const PolyMesh& poly, const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<FaceTruth>& labels, MeshDiagnostics& d) {
  std::vector<Triangle> triangles;
  for (const auto& f : poly.faces()) {
    std::vector<int> ids;
    bool ok = true;
    for (auto v : poly.fv_range(f)) {
      ids.push_back(v.idx());
      ok = ok && points[v.idx()].allFinite();
    }
    if (!ok || ids.size() < 3) {
      ++d.nan_faces;
      continue;
    }
    for (std::size_t i = 1; i + 1 < ids.size(); ++i) {
      triangles.push_back({{points[ids[0]], points[ids[i]], points[ids[i + 1]]}, labels[f.idx()]});
    }
  }
  return triangles;
}

}  // namespace

LoadedMesh load_mesh_file(const MeshFileOptions& options) {
  const std::string& path = options.path;
  const std::string ext = checked_extension(options);
  const RepairedText repaired = repair_non_finite_vertices(path, ext);
  PolyMesh poly;
  const OpenMesh::IO::Options io = read_poly_mesh(path, ext, repaired.text, poly);

  LoadedMesh out;
  MeshDiagnostics& d = out.diagnostics;
  d.vertices = poly.n_vertices();
  d.faces = poly.n_faces();
  for (const auto& e : poly.edges()) d.open_edges += poly.is_boundary(e) ? 1 : 0;
  const FileLabels labels = face_labels(poly, io, options.labels_path, d);
  const std::vector<Eigen::Vector3d> points = vertex_points(poly, options);
  for (const auto& p : points) d.nan_vertices += p.allFinite() ? 0 : 1;
  // OpenMesh copies the vertices of faces it cannot connect: count the file's own records.
  if (!repaired.vertices.empty()) d.nan_vertices = repaired.vertices.size();

  std::vector<Triangle> triangles = fan_triangles(poly, points, labels.faces, d);
  drop_degenerate_and_duplicate(triangles, d);
  if (triangles.empty()) {
    throw SceneFileError(path, "no usable faces (" + std::to_string(d.nan_faces) + " on NaN vertices, " +
                                   std::to_string(d.degenerate_faces) + " degenerate)");
  }
  keep_planar_plane_ids(triangles, labels.planes, out.scene, d);
  for (const auto& t : triangles) out.scene.add_polygon({t.v[0], t.v[1], t.v[2]}, t.truth);
  d.triangles = triangles.size();
  out.warnings = repair_warnings(path, d);
  return out;
}

}  // namespace granary::scenes
