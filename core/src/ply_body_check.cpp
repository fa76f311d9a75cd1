#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "granary/core/config_error.hpp"
#include "ply_header.hpp"

namespace granary::core {
namespace {

constexpr std::uint64_t kMaxListLength = 1000;  // a face of more vertices is not a mesh granary reads

bool is_integer_type(const std::string& type) {
  return type.find("int") != std::string::npos || type.find("char") != std::string::npos || type == "short" ||
         type == "ushort";
}

bool is_face_index_list(const PlyElement& e, const PlyProperty& p) {
  return e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
}

std::string element_field(const PlyElement& e, const PlyProperty& p) { return "element " + e.name + "." + p.name; }

// Whole and within long long, tested without a cast: a cast of a value beyond it is undefined.
bool is_whole(double v) { return std::isfinite(v) && std::trunc(v) == v && std::fabs(v) < 9.2e18; }

// V as the file wrote it, for a message: a count or an index may be any double here.
std::string value_text(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

// ASCII data: whitespace-separated values, read in order with their line numbers.
class AsciiValues {
 public:
  AsciiValues(std::ifstream& in, int first_line) : in_(in), line_(first_line - 1) {}

  // The next value as a double; false at the end of the file. Throws for text that is no number.
  bool next(double& value, bool integer, const std::string& path, const std::string& field) {
    while (pos_ >= words_.size()) {
      std::string text;
      if (!std::getline(in_, text)) return false;
      ++line_;
      split(text);
    }
    const std::string& w = words_[pos_++];
    const auto [end, error] = std::from_chars(w.data(), w.data() + w.size(), value);
    if (error != std::errc() || end != w.data() + w.size() ||
        (integer && !is_whole(value))) {
      throw ConfigError(
          path, line_, field,
          std::string("expected ") + (integer ? "a whole number" : "a number") + ", got '" + w.substr(0, 40) + "'");
    }
    return true;
  }
  int line() const { return line_; }

 private:
  void split(const std::string& text) {
    words_.clear();
    pos_ = 0;
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      std::size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j > i) words_.push_back(text.substr(i, j - i));
      i = j;
    }
  }
  std::ifstream& in_;
  int line_;
  std::vector<std::string> words_;
  std::size_t pos_ = 0;
};

// Binary data: values decoded in the file's byte order.
class BinaryValues {
 public:
  BinaryValues(std::ifstream& in, bool big_endian) : in_(in), big_endian_(big_endian) {}

  bool next(double& value, const std::string& type) {
    const int n = ply_type_bytes(type);
    unsigned char bytes[8];
    if (!in_.read(reinterpret_cast<char*>(bytes), n)) return false;
    if (big_endian_) std::reverse(bytes, bytes + n);
    value = decode(bytes, type);
    return true;
  }
  // Skips `bytes` of fixed-size records; false if the file holds fewer.
  bool skip(std::uint64_t bytes, std::uint64_t file_size) {
    const auto at = static_cast<std::uint64_t>(in_.tellg());
    if (at + bytes > file_size) return false;
    in_.seekg(static_cast<std::streamoff>(bytes), std::ios::cur);
    return true;
  }

 private:
  template <class T>
  static double as(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  }
  static double decode(const unsigned char* b, const std::string& t) {
    if (t == "char" || t == "int8") return as<std::int8_t>(b);
    if (t == "uchar" || t == "uint8") return as<std::uint8_t>(b);
    if (t == "short" || t == "int16") return as<std::int16_t>(b);
    if (t == "ushort" || t == "uint16") return as<std::uint16_t>(b);
    if (t == "int" || t == "int32") return as<std::int32_t>(b);
    if (t == "uint" || t == "uint32") return as<std::uint32_t>(b);
    if (t == "float" || t == "float32") return as<float>(b);
    return as<double>(b);
  }
  std::ifstream& in_;
  bool big_endian_;
};

[[noreturn]] void ended(const std::string& path, const PlyElement& e, std::uint64_t record) {
  throw ConfigError(path, 0, "element " + e.name,
                    "declares " + std::to_string(e.count) + " records, the data ends after " + std::to_string(record));
}

void check_list_length(double n, const std::string& path, int line, const PlyElement& e, const PlyProperty& p) {
  if (!(n >= 0 && n <= static_cast<double>(kMaxListLength)) || !is_whole(n)) {  // NaN fails the first test
    throw ConfigError(path, line, element_field(e, p),
                      "expected a list of 0 to " + std::to_string(kMaxListLength) + " values, got length " +
                          value_text(n));
  }
}

void check_index(double index, std::uint64_t vertices, const std::string& path, int line, const PlyElement& e,
                 const PlyProperty& p, std::uint64_t record) {
  if (!(index >= 0 && index < static_cast<double>(vertices)) || !is_whole(index)) {
    throw ConfigError(path, line, element_field(e, p),
                      "face " + std::to_string(record) + " names vertex " + value_text(index) + "; the file has " +
                          std::to_string(vertices) + " vertices");
  }
}

std::uint64_t vertex_count(const PlyHeader& h) {
  for (const auto& e : h.elements) {
    if (e.name == "vertex") return e.count;
  }
  return 0;
}

void walk_ascii(std::ifstream& in, const std::string& path, const PlyHeader& h, int first_line) {
  AsciiValues values(in, first_line);
  const std::uint64_t vertices = vertex_count(h);
  for (const auto& e : h.elements) {
    for (std::uint64_t r = 0; r < e.count; ++r) {
      for (const auto& p : e.properties) {
        double v = 0.0;
        if (!p.list) {
          if (!values.next(v, is_integer_type(p.type), path, element_field(e, p))) ended(path, e, r);
          continue;
        }
        if (!values.next(v, true, path, element_field(e, p))) ended(path, e, r);
        check_list_length(v, path, values.line(), e, p);
        const auto n = static_cast<std::uint64_t>(v);
        for (std::uint64_t i = 0; i < n; ++i) {
          if (!values.next(v, is_integer_type(p.type), path, element_field(e, p))) ended(path, e, r);
          if (is_face_index_list(e, p)) check_index(v, vertices, path, values.line(), e, p, r);
        }
      }
    }
  }
}

void walk_binary(std::ifstream& in, const std::string& path, const PlyHeader& h, std::uint64_t file_size) {
  BinaryValues values(in, h.format == "binary_big_endian");
  const std::uint64_t vertices = vertex_count(h);
  for (const auto& e : h.elements) {
    const bool has_list =
        std::any_of(e.properties.begin(), e.properties.end(), [](const PlyProperty& p) { return p.list; });
    if (!has_list) {
      std::uint64_t per = 0;
      for (const auto& p : e.properties) per += static_cast<std::uint64_t>(ply_type_bytes(p.type));
      if (!values.skip(per * e.count, file_size)) ended(path, e, 0);
      continue;
    }
    for (std::uint64_t r = 0; r < e.count; ++r) {
      for (const auto& p : e.properties) {
        double v = 0.0;
        if (!values.next(v, p.list ? p.count_type : p.type)) ended(path, e, r);
        if (!p.list) continue;
        check_list_length(v, path, 0, e, p);
        const auto n = static_cast<std::uint64_t>(v);
        for (std::uint64_t i = 0; i < n; ++i) {
          if (!values.next(v, p.type)) ended(path, e, r);
          if (is_face_index_list(e, p)) check_index(v, vertices, path, 0, e, p, r);
        }
      }
    }
  }
}

}  // namespace

void check_ply_body(const std::string& path, const PlyHeader& header) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(header.data_offset));
  if (header.format == "ascii") {
    walk_ascii(in, path, header, header.data_line);
  } else {
    walk_binary(in, path, header, std::filesystem::file_size(path));
  }
}

}  // namespace granary::core
