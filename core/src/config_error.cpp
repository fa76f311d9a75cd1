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
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "", "cannot open the " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace granary::core
