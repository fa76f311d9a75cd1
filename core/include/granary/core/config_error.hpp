// Invalid input to granary, named by file and field: the command line prints what() as its one
// line on stderr and exits with code 2. One type for every layer.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace granary::core {

class ConfigError : public std::runtime_error {
 public:
  // "FILE[:LINE]: FIELD: MESSAGE" (field may be empty for file-level errors); the message says
  // what was expected ("expected a positive number, got '-1'").
  ConfigError(const std::string& file, int line, const std::string& field, const std::string& message);
  std::string file;
  int line = 0;
  std::string field;
  std::string message;
};

// The largest configuration or extrinsics file read (docs/limits.md).
constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;

// The whole text of a file; throws ConfigError "PATH: cannot open the <what>", and for more than
// kMaxTextFileBytes "PATH: <what> larger than 64 MiB (docs/limits.md)".
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace granary::core
