// What every fuzz target shares: the fuzzer's bytes as a file (granary's readers take paths, as
// the command line does) and the rule of what counts as a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "granary/core/config_error.hpp"
#include "granary/scenes/mesh_file.hpp"

namespace granary::fuzz {

// A directory of this process's own (libFuzzer's -jobs run several processes side by side),
// in memory when the machine has /dev/shm, so that an iteration costs no disk write.
inline std::filesystem::path fuzz_directory() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    std::filesystem::path d = base / ("granary-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Writes the input to FILE_NAME in fuzz_directory() and returns its path.
inline std::string write_fuzz_file(const std::uint8_t* data, std::size_t size, const std::string& file_name) {
  const std::filesystem::path path = fuzz_directory() / file_name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

// Runs READ on the input. Refusing the input the way the command line reports it (exit code 2:
// ConfigError, SceneFileError) is a pass; any other exception escapes and libFuzzer reports it
// as a crash, as are signals, sanitizer reports, leaks, timeouts and allocations past the limit.
template <typename Read>
void read_or_refuse(Read&& read) {
  try {
    read();
  } catch (const core::ConfigError&) {
  } catch (const scenes::SceneFileError&) {
  }
}

}  // namespace granary::fuzz
