#include "granary/studies/results_store.hpp"

#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "granary/core/config_error.hpp"

namespace granary::studies {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS trials(
  trial TEXT PRIMARY KEY, cell INTEGER NOT NULL, seed INTEGER NOT NULL, params TEXT NOT NULL,
  status TEXT NOT NULL, error TEXT NOT NULL, wall_ms REAL NOT NULL, report TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS results(
  trial TEXT NOT NULL, cell INTEGER NOT NULL, seed INTEGER NOT NULL, sensor TEXT NOT NULL,
  target TEXT NOT NULL, pair_kind TEXT NOT NULL, method TEXT NOT NULL, converged INTEGER NOT NULL,
  rotation_error_deg REAL, translation_error_m REAL, point_to_plane_error_m REAL, time_ms REAL,
  PRIMARY KEY(trial, sensor, method));
)sql";

// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
      throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& text(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& integer(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& real(int i, double v) {
    if (std::isfinite(v))
      sqlite3_bind_double(stmt_, i, v);
    else
      sqlite3_bind_null(stmt_, i);
    return *this;
  }
  bool step() {  // true while rows come
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db_));
  }
  std::string column_text(int i) const {
    const auto* t = sqlite3_column_text(stmt_, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::int64_t column_int(int i) const { return sqlite3_column_int64(stmt_, i); }
  double column_real(int i) const {
    return sqlite3_column_type(stmt_, i) == SQLITE_NULL ? std::numeric_limits<double>::quiet_NaN()
                                                        : sqlite3_column_double(stmt_, i);
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

double number_of(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

ResultsStore::ResultsStore(const std::string& path, bool create) : path_(path) {
  if (!create && !std::filesystem::is_regular_file(path)) throw core::ConfigError(path, 0, "", "no results store here");
  const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_FULLMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "cannot open";
    sqlite3_close(db_);
    db_ = nullptr;
    throw core::ConfigError(path, 0, "", "cannot open the results store: " + message);
  }
  sqlite3_busy_timeout(db_, 10000);
  try {
    exec("PRAGMA journal_mode=WAL;");
    exec("PRAGMA synchronous=NORMAL;");
    exec(kSchema);
  } catch (const std::exception& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw core::ConfigError(path, 0, "", std::string("not a granary results store (") + e.what() + ")");
  }
}

ResultsStore::~ResultsStore() { sqlite3_close(db_); }

void ResultsStore::exec(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "error";
    sqlite3_free(error);
    throw std::runtime_error("sqlite: " + message);
  }
}

std::string ResultsStore::meta(const std::string& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "SELECT value FROM meta WHERE key = ?1");
  s.text(1, key);
  return s.step() ? s.column_text(0) : "";
}

void ResultsStore::set_meta(const std::string& key, const std::string& value) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES (?1, ?2)");
  s.text(1, key).text(2, value).step();
}

std::set<std::string> ResultsStore::trial_keys() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::set<std::string> keys;
  Statement s(db_, "SELECT trial FROM trials");
  while (s.step()) keys.insert(s.column_text(0));
  return keys;
}

std::size_t ResultsStore::trial_count() const { return trial_keys().size(); }

void ResultsStore::add_trial(const StoredTrial& t, const nlohmann::json& report) {
  std::lock_guard<std::mutex> lock(mutex_);
  exec("BEGIN IMMEDIATE;");
  try {
    Statement trial(db_,
                    "INSERT OR IGNORE INTO trials(trial, cell, seed, params, status, error, wall_ms, report) "
                    "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    trial.text(1, t.trial).integer(2, t.cell).integer(3, static_cast<std::int64_t>(t.seed)).text(4, t.params);
    trial.text(5, t.status).text(6, t.error).real(7, t.wall_ms).text(8, report.is_null() ? "{}" : report.dump());
    trial.step();
    const bool added = sqlite3_changes(db_) > 0;  // else the trial was already stored: keep its results too
    if (added && report.contains("results")) {
      for (const auto& r : report["results"]) {
        Statement row(db_,
                      "INSERT OR IGNORE INTO results(trial, cell, seed, sensor, target, pair_kind, method, converged, "
                      "rotation_error_deg, translation_error_m, point_to_plane_error_m, time_ms) "
                      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)");
        row.text(1, t.trial).integer(2, t.cell).integer(3, static_cast<std::int64_t>(t.seed));
        row.text(4, r.value("sensor", "")).text(5, r.value("target", "")).text(6, r.value("pair_kind", ""));
        row.text(7, r.value("method", "")).integer(8, r.value("converged", false) ? 1 : 0);
        row.real(9, number_of(r, "rotation_error_deg")).real(10, number_of(r, "translation_error_m"));
        row.real(11, number_of(r, "point_to_plane_error_m")).real(12, number_of(r, "time_ms"));
        row.step();
      }
    }
    exec("COMMIT;");
  } catch (...) {
    exec("ROLLBACK;");
    throw;
  }
}

std::vector<StoredTrial> ResultsStore::trials() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<StoredTrial> out;
  Statement s(db_, "SELECT trial, cell, seed, params, status, error, wall_ms FROM trials ORDER BY cell, seed");
  while (s.step()) {
    out.push_back({s.column_text(0), static_cast<int>(s.column_int(1)), static_cast<std::uint64_t>(s.column_int(2)),
                   s.column_text(3), s.column_text(4), s.column_text(5), s.column_real(6)});
  }
  return out;
}

std::vector<StoredResult> ResultsStore::results() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<StoredResult> out;
  Statement s(db_,
              "SELECT trial, cell, seed, sensor, target, pair_kind, method, converged, rotation_error_deg, "
              "translation_error_m, point_to_plane_error_m, time_ms FROM results ORDER BY cell, seed, sensor, method");
  while (s.step()) {
    StoredResult r;
    r.trial = s.column_text(0);
    r.cell = static_cast<int>(s.column_int(1));
    r.seed = static_cast<std::uint64_t>(s.column_int(2));
    r.sensor = s.column_text(3);
    r.target = s.column_text(4);
    r.pair_kind = s.column_text(5);
    r.method = s.column_text(6);
    r.converged = s.column_int(7) != 0;
    r.rotation_error_deg = s.column_real(8);
    r.translation_error_m = s.column_real(9);
    r.point_to_plane_error_m = s.column_real(10);
    r.time_ms = s.column_real(11);
    out.push_back(r);
  }
  return out;
}

std::size_t ResultsStore::merge_from(const std::string& other_path) {
  if (!std::filesystem::is_regular_file(other_path))
    throw core::ConfigError(other_path, 0, "", "no results store here");
  const std::size_t before = trial_count();
  std::lock_guard<std::mutex> lock(mutex_);
  {
    Statement attach(db_, "ATTACH DATABASE ?1 AS other");
    attach.text(1, other_path).step();
  }
  try {
    exec("BEGIN IMMEDIATE;");
    // Results first, of the trials new here only: a trial kept from this store keeps its own.
    exec(
        "INSERT OR IGNORE INTO results SELECT * FROM other.results "
        "WHERE trial NOT IN (SELECT trial FROM main.trials);");
    exec("INSERT OR IGNORE INTO trials SELECT * FROM other.trials;");
    exec("INSERT OR IGNORE INTO meta SELECT * FROM other.meta;");
    exec("COMMIT;");
  } catch (const std::exception& e) {
    exec("ROLLBACK;");
    exec("DETACH DATABASE other;");
    throw core::ConfigError(other_path, 0, "", std::string("cannot merge: ") + e.what());
  }
  exec("DETACH DATABASE other;");
  Statement count(db_, "SELECT COUNT(*) FROM trials");
  count.step();
  return static_cast<std::size_t>(count.column_int(0)) - before;
}

}  // namespace granary::studies
