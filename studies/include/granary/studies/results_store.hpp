// The results of a study in SQLite (WAL mode while written): one row per finished trial with its parameters
// and its whole report, and one row per trial, sensor and method with the headline metrics.
// A trial is committed in one transaction, so a killed sweep leaves whole trials only.
#pragma once

#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

struct sqlite3;

namespace granary::studies {

struct StoredResult {
  std::string trial;
  int cell = 0;
  std::uint64_t seed = 0;
  std::string sensor;
  std::string target;
  std::string pair_kind;
  std::string method;
  bool converged = false;
  double rotation_error_deg = 0.0;  // NaN when not finite
  double translation_error_m = 0.0;
  double point_to_plane_error_m = 0.0;
  double time_ms = 0.0;
};

struct StoredTrial {
  std::string trial;
  int cell = 0;
  std::uint64_t seed = 0;
  std::string params;  // JSON object: swept field -> value
  std::string status;  // "ok" or "error"
  std::string error;
  double wall_ms = 0.0;
};

// Readers (summarize, check, merge's inputs) open a store read-only and never change a byte of
// it; a writer (sweep, merge's output) creates the store when missing.
enum class StoreAccess { kReadOnly, kReadWrite };

class ResultsStore {
 public:
  // Opens DIR/results.sqlite. A missing, corrupt, foreign, truncated or locked store is a
  // ConfigError naming the file and what is wrong; a write the disk refuses, a runtime_error.
  ResultsStore(const std::string& path, StoreAccess access);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  const std::string& path() const { return path_; }
  std::string meta(const std::string& key) const;  // "" when absent
  void set_meta(const std::string& key, const std::string& value);

  // The meta fields a sweep writes, checked: a ConfigError naming the file and field otherwise.
  std::size_t trials_total() const;  // 0 when absent
  std::vector<std::string> swept_fields() const;

  std::set<std::string> trial_keys() const;
  std::size_t trial_count() const;
  // Thread-safe; one transaction per trial. A trial already stored is left as it is.
  void add_trial(const StoredTrial& trial, const nlohmann::json& report);

  std::vector<StoredTrial> trials() const;
  std::vector<StoredResult> results() const;
  // The whole report of every trial that finished without an error, with its cell; in cell, seed order.
  std::vector<std::pair<int, nlohmann::json>> reports() const;
  // Folds the write-ahead log back into the one file and leaves WAL mode, so that the store at
  // rest is a single file; throws when the disk refuses. The destructor tries the same quietly.
  void settle();
  // Copies the trials (and their results) of another store that this one lacks; opens that
  // store read-only.
  std::size_t merge_from(const std::string& other_path);

 private:
  void exec(const std::string& sql) const;
  void check_contents() const;
  void check_schema() const;
  std::string path_;
  StoreAccess access_;
  sqlite3* db_ = nullptr;
  mutable std::mutex mutex_;
};

}  // namespace granary::studies
