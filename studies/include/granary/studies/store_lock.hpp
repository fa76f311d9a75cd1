// The one writer of a sweep directory: an exclusive lock on DIR/results.sqlite.lock, held for as
// long as the object lives, with the owner's PID in the file for the message of whoever is refused.
#pragma once

#include <string>

namespace granary::studies {

class StoreLock {
 public:
  // Throws ConfigError naming the store and the owner's PID when another process holds the lock.
  // The kernel drops the lock of a process that dies, so a killed sweep's store can be resumed.
  explicit StoreLock(const std::string& dir);
  ~StoreLock();
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace granary::studies
