#include "granary/core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "granary/core/config_error.hpp"

namespace granary::core {
namespace {

namespace fs = std::filesystem;

std::runtime_error write_error(const std::string& path, int error) {
  return std::runtime_error(path + ": cannot write" +
                            (error != 0 ? " (" + std::string(std::strerror(error)) + ")" : ""));
}

// Beside the target, so that the rename stays within one file system; unique per process and call.
std::string temp_path_for(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  // The extension stays last: some writers (OpenMesh) choose the format by it.
  const std::string unique = ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return (p.parent_path() / ("." + p.stem().string() + unique + p.extension().string())).string();
}

// Flushes FILE's data to the disk: a rename must never publish data still in the page cache.
int sync_file(const std::string& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return errno;
  const int error = ::fsync(fd) == 0 ? 0 : errno;
  return ::close(fd) == 0 ? error : (error != 0 ? error : errno);
}

void write_all(const std::string& file, const std::string& text) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw errno;
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      throw error;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw errno;
}

void publish(const std::string& temp, const std::string& path) {
  if (const int error = sync_file(temp); error != 0) throw error;
  if (::rename(temp.c_str(), path.c_str()) != 0) throw errno;
  // The rename itself lives in the directory: flush it too, or a crash may forget it.
  sync_file(fs::path(path).parent_path().empty() ? "." : fs::path(path).parent_path().string());
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string temp = temp_path_for(path);
  try {
    write_all(temp, text);
    publish(temp, path);
  } catch (int error) {
    ::unlink(temp.c_str());
    throw write_error(path, error);
  }
}

void write_file_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  const std::string temp = temp_path_for(path);
  try {
    write(temp);
    publish(temp, path);
  } catch (int error) {
    ::unlink(temp.c_str());
    throw write_error(path, error);
  } catch (...) {
    ::unlink(temp.c_str());
    throw;
  }
}

void require_writable_directory(const std::string& dir, const std::string& option) {
  std::error_code ec;
  // A directory still to be made is proved in the deepest one that exists: a command refused
  // later, for invalid input, then leaves nothing behind, not even an empty --out.
  fs::path existing = fs::absolute(dir, ec);
  while (!fs::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) {
    throw ConfigError(option, 0, "",
                      "expected a directory, '" + (fs::exists(dir, ec) ? dir : existing.string()) + "' is a file");
  }
  const std::string probe = temp_path_for((existing / "probe").string());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw ConfigError(
        option, 0, "",
        "expected a writable directory, '" + existing.string() + "' is not (" + std::strerror(errno) + ")");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

OutputFiles::~OutputFiles() {
  if (committed_) return;
  for (const auto& p : paths_) ::unlink(p.c_str());
}

std::string OutputFiles::path(const std::string& relative) {
  paths_.push_back((fs::path(dir_) / relative).string());
  return paths_.back();
}

}  // namespace granary::core
