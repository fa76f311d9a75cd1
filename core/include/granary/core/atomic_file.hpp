// Files that appear whole or not at all: each is written under a temporary name in its own
// directory, flushed to disk, then renamed into place, so no reader ever sees half a file.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace granary::core {

// Writes TEXT to PATH. Throws std::runtime_error "PATH: cannot write (reason)", and PATH is then
// as it was before.
void write_file_atomically(const std::string& path, const std::string& text);

// For libraries that write files themselves (PCL, libpng): WRITE writes to the temporary path it
// is given; that file is then flushed and renamed to PATH. On any failure nothing is left, and
// WRITE's own exception (which should name PATH, not the temporary) goes on.
void write_file_atomically(const std::string& path, const std::function<void(const std::string& temp_path)>& write);

// Proves, before any work is done, that files can be made in DIR (or, when DIR is still to be
// made, in the deepest directory of its path that exists); creates nothing. Throws ConfigError
// naming OPTION ("--out") and what is wrong.
void require_writable_directory(const std::string& dir, const std::string& option);

// The files one command writes: removed again unless commit() is reached, so that a command
// that fails leaves none of its outputs behind.
class OutputFiles {
 public:
  explicit OutputFiles(std::string dir) : dir_(std::move(dir)) {}
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  // DIR/RELATIVE, recorded as one of this command's outputs.
  std::string path(const std::string& relative);
  void commit() { committed_ = true; }

 private:
  std::string dir_;
  std::vector<std::string> paths_;
  bool committed_ = false;
};

}  // namespace granary::core
