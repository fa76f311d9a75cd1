#include "granary/studies/store_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "granary/core/config_error.hpp"

namespace granary::studies {

StoreLock::StoreLock(const std::string& dir) {
  namespace fs = std::filesystem;
  const std::string store = (fs::path(dir) / "results.sqlite").string();
  // The lock file stays: unlinking it on release would let a later writer lock a new file while
  // an earlier one still holds the old.
  const std::string path = store + ".lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot create the lock file (" + std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char owner[32] = {};
    const ssize_t n = ::pread(fd_, owner, sizeof owner - 1, 0);
    ::close(fd_);
    const std::string pid = n > 0 ? std::string(owner, static_cast<std::size_t>(n)) : "unknown";
    throw core::ConfigError(
        store, 0, "",
        "is being written by another granary process (pid " + pid + "); wait for it to end, or choose another --out");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    ::close(fd_);
    throw std::runtime_error(path + ": cannot write the lock file (" + std::strerror(errno) + ")");
  }
}

StoreLock::~StoreLock() { ::close(fd_); }

}  // namespace granary::studies
