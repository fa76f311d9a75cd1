// The --threads option of the commands that run registrations: how many threads TBB may use.
// Results do not depend on it (docs/cli.md).
#pragma once

#include <tbb/global_control.h>
#include <CLI/CLI.hpp>

#include <memory>

namespace granary::apps {

// More threads than any machine granary runs on: a typo, refused (docs/limits.md).
constexpr int kMaxThreads = 1024;

// Adds `--threads N` (default 0: every core) to cmd, read into threads.
void add_threads_option(CLI::App* cmd, int& threads);

// The limit for the command's lifetime; nullptr for 0 (every core). Throws core::ConfigError
// for a negative count or one above kMaxThreads.
std::unique_ptr<tbb::global_control> limit_threads(int threads);

}  // namespace granary::apps
