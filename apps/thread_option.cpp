#include "thread_option.hpp"

#include "granary/core/config_error.hpp"

namespace granary::apps {

void add_threads_option(CLI::App* cmd, int& threads) {
  cmd->add_option("--threads", threads, "threads to use (0: every core); results do not depend on it")
      ->capture_default_str();
}

std::unique_ptr<tbb::global_control> limit_threads(int threads) {
  if (threads < 0 || threads > kMaxThreads) {
    throw core::ConfigError("--threads", 0, "",
                            "expected a count from 1 to " + std::to_string(kMaxThreads) + ", or 0 for every core");
  }
  if (threads == 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               static_cast<std::size_t>(threads));
}

}  // namespace granary::apps
