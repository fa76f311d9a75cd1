#include "granary/core/cloud_header_check.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "granary/core/cloud_file.hpp"
#include "granary/core/config_error.hpp"
#include "ply_header.hpp"

namespace granary::core {
namespace {}  // namespace

int ply_type_bytes(const std::string& type) {
  static const std::map<std::string, int> bytes = {{"char", 1},  {"int8", 1},    {"uchar", 1},  {"uint8", 1},
                                                   {"short", 2}, {"int16", 2},   {"ushort", 2}, {"uint16", 2},
                                                   {"int", 4},   {"int32", 4},   {"uint", 4},   {"uint32", 4},
                                                   {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = bytes.find(type);
  return it == bytes.end() ? 0 : it->second;
}

namespace {

constexpr int kMaxHeaderLines = 1000;

std::uint64_t element_count(const std::string& word, const std::string& path, int line) {
  std::uint64_t v = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (error != std::errc() || end != word.data() + word.size()) {
    throw ConfigError(path, line, "element", "expected a whole number of elements, got '" + word + "'");
  }
  return v;
}

// The version as OpenMesh reads it (a float from a stream: "1e99" fails as surely as "n1.0").
bool is_version(const std::string& word) {
  std::istringstream in(word);
  float version = 0;
  in >> version;
  return !in.fail() && in.eof();
}

void read_property(const std::vector<std::string>& w, PlyHeader& h, const std::string& path, int line) {
  if (h.elements.empty()) throw ConfigError(path, line, "property", "expected an element before its properties");
  PlyProperty p;
  if (w.size() == 5 && w[1] == "list") {
    if (ply_type_bytes(w[2]) == 0 || ply_type_bytes(w[3]) == 0) {
      throw ConfigError(path, line, "property", "expected PLY types in 'property list " + w[2] + " " + w[3] + "'");
    }
    p = {w[4], w[3], w[2], true};
  } else if (w.size() == 3) {
    if (ply_type_bytes(w[1]) == 0) throw ConfigError(path, line, "property", "expected a PLY type, got '" + w[1] + "'");
    p = {w[2], w[1], "", false};
  } else {
    throw ConfigError(path, line, "property", "expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
  }
  h.elements.back().properties.push_back(p);
}

PlyHeader read_ply_header(std::ifstream& in, const std::string& path) {
  PlyHeader h;
  std::string line;
  std::getline(in, line);
  if (line.rfind("ply", 0) != 0) throw ConfigError(path, 1, "", "expected a PLY file (first line 'ply')");
  for (int n = 2; n <= kMaxHeaderLines && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    // OpenMesh reads the header as a stream of words: a format line it cannot parse (or a
    // comment before it), or a keyword among obj_info's words, leaves it looping for ever on a
    // failed stream.
    if (h.format.empty() && w[0] != "format") {
      throw ConfigError(path, n, "format", "expected a format line before end_header (right after 'ply')");
    }
    if (w[0] == "comment") continue;
    if (w[0] == "obj_info") {
      for (const std::string& word : w) {
        if (word == "element" || word == "property" || word == "end_header") {
          throw ConfigError(path, n, "obj_info", "expected no PLY keyword in obj_info, got '" + word + "'");
        }
      }
      continue;
    }
    if (w[0] == "end_header") {
      if (h.format.empty()) throw ConfigError(path, n, "format", "expected a format line before end_header");
      h.data_offset = static_cast<std::uint64_t>(in.tellg());
      h.data_line = n + 1;
      return h;
    }
    if (w[0] == "format") {
      if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian")) {
        throw ConfigError(path, n, "format", "expected ascii, binary_little_endian or binary_big_endian");
      }
      if (!is_version(w[2])) throw ConfigError(path, n, "format", "expected a version number, got '" + w[2] + "'");
      h.format = w[1];
    } else if (w[0] == "element") {
      if (w.size() != 3) throw ConfigError(path, n, "element", "expected 'element NAME COUNT'");
      h.elements.push_back({w[1], element_count(w[2], path, n), {}});
    } else if (w[0] == "property") {
      read_property(w, h, path, n);
    } else {
      throw ConfigError(path, n, "", "expected a PLY header line, got '" + line.substr(0, 40) + "'");
    }
  }
  throw ConfigError(path, 0, "", "expected a PLY header ending with end_header");
}

void check_vertex_xyz(const PlyElement& vertex, const std::string& path) {
  for (const char* name : {"x", "y", "z"}) {
    const PlyProperty* p = nullptr;
    for (const auto& q : vertex.properties) p = q.name == name ? &q : p;
    if (!p) throw ConfigError(path, 0, "vertex", "expected properties x, y and z");
    if (p->list || ply_type_bytes(p->type) < 4 || p->type.find("int") != std::string::npos) {
      throw ConfigError(
          path, 0, std::string("vertex.") + name,
          "expected a float or double property, got '" + std::string(p->list ? "list " : "") + p->type + "'");
    }
  }
}

// The fewest bytes the data can take up to and including the vertices: a list counts as its
// length byte(s) alone, and an ASCII value as one digit and a separator.
std::uint64_t least_bytes_through_vertices(const PlyHeader& h) {
  std::uint64_t bytes = 0;
  for (const auto& e : h.elements) {
    std::uint64_t per = 0;
    for (const auto& p : e.properties) {
      per += h.format == "ascii" ? 2 : p.list ? 1 : static_cast<std::uint64_t>(ply_type_bytes(p.type));
    }
    bytes += e.count * per;
    if (e.name == "vertex") break;
  }
  return bytes;
}

}  // namespace

std::uint64_t check_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const PlyHeader h = read_ply_header(in, path);
  const PlyElement* vertex = nullptr;
  for (const auto& e : h.elements) {
    if (e.count > kMaxCloudPoints) {
      throw ConfigError(path, 0, "element " + e.name,
                        "expected at most " + std::to_string(kMaxCloudPoints) + ", got " + std::to_string(e.count));
    }
    if (e.properties.size() > 256) throw ConfigError(path, 0, "element " + e.name, "expected at most 256 properties");
    if (e.name == "vertex" && !vertex) vertex = &e;
  }
  if (!vertex) throw ConfigError(path, 0, "element vertex", "expected a vertex element");
  check_vertex_xyz(*vertex, path);
  const std::uint64_t available = std::filesystem::file_size(path) - h.data_offset;
  const std::uint64_t needed = least_bytes_through_vertices(h);
  if (available < needed) {
    throw ConfigError(path, 0, "element vertex",
                      "declares " + std::to_string(vertex->count) + " vertices, which need at least " +
                          std::to_string(needed) + " bytes; the file holds " + std::to_string(available));
  }
  check_ply_body(path, h);
  return vertex->count;
}

}  // namespace granary::core
