#include "granary/core/cloud_header_check.hpp"

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "granary/core/cloud_file.hpp"
#include "granary/core/config_error.hpp"

namespace granary::core {
namespace {

struct PcdField {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 1, points = 0;
  bool has_points = false;
  bool has_size = false, has_type = false, has_width = false;
  std::string data;           // ascii, binary or binary_compressed
  std::uint64_t data_offset;  // bytes from the file's start to its first data byte
  std::uint64_t point_bytes() const {
    std::uint64_t n = 0;
    for (const auto& f : fields) n += static_cast<std::uint64_t>(f.size) * static_cast<std::uint64_t>(f.count);
    return n;
  }
  std::uint64_t values_per_point() const {
    std::uint64_t n = 0;
    for (const auto& f : fields) n += static_cast<std::uint64_t>(f.count);
    return n;
  }
};

std::vector<std::string> words_after_key(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  std::string w;
  in >> w;  // the key
  while (in >> w) words.push_back(w);
  return words;
}

std::uint64_t whole_number(const std::string& word, const std::string& path, int line, const std::string& field,
                           std::uint64_t at_least, std::uint64_t at_most) {
  std::uint64_t v = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (error != std::errc() || end != word.data() + word.size() || v < at_least || v > at_most) {
    throw ConfigError(path, line, field,
                      "expected a whole number from " + std::to_string(at_least) + " to " + std::to_string(at_most) +
                          ", got '" + word + "'");
  }
  return v;
}

// More values per field than any point format has; bounds the size arithmetic below.
constexpr std::uint64_t kMaxFieldCount = 1u << 16;

// SIZE, TYPE or COUNT: one word per field, in FIELDS order.
void read_field_words(PcdHeader& h, const std::string& key, const std::vector<std::string>& words,
                      const std::string& path, int line) {
  if (h.fields.empty()) throw ConfigError(path, line, key, "expected FIELDS before " + key);
  if (words.size() != h.fields.size()) {
    throw ConfigError(path, line, key,
                      "expected " + std::to_string(h.fields.size()) + " entries (one per field), got " +
                          std::to_string(words.size()));
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    PcdField& f = h.fields[i];
    if (key == "SIZE") {
      f.size = static_cast<int>(whole_number(words[i], path, line, "SIZE", 1, 8));
      if (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8) {
        throw ConfigError(path, line, "SIZE", "expected 1, 2, 4 or 8 bytes for '" + f.name + "', got " + words[i]);
      }
    } else if (key == "TYPE") {
      if (words[i] != "F" && words[i] != "I" && words[i] != "U") {
        throw ConfigError(path, line, "TYPE", "expected F, I or U for '" + f.name + "', got '" + words[i] + "'");
      }
      f.type = words[i][0];
    } else {
      f.count = static_cast<int>(whole_number(words[i], path, line, "COUNT", 1, kMaxFieldCount));
    }
  }
}

PcdHeader read_pcd_header(std::ifstream& in, const std::string& path) {
  PcdHeader h;
  std::string line;
  for (int n = 1; n <= 64 && std::getline(in, line); ++n) {
    // PCL's header reader skips empty lines only: at a line that starts with a blank (a lone
    // '\r' of a blank CRLF line too) it ends the header, before FIELDS or DATA.
    if (line.empty()) continue;
    if (line[0] == ' ' || line[0] == '\t' || line[0] == '\r') {
      throw ConfigError(path, n, "", "expected a PCD header line, got one starting with a blank or a carriage return");
    }
    if (line.back() == '\r') line.pop_back();
    if (line[0] == '#') continue;
    std::istringstream first(line);
    std::string key;
    first >> key;
    const std::vector<std::string> words = words_after_key(line);
    if (key == "FIELDS") {
      if (words.size() > 256) throw ConfigError(path, n, "FIELDS", "expected at most 256 fields");
      h.fields.clear();
      for (const auto& w : words) h.fields.push_back({w});
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      read_field_words(h, key, words, path, n);
      h.has_size |= key == "SIZE";
      h.has_type |= key == "TYPE";
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (words.size() != 1) throw ConfigError(path, n, key, "expected one whole number");
      const std::uint64_t v = whole_number(words[0], path, n, key, key == "HEIGHT" ? 1 : 0, kMaxCloudPoints);
      (key == "WIDTH" ? h.width : key == "HEIGHT" ? h.height : h.points) = v;
      h.has_points |= key == "POINTS";
      h.has_width |= key == "WIDTH";
    } else if (key == "DATA") {
      if (words.size() != 1 || (words[0] != "ascii" && words[0] != "binary" && words[0] != "binary_compressed")) {
        throw ConfigError(path, n, "DATA", "expected ascii, binary or binary_compressed");
      }
      // PCD 0.7 requires these lines; given a header without them, PCL's reader sized a buffer
      // from values it never read (a fuzz finding, tests/fuzz/regressions/fuzz_cloud_pcd).
      for (const auto& [seen, name] : {std::pair{!h.fields.empty(), "FIELDS"}, std::pair{h.has_size, "SIZE"},
                                       std::pair{h.has_type, "TYPE"}, std::pair{h.has_width, "WIDTH"}}) {
        if (!seen) throw ConfigError(path, n, name, std::string("expected a ") + name + " line before DATA");
      }
      h.data = words[0];
      h.data_offset = static_cast<std::uint64_t>(in.tellg());
      return h;
    } else if (key != "VERSION" && key != "VIEWPOINT") {
      throw ConfigError(path, n, "", "expected a PCD header line, got '" + line.substr(0, 40) + "'");
    }
  }
  throw ConfigError(path, 0, "", "expected a PCD header ending with a DATA line");
}

void check_xyz_fields(const PcdHeader& h, const std::string& path) {
  for (const char* name : {"x", "y", "z"}) {
    const PcdField* f = nullptr;
    for (const auto& g : h.fields) f = g.name == name ? &g : f;
    if (!f) throw ConfigError(path, 0, "FIELDS", "expected fields x, y and z");
    if (f->type != 'F' || (f->size != 4 && f->size != 8) || f->count != 1) {
      throw ConfigError(path, 0, std::string("field ") + name,
                        "expected one float or double (TYPE F, SIZE 4 or 8, COUNT 1), got TYPE " +
                            std::string(1, f->type) + " SIZE " + std::to_string(f->size) + " COUNT " +
                            std::to_string(f->count));
    }
  }
}

// Every data line holds exactly one point's values, each a number, and there are POINTS lines.
void check_ascii_data(std::ifstream& in, const PcdHeader& h, const std::string& path) {
  const std::uint64_t values = h.values_per_point();
  std::uint64_t lines = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (++lines > h.points) break;
    std::istringstream words(line);
    std::string w;
    std::uint64_t count = 0;
    while (words >> w) {
      char* end = nullptr;
      std::strtod(w.c_str(), &end);
      if (end != w.c_str() + w.size()) {
        throw ConfigError(path, 0, "point " + std::to_string(lines - 1),
                          "expected a number, got '" + w.substr(0, 20) + "'");
      }
      ++count;
    }
    if (count != values) {
      throw ConfigError(path, 0, "point " + std::to_string(lines - 1),
                        "expected " + std::to_string(values) + " values, got " + std::to_string(count));
    }
  }
  if (lines != h.points) {
    throw ConfigError(path, 0, "POINTS",
                      "declares " + std::to_string(h.points) + " points, the data holds " +
                          (lines > h.points ? "more" : std::to_string(lines)));
  }
}

// PCL's header reader does not stop at DATA: it goes on through empty lines, '#' lines (after
// leading blanks, which its stream skips) and lines that start with a header word, and takes them as header lines (a FIELDS line there empties the
// fields, and PCL then reads out of bounds). Binary data that starts like that is refused.
void check_no_header_after_data(std::ifstream& in, const PcdHeader& h, const std::string& path) {
  static const char* const kWords[] = {"VERSION", "FIELDS", "COLUMNS", "SIZE",   "TYPE", "COUNT",
                                       "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  std::string head(4096, '\0');
  in.seekg(static_cast<std::streamoff>(h.data_offset));
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  in.clear();
  std::istringstream lines(head);
  static const char* const kBlanks = " \t\r\v\f";  // what PCL's stream extraction skips
  for (std::string line; std::getline(lines, line);) {
    const std::size_t start = line.find_first_not_of(kBlanks);
    if (start == std::string::npos) continue;  // empty or blank: PCL reads on
    const std::string word = line.substr(start, line.find_first_of(kBlanks, start) - start);
    if (word[0] == '#') continue;
    for (const char* w : kWords) {
      if (word.rfind(w, 0) == 0) {
        throw ConfigError(path, 0, "DATA",
                          std::string("expected binary data after the DATA line; it starts with a header line ('") +
                              w + "'), which PCL would read as one");
      }
    }
    return;
  }
}

void check_binary_data(std::ifstream& in, const PcdHeader& h, std::uint64_t file_bytes, const std::string& path) {
  check_no_header_after_data(in, h, path);
  in.seekg(static_cast<std::streamoff>(h.data_offset));
  const std::uint64_t available = file_bytes - h.data_offset;
  const std::uint64_t needed = h.points * h.point_bytes();
  if (h.data == "binary") {
    if (available < needed) {
      throw ConfigError(path, 0, "POINTS",
                        "declares " + std::to_string(h.points) + " points (" + std::to_string(needed) +
                            " bytes), the file holds " + std::to_string(available) + " bytes of data");
    }
    return;
  }
  std::uint32_t sizes[2] = {0, 0};  // compressed, uncompressed
  in.read(reinterpret_cast<char*>(sizes), sizeof sizes);
  if (!in || available < sizeof sizes || sizes[0] > available - sizeof sizes || sizes[1] != needed) {
    throw ConfigError(path, 0, "DATA",
                      "expected binary_compressed data of " + std::to_string(needed) +
                          " bytes uncompressed, as POINTS declares; the sizes in the file disagree");
  }
}

}  // namespace

std::uint64_t check_pcd_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  PcdHeader h = read_pcd_header(in, path);
  if (h.width * h.height > kMaxCloudPoints) {
    throw ConfigError(path, 0, "WIDTH", "expected at most " + std::to_string(kMaxCloudPoints) + " points in all");
  }
  if (!h.has_points) h.points = h.width * h.height;
  if (h.width * h.height != h.points) {
    throw ConfigError(path, 0, "POINTS",
                      "expected WIDTH x HEIGHT = POINTS, got " + std::to_string(h.width) + " x " +
                          std::to_string(h.height) + " and " + std::to_string(h.points));
  }
  check_xyz_fields(h, path);
  if (h.data == "ascii") {
    check_ascii_data(in, h, path);
  } else {
    check_binary_data(in, h, std::filesystem::file_size(path), path);
  }
  return h.points;
}

}  // namespace granary::core
