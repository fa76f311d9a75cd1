#include "granary/core/config_error.hpp"

#include <fstream>
#include <sstream>

namespace granary::core {

ConfigError::ConfigError(const std::string& file_, int line_, const std::string& field_, const std::string& message_)
    : std::runtime_error(file_ + (line_ > 0 ? ":" + std::to_string(line_) : "") + ": " +
                         (field_.empty() ? "" : field_ + ": ") + message_),
      file(file_),
      line(line_),
      field(field_),
      message(message_) {}

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "", "cannot open the " + what);
  // Read in pieces up to the limit: a path to a device or an endless pipe would otherwise read
  // for ever.
  std::string text;
  char piece[65536];
  while (in.read(piece, sizeof piece) || in.gcount() > 0) {
    text.append(piece, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxTextFileBytes)
      throw ConfigError(path, 0, "", what + " larger than " + std::to_string(kMaxTextFileBytes >> 20) + " MiB (docs/limits.md)");
  }
  return text;
}

}  // namespace granary::core
