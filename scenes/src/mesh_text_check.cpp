#include "mesh_text_check.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "granary/core/cloud_file.hpp"
#include "granary/scenes/mesh_file.hpp"

namespace granary::scenes {
namespace {

constexpr std::uint64_t kMaxFaceVertices = 1000;  // as for PLY's face lists (core/src/ply_body_check.cpp)

using Words = std::vector<std::string>;

Words words_of(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  Words w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

bool is_number(const std::string& w) {
  double v = 0.0;
  const auto [end, error] = std::from_chars(w.data(), w.data() + w.size(), v);
  return error == std::errc() && end == w.data() + w.size();
}

bool is_count(const std::string& w, std::uint64_t& v) {
  const auto [end, error] = std::from_chars(w.data(), w.data() + w.size(), v);
  return error == std::errc() && end == w.data() + w.size();
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw SceneFileError(path, (line > 0 ? "line " + std::to_string(line) + ": " : std::string()) + what);
}

// "x y z" and more: at least three numbers from word `first`.
void check_coordinates(const Words& w, std::size_t first, const std::string& path, int line,
                       const std::string& record) {
  if (w.size() < first + 3)
    fail(path, line, record + ": expected three coordinates, got " + std::to_string(w.size() - first));
  for (std::size_t i = first; i < w.size(); ++i) {
    if (!is_number(w[i])) fail(path, line, record + ": expected a number, got '" + w[i].substr(0, 40) + "'");
  }
}

void check_count_limit(std::uint64_t n, const std::string& path, int line, const std::string& what) {
  if (n > core::kMaxCloudPoints) {
    fail(path, line,
         what + ": expected at most " + std::to_string(core::kMaxCloudPoints) + ", got " + std::to_string(n));
  }
}

// An OBJ face vertex "i", "i/t", "i//n" or "i/t/n": i counts from 1, or back from the last
// vertex read when negative.
void check_obj_face(const Words& w, std::uint64_t vertices_before, std::uint64_t vertices, const std::string& path,
                    int line) {
  if (w.size() < 4) fail(path, line, "f: expected at least three vertices");
  for (std::size_t i = 1; i < w.size(); ++i) {
    const std::string index = w[i].substr(0, w[i].find('/'));
    long long v = 0;
    const auto [end, error] = std::from_chars(index.data(), index.data() + index.size(), v);
    if (error != std::errc() || end != index.data() + index.size() || v == 0) {
      fail(path, line, "f: expected vertex indices counting from 1, got '" + w[i].substr(0, 40) + "'");
    }
    const bool named =
        v > 0 ? static_cast<std::uint64_t>(v) <= vertices : static_cast<std::uint64_t>(-v) <= vertices_before;
    if (!named)
      fail(path, line,
           "f: names vertex " + std::to_string(v) + "; the file has " + std::to_string(vertices) + " vertices");
  }
}

void check_obj(const std::string& path) {
  std::uint64_t vertices = 0;
  {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
      const Words w = words_of(line);
      if (!w.empty() && w[0] == "v") ++vertices;
    }
  }
  check_count_limit(vertices, path, 0, "v");
  std::ifstream in(path);
  std::uint64_t seen = 0, faces = 0;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    const Words w = words_of(line);
    if (w.empty()) continue;
    if (w[0] == "v") {
      check_coordinates(w, 1, path, n, "v");
      ++seen;
    } else if (w[0] == "f") {
      check_obj_face(w, seen, vertices, path, n);
      check_count_limit(++faces, path, n, "f");
    }
  }
  if (faces == 0) fail(path, 0, "expected faces ('f' lines); the file has none");
}

// OFF: "[ST][C][N]OFF", counts on the next line, vertices, faces. The mesh reader reads the counts
// and each face as a stream of words, not by line, so a line that holds more or fewer words than
// its record would shift every record after it (a face count read from a colour, say): such lines,
// and comments, which it does not skip, are refused here.
void check_off(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  std::string line;
  auto next = [&](Words& w) {
    while (std::getline(in, line)) {
      ++n;
      if (n > 1 && line.find('#') != std::string::npos) {
        fail(path, n, "expected no comment in the OFF data ('#'): the mesh reader would read it as data");
      }
      w = words_of(line);
      if (!w.empty()) return true;
    }
    return false;
  };
  Words w;
  if (!next(w) || w[0].size() < 3 || w[0].compare(w[0].size() - 3, 3, "OFF") != 0) {
    fail(path, n, "expected an OFF header ('OFF', 'COFF', 'NOFF', ...)");
  }
  if (w.size() > 1 && w[1] == "BINARY") return;  // check_off_header held its counts against the size
  const bool face_colours = w[0].find('C') != std::string::npos;  // the reader takes the rest of such lines
  // check_off_header refused counts on the magic line: they are on a line of their own.
  if (!next(w)) {
    fail(path, n, "expected the counts 'vertices faces edges' after the OFF header");
  }
  std::uint64_t nv = 0, nf = 0;
  if (w.size() != 3 || !is_count(w[0], nv) || !is_count(w[1], nf)) {
    fail(path, n, "expected the three counts 'vertices faces edges', got '" + line.substr(0, 40) + "'");
  }
  check_count_limit(nv, path, n, "vertices");
  check_count_limit(nf, path, n, "faces");
  for (std::uint64_t i = 0; i < nv; ++i) {
    if (!next(w))
      fail(path, 0, "declares " + std::to_string(nv) + " vertices, the file ends after " + std::to_string(i));
    check_coordinates(w, 0, path, n, "vertex " + std::to_string(i));
  }
  for (std::uint64_t f = 0; f < nf; ++f) {
    if (!next(w)) fail(path, 0, "declares " + std::to_string(nf) + " faces, the file ends after " + std::to_string(f));
    std::uint64_t k = 0;
    if (!is_count(w[0], k) || k < 3 || k > kMaxFaceVertices || w.size() < k + 1 ||
        (!face_colours && w.size() != k + 1)) {
      fail(path, n,
           "face " + std::to_string(f) + ": expected 'n i1 .. in' alone on its line, with 3 <= n <= " +
               std::to_string(kMaxFaceVertices));
    }
    for (std::uint64_t j = 1; j <= k; ++j) {
      std::uint64_t v = 0;
      if (!is_count(w[j], v) || v >= nv) {
        fail(path, n,
             "face " + std::to_string(f) + ": expected vertex indices below " + std::to_string(nv) + ", got '" +
                 w[j].substr(0, 40) + "'");
      }
    }
  }
}

// STL: binary when the size is 84 + 50 n for the count n in its header, else ASCII ("solid").
void check_stl(const std::string& path) {
  const std::uint64_t size = std::filesystem::file_size(path);
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, 84);
  std::uint32_t triangles = 0;
  std::memcpy(&triangles, head + 80, 4);
  if (size >= 84 && size == 84 + 50ull * triangles) {
    if (triangles == 0) fail(path, 0, "expected triangles; the binary STL declares none");
    return;
  }
  std::string start(head, static_cast<std::size_t>(in.gcount()));
  const auto lead = start.find_first_not_of(" \t\r\n");
  if (lead == std::string::npos || start.compare(lead, 5, "solid") != 0) {
    fail(path, 0,
         "expected a binary STL (84 + 50 n bytes for its n = " + std::to_string(triangles) + " triangles, got " +
             std::to_string(size) + ") or an ASCII STL starting with 'solid'");
  }
  in.clear();
  in.seekg(0);
  int n = 0, in_facet = 0, facets = 0;
  bool closed = false;
  for (std::string line; std::getline(in, line);) {
    ++n;
    const Words w = words_of(line);
    if (w.empty()) continue;
    if (w[0] == "facet") {
      if (in_facet > 0) fail(path, n, "facet: the previous facet has no endfacet");
      in_facet = 1;
    } else if (w[0] == "vertex") {
      check_coordinates(w, 1, path, n, "vertex");
      ++in_facet;
    } else if (w[0] == "endfacet") {
      if (in_facet != 4)
        fail(path, n,
             "endfacet: expected three vertices in the facet, got " + std::to_string(std::max(0, in_facet - 1)));
      in_facet = 0;
      ++facets;
    } else if (w[0] == "endsolid") {
      closed = true;
    }
  }
  if (in_facet > 0 || !closed) fail(path, 0, "the ASCII STL ends inside its data (no endfacet or endsolid)");
  if (facets == 0) fail(path, 0, "expected facets; the ASCII STL has none");
}

}  // namespace

void check_mesh_text(const std::string& path, const std::string& ext) {
  if (ext == ".obj") check_obj(path);
  if (ext == ".off") check_off(path);
  if (ext == ".stl") check_stl(path);
}

}  // namespace granary::scenes
