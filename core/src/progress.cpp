#include "granary/core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace granary::core {

StageProgress::StageProgress(const ProgressFn& report, std::string stage, std::size_t total)
    : report_(report), stage_(std::move(stage)), total_(total) {
  if (report_) report_(stage_, 0, total_);
}

void StageProgress::tick() {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = std::min(done_ + 1, total_);
  if (report_) report_(stage_, done_, total_);
}

std::string progress_line(const std::string& stage, std::size_t done, std::size_t total, double elapsed_s) {
  const int width = 30;
  const int filled = total > 0 ? static_cast<int>(static_cast<double>(width) * static_cast<double>(done) /
                                                  static_cast<double>(total))
                               : width;
  std::string line = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                     std::string(static_cast<std::size_t>(width - filled), ' ') + "] " + std::to_string(done) + "/" +
                     std::to_string(total) + " " + stage;
  // No rate before the first item: it would be a guess.
  if (done > 0 && elapsed_s > 0.0 && done < total) {
    const double rate = static_cast<double>(done) / elapsed_s;
    char tail[64];
    std::snprintf(tail, sizeof tail, ", %.2f/s, ETA %.0f s", rate, static_cast<double>(total - done) / rate);
    line += tail;
  }
  return line;
}

TerminalProgress::TerminalProgress(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) == 1) {}

TerminalProgress::~TerminalProgress() {
  if (line_open_) std::fputc('\n', stderr);
}

ProgressFn TerminalProgress::callback() {
  if (!enabled_) return {};
  return [this](const std::string& stage, std::size_t done, std::size_t total) { show(stage, done, total); };
}

void TerminalProgress::show(const std::string& stage, std::size_t done, std::size_t total) {
  const auto now = std::chrono::steady_clock::now();
  if (stage != stage_) {
    stage_ = stage;
    stage_start_ = now;
  }
  const double s = std::chrono::duration<double>(now - stage_start_).count();
  // \33[K clears what a longer line of the previous stage left behind.
  line_open_ = done < total;
  std::fprintf(stderr, "\r%s\33[K%s", progress_line(stage, done, total, s).c_str(), line_open_ ? "" : "\n");
  std::fflush(stderr);
}

}  // namespace granary::core
