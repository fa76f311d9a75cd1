#include "off_header_check.hpp"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "granary/core/cloud_file.hpp"
#include "granary/scenes/mesh_file.hpp"

namespace granary::scenes {
namespace {

std::uint64_t count_of(const std::string& word, const std::string& path, int line) {
  std::uint64_t n = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), n);
  if (error != std::errc() || end != word.data() + word.size()) {
    throw SceneFileError(path, "line " + std::to_string(line) + ": expected the counts 'VERTICES FACES EDGES', got '" +
                                   word.substr(0, 40) + "'");
  }
  return n;
}

// The big-endian 32-bit counts of a binary OFF.
std::vector<std::uint64_t> binary_counts(std::ifstream& in) {
  std::vector<std::uint64_t> counts;
  for (int i = 0; i < 3; ++i) {
    unsigned char b[4] = {0, 0, 0, 0};
    if (!in.read(reinterpret_cast<char*>(b), 4)) break;
    counts.push_back((std::uint64_t{b[0]} << 24) | (b[1] << 16) | (b[2] << 8) | b[3]);
  }
  return counts;
}

// The ASCII counts: the first three words after the magic line, past blank and '#' lines.
std::vector<std::uint64_t> ascii_counts(std::ifstream& in, const std::string& path, int& line_number) {
  std::vector<std::uint64_t> counts;
  std::string line;
  while (counts.size() < 3 && line_number < 1000 && std::getline(in, line)) {
    ++line_number;
    std::istringstream words(line);
    std::string word;
    if (!(words >> word) || word[0] == '#') continue;
    do counts.push_back(count_of(word, path, line_number));
    while (counts.size() < 3 && words >> word);
  }
  return counts;
}

}  // namespace

void check_off_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  std::getline(in, magic);
  if (!magic.empty() && magic.back() == '\r') magic.pop_back();
  static const std::regex kMagic("(ST)?C?N?OFF( BINARY)?[ \t]*");
  // The mesh reader skips the rest of the magic line, so counts written there would be read from
  // the first vertex instead: refused with the fix, not misread.
  static const std::regex kCountsOnMagicLine("(ST)?C?N?OFF[ \t]+[0-9].*");
  if (std::regex_match(magic, kCountsOnMagicLine)) {
    throw SceneFileError(path, "line 1: expected the counts 'VERTICES FACES EDGES' on line 2, after 'OFF' alone, got '" +
                                   magic.substr(0, 40) + "'");
  }
  if (!std::regex_match(magic, kMagic)) {
    throw SceneFileError(path,
                         "line 1: expected an OFF header ([ST][C][N]OFF [BINARY]), got '" + magic.substr(0, 40) + "'");
  }
  const bool binary = magic.find("BINARY") != std::string::npos;
  int line_number = 1;
  const std::vector<std::uint64_t> counts = binary ? binary_counts(in) : ascii_counts(in, path, line_number);
  if (counts.size() < 3) throw SceneFileError(path, "expected the counts 'VERTICES FACES EDGES' after the header");
  for (int i = 0; i < 2; ++i) {
    if (counts[i] > core::kMaxCloudPoints) {
      throw SceneFileError(path, std::string(i == 0 ? "vertices" : "faces") + ": expected at most " +
                                     std::to_string(core::kMaxCloudPoints) + ", got " + std::to_string(counts[i]));
    }
  }
  // Each vertex takes at least "0 0 0\n" (binary: 12 bytes), each face at least "3 0 1 2\n" (16).
  const std::uint64_t least = binary ? 12 * counts[0] + 16 * counts[1] : 6 * counts[0] + 8 * counts[1];
  const std::uint64_t size = std::filesystem::file_size(path);
  if (least > size) {
    throw SceneFileError(path, "declares " + std::to_string(counts[0]) + " vertices and " + std::to_string(counts[1]) +
                                   " faces, which need at least " + std::to_string(least) + " bytes; the file holds " +
                                   std::to_string(size));
  }
}

}  // namespace granary::scenes
