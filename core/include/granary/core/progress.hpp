// How far a long computation is: the stage it is in and how many of the stage's items are done.
// A run, a registration of the star and a sweep report through a ProgressFn; what shows it (a
// terminal line, a test's record) is the caller's choice.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

namespace granary::core {

// Called with done = 0 when a stage starts and once for each item finished. Never called
// concurrently, though the items may finish on any thread.
using ProgressFn = std::function<void(const std::string& stage, std::size_t done, std::size_t total)>;

// Counts one stage's finished items and reports each to a ProgressFn (which may be empty).
// tick() is safe from any thread; reports are serialised and `done` only grows.
class StageProgress {
 public:
  StageProgress(const ProgressFn& report, std::string stage, std::size_t total);
  void tick();

 private:
  ProgressFn report_;
  std::string stage_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::mutex mutex_;
};

// "[#####     ] 3/12 registrations, 1.50/s, ETA 6 s": one stage's line of a terminal display.
std::string progress_line(const std::string& stage, std::size_t done, std::size_t total, double elapsed_s);

// A ProgressFn that keeps one line of stderr up to date, when stderr is a terminal and `enabled`
// (false for --quiet); otherwise it prints nothing, so logs and pipes stay clean.
class TerminalProgress {
 public:
  explicit TerminalProgress(bool enabled);
  ~TerminalProgress();  // ends a line left open (an error's line then starts on its own)
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;
  ProgressFn callback();

 private:
  void show(const std::string& stage, std::size_t done, std::size_t total);

  bool enabled_;
  bool line_open_ = false;
  std::string stage_;
  std::chrono::steady_clock::time_point stage_start_;
};

}  // namespace granary::core
