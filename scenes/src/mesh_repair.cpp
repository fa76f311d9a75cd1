#include "mesh_repair.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>

#include "mesh_points.hpp"

namespace granary::scenes {
namespace {

// Vertices at the same position (to 1 um) are one vertex: the key of a welded vertex.
using VertexKey = std::tuple<long long, long long, long long>;
VertexKey key_of(const Eigen::Vector3d& p) {
  return {std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6)};
}

// A triangle's vertex keys in order: equal for two triangles on the same three vertices.
std::array<VertexKey, 3> sorted_keys(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  std::array<VertexKey, 3> key = {key_of(a), key_of(b), key_of(c)};
  std::sort(key.begin(), key.end());
  return key;
}

bool non_finite_token(const std::string& token) {
  std::string t;
  for (char c : token) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!t.empty() && (t[0] == '-' || t[0] == '+')) t.erase(0, 1);
  return t.rfind("nan", 0) == 0 || t == "inf" || t == "infinity";
}

// A vertex count from a header; a word that is not one counts no vertex (OpenMesh, which reads
// the file next, refuses it with its reason).
long long count_of(const std::string& word) {
  long long n = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), n);
  return error == std::errc() && end == word.data() + word.size() ? n : 0;
}

// A coordinate no real mesh has, standing in for NaN in a repaired copy (it fits a float, so it
// survives readers that parse single precision; OpenMesh also copies vertices of faces it cannot
// connect, so the mark must travel with the coordinate, not the index).
constexpr const char* kNanStandIn = "3.0e38";

// Which lines of an ASCII mesh are vertex records: OBJ's "v" and STL's "vertex" lines, and the
// vertex block that follows an OFF or PLY header, counted from the header.
class VertexRecords {
 public:
  explicit VertexRecords(const std::string& ext) : ext_(ext), in_header_(ext == ".ply" || ext == ".off") {}

  // Fed every line's tokens in order.
  bool is_vertex(const std::vector<std::string>& tok) {
    if (ext_ == ".obj") return !tok.empty() && tok[0] == "v";
    if (ext_ == ".stl") return !tok.empty() && tok[0] == "vertex";
    if (in_header_) {
      read_header(tok);
      return false;
    }
    if (vertices_left_ > 0 && !tok.empty() && tok[0][0] != '#') {
      --vertices_left_;
      return true;
    }
    return false;
  }

 private:
  void read_header(const std::vector<std::string>& tok) {
    if (ext_ == ".ply") {
      if (tok.size() == 3 && tok[0] == "element" && tok[1] == "vertex") vertices_left_ = count_of(tok[2]);
      if (!tok.empty() && tok[0] == "end_header") in_header_ = false;
    } else if (!tok.empty() && tok[0][0] != '#') {
      if (counts_next_ || tok[0] != "OFF") {
        vertices_left_ = count_of(tok[0]);
        in_header_ = false;
      } else if (tok.size() > 1) {  // "OFF nv nf ne" on one line
        vertices_left_ = count_of(tok[1]);
        in_header_ = false;
      } else {
        counts_next_ = true;
      }
    }
  }

  std::string ext_;
  bool in_header_;
  bool counts_next_ = false;
  long long vertices_left_ = -1;  // OFF and PLY: vertex lines still to come (-1: not yet in them)
};

// A file is scanned unless it is binary (a NUL byte, outside an OBJ) or no longer than 1 MiB with
// no "nan" or "inf" in it.
bool may_need_repair(const std::string& text, const std::string& ext) {
  std::string low = text.substr(0, std::min<std::size_t>(text.size(), 1 << 20));
  std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return std::tolower(c); });
  if (text.find_first_of(std::string("\0", 1)) != std::string::npos && ext != ".obj") return false;  // binary
  return low.find("nan") != std::string::npos || low.find("inf") != std::string::npos || text.size() > low.size();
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

}  // namespace

bool is_stand_in(double x) { return std::abs(x) >= 1.0e38; }

RepairedText repair_non_finite_vertices(const std::string& path, const std::string& ext) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (!may_need_repair(text, ext)) return {};
  std::istringstream lines(text);
  std::ostringstream out;
  std::set<std::size_t> bad;
  VertexRecords records(ext);
  std::string line;
  std::size_t vertex = 0;
  while (std::getline(lines, line)) {
    std::istringstream tokens(line);
    std::vector<std::string> tok;
    for (std::string t; tokens >> t;) tok.push_back(t);
    bool repaired = false;
    if (records.is_vertex(tok)) {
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

void drop_degenerate_and_duplicate(std::vector<Triangle>& triangles, MeshDiagnostics& d) {
  std::vector<Triangle> kept;
  std::set<std::array<VertexKey, 3>> seen;
  for (const Triangle& t : triangles) {
    const Eigen::Vector3d n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
    const double longest = std::max({(t.v[1] - t.v[0]).norm(), (t.v[2] - t.v[1]).norm(), (t.v[0] - t.v[2]).norm()});
    if (!(n.norm() > 1e-9 * std::max(1.0, longest * longest)) || n.norm() < 1e-12) {
      ++d.degenerate_faces;
      continue;
    }
    if (!seen.insert(sorted_keys(t.v[0], t.v[1], t.v[2])).second) {
      ++d.duplicate_faces;
      continue;
    }
    kept.push_back(t);
  }
  triangles = std::move(kept);
}

void keep_planar_plane_ids(std::vector<Triangle>& triangles, const std::map<int, Plane>& file_planes, Scene& scene,
                           MeshDiagnostics& d) {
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
      plane = file_planes.at(id);
      for (const auto& p : pts) worst = std::max(worst, std::abs(plane.signed_distance(p)));
    } else {
      std::tie(plane, worst) = fit_plane(pts, plane_normals[id]);
    }
    if (worst < 1e-3) {
      new_id[id] = scene.add_plane(plane);
    } else {
      ++d.dropped_planes;
    }
  }
  for (auto& t : triangles) {
    if (t.truth.plane_id != kNoPlane) {
      const auto it = new_id.find(t.truth.plane_id);
      t.truth.plane_id = it == new_id.end() ? kNoPlane : it->second;
    }
  }
}

std::vector<std::string> repair_warnings(const std::string& path, const MeshDiagnostics& d) {
  std::vector<std::string> warnings;
  auto warn = [&](std::size_t n, const std::string& what) {
    if (n > 0) warnings.push_back(path + ": " + std::to_string(n) + " " + what);
  };
  warn(d.nan_vertices, "vertices with NaN or infinite coordinates (their faces removed)");
  warn(d.degenerate_faces, "degenerate faces removed");
  warn(d.duplicate_faces, "duplicate faces removed");
  warn(d.dropped_planes, "plane ids removed: their faces do not lie on one plane within 1 mm");
  return warnings;
}

Mesh welded(const Scene& scene, std::vector<int>* source_face) {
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

MeshDiagnostics check_scene(const Scene& scene) {
  MeshDiagnostics d;
  const Mesh mesh = welded(scene);
  d.vertices = mesh.n_vertices();
  d.faces = d.triangles = scene.num_faces();
  for (const auto& e : mesh.edges()) d.open_edges += mesh.is_boundary(e) ? 1 : 0;
  std::set<std::array<VertexKey, 3>> seen;
  for (const auto& f : scene.mesh().faces()) {
    const std::vector<Eigen::Vector3d> v = face_points(scene.mesh(), f);
    if (!(v[0].allFinite() && v[1].allFinite() && v[2].allFinite())) ++d.nan_faces;
    if ((v[1] - v[0]).cross(v[2] - v[0]).norm() < 1e-12) ++d.degenerate_faces;
    if (!seen.insert(sorted_keys(v[0], v[1], v[2])).second) ++d.duplicate_faces;
  }
  d.label_source = "generated";
  return d;
}

}  // namespace granary::scenes
