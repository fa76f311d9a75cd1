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
  return (p.parent_path() /
          ("." + p.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)))
      .string();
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
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw ConfigError(option, 0, "", "expected a directory, '" + dir + "' is a file");
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError(option, 0, "", "cannot create the directory '" + dir + "': " + ec.message());
  const std::string probe = temp_path_for((fs::path(dir) / "probe").string());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw ConfigError(option, 0, "",
                      "expected a writable directory, '" + dir + "' is not (" + std::strerror(errno) + ")");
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
