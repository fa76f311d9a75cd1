#include "granary/studies/results_store.hpp"

#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "granary/core/config_error.hpp"
#include "store_statement.hpp"

namespace granary::studies {
namespace {

using detail::Statement;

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

// SQLite reads a truncated file as a corrupt one; its header says how long the file must be.
void check_not_truncated(const std::string& path) {
  unsigned char h[100] = {};
  std::FILE* f = std::fopen(path.c_str(), "rb");
  const std::size_t n = f ? std::fread(h, 1, sizeof h, f) : 0;
  if (f) std::fclose(f);
  if (n < sizeof h || std::memcmp(h, "SQLite format 3", 16) != 0) return;  // not SQLite: said when opened
  const auto be32 = [&](int i) {
    return std::uint32_t(h[i]) << 24 | std::uint32_t(h[i + 1]) << 16 | h[i + 2] << 8 | h[i + 3];
  };
  const std::uint64_t page = h[16] == 0 && h[17] == 1 ? 65536 : (std::uint64_t(h[16]) << 8 | h[17]);
  const bool count_valid = be32(24) == be32(92);  // the header's page count is trusted only then
  const std::uint64_t expected = page * be32(28);
  const std::uint64_t size = std::filesystem::file_size(path);
  if (count_valid && size < expected) {
    throw core::ConfigError(
        path, 0, "",
        "the results store is truncated (" + std::to_string(size) + " of " + std::to_string(expected) + " bytes)");
  }
}

// SQLite URIs reserve these; a path holding them must be escaped to name the same file.
std::string uri_of(const std::string& path) {
  std::string uri = "file:";
  for (char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(c));
      uri += hex;
    } else {
      uri += c;
    }
  }
  return uri;
}

double number_of(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

ResultsStore::ResultsStore(const std::string& path, StoreAccess access) : path_(path), access_(access) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool exists = fs::is_regular_file(path, ec);
  if (access == StoreAccess::kReadOnly && !exists) throw core::ConfigError(path, 0, "", "no results store here");
  if (exists) check_not_truncated(path);
  // Readers never write: no schema, no journal switch, and a read-only file is readable.
  const int flags =
      (access == StoreAccess::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
      SQLITE_OPEN_FULLMUTEX | SQLITE_OPEN_URI;
  const int rc = sqlite3_open_v2(uri_of(path).c_str(), &db_, flags, nullptr);
  try {
    if (rc != SQLITE_OK) detail::throw_store_error(path, db_, rc);
    sqlite3_busy_timeout(db_, 2000);
    if (exists) check_contents();
    if (access == StoreAccess::kReadWrite) {
      exec("PRAGMA journal_mode=WAL;");
      exec("PRAGMA synchronous=NORMAL;");
      if (!exists) exec(kSchema);
    }
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    // A store this call began and could not finish is no store: leave no file behind.
    if (!exists && access == StoreAccess::kReadWrite) {
      for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix, ec);
    }
    throw;
  }
}

ResultsStore::~ResultsStore() {
  // At rest a store is one file again, so that readers need no -wal or -shm beside it.
  if (access_ == StoreAccess::kReadWrite) sqlite3_exec(db_, "PRAGMA journal_mode=DELETE;", nullptr, nullptr, nullptr);
  sqlite3_close(db_);
}

// Before a writer changes a byte: a store that is not whole is refused as it is.
void ResultsStore::check_contents() const {
  check_schema();
  trials_total();
  swept_fields();
  if (access_ == StoreAccess::kReadOnly) return;  // a reader meets any damage where it reads
  Statement check(db_, path_, "PRAGMA quick_check;");
  if (!check.step() || check.column_text(0) != "ok")
    throw core::ConfigError(path_, 0, "", "the results store is corrupt");
}

void ResultsStore::check_schema() const {
  Statement tables(db_, path_,
                   "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name IN ('meta', 'trials', 'results')");
  tables.step();
  if (tables.column_int(0) != 3)
    throw core::ConfigError(path_, 0, "", "not a granary results store (no meta, trials and results tables)");
  // Each query this store runs, prepared once: a table without granary's columns fails here.
  Statement(db_, path_, "SELECT key, value FROM meta LIMIT 0");
  Statement(db_, path_, "SELECT trial, cell, seed, params, status, error, wall_ms, report FROM trials LIMIT 0");
  Statement(db_, path_,
            "SELECT trial, cell, seed, sensor, target, pair_kind, method, converged, rotation_error_deg, "
            "translation_error_m, point_to_plane_error_m, time_ms FROM results LIMIT 0");
}

void ResultsStore::exec(const std::string& sql) const { detail::exec(db_, path_, sql); }

void ResultsStore::settle() {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement mode(db_, path_, "PRAGMA journal_mode=DELETE;");
  if (!mode.step() || mode.column_text(0) != "delete")
    throw std::runtime_error(path_ + ": cannot write the results store (its write-ahead log did not fold back)");
}

std::string ResultsStore::meta(const std::string& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, path_, "SELECT value FROM meta WHERE key = ?1");
  s.text(1, key);
  return s.step() ? s.column_text(0) : "";
}

void ResultsStore::set_meta(const std::string& key, const std::string& value) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, path_, "INSERT OR REPLACE INTO meta(key, value) VALUES (?1, ?2)");
  s.text(1, key).text(2, value).step();
}

std::size_t ResultsStore::trials_total() const {
  const std::string total = meta("trials_total");
  if (total.size() > 18 || total.find_first_not_of("0123456789") != std::string::npos)
    throw core::ConfigError(path_, 0, "meta.trials_total", "expected a count of trials, got '" + total + "'");
  return total.empty() ? 0 : std::stoul(total);
}

std::vector<std::string> ResultsStore::swept_fields() const {
  const std::string text = meta("swept_fields");
  const auto fields = nlohmann::json::parse(text.empty() ? "[]" : text, nullptr, false);
  std::vector<std::string> out;
  for (const auto& f : fields.is_array() ? fields : nlohmann::json::array({nullptr})) {
    if (!f.is_string()) throw core::ConfigError(path_, 0, "meta.swept_fields", "expected a JSON list of field names");
    out.push_back(f.get<std::string>());
  }
  return out;
}

std::set<std::string> ResultsStore::trial_keys() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::set<std::string> keys;
  Statement s(db_, path_, "SELECT trial FROM trials");
  while (s.step()) keys.insert(s.column_text(0));
  return keys;
}

std::size_t ResultsStore::trial_count() const { return trial_keys().size(); }

void ResultsStore::add_trial(const StoredTrial& t, const nlohmann::json& report) {
  std::lock_guard<std::mutex> lock(mutex_);
  exec("BEGIN IMMEDIATE;");
  try {
    Statement trial(db_, path_,
                    "INSERT OR IGNORE INTO trials(trial, cell, seed, params, status, error, wall_ms, report) "
                    "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    trial.text(1, t.trial).integer(2, t.cell).integer(3, static_cast<std::int64_t>(t.seed)).text(4, t.params);
    trial.text(5, t.status).text(6, t.error).real(7, t.wall_ms).text(8, report.is_null() ? "{}" : report.dump());
    trial.step();
    const bool added = sqlite3_changes(db_) > 0;  // else the trial was already stored: keep its results too
    if (added && report.contains("results")) {
      for (const auto& r : report["results"]) {
        Statement row(db_, path_,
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
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<StoredTrial> ResultsStore::trials() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<StoredTrial> out;
  Statement s(db_, path_, "SELECT trial, cell, seed, params, status, error, wall_ms FROM trials ORDER BY cell, seed");
  while (s.step()) {
    out.push_back({s.column_text(0), static_cast<int>(s.column_int(1)), static_cast<std::uint64_t>(s.column_int(2)),
                   s.column_text(3), s.column_text(4), s.column_text(5), s.column_real(6)});
  }
  return out;
}

std::vector<std::pair<int, nlohmann::json>> ResultsStore::reports() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::pair<int, nlohmann::json>> out;
  Statement s(db_, path_, "SELECT cell, report FROM trials WHERE status = 'ok' ORDER BY cell, seed");
  while (s.step()) out.emplace_back(static_cast<int>(s.column_int(0)), nlohmann::json::parse(s.column_text(1)));
  return out;
}

std::vector<StoredResult> ResultsStore::results() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<StoredResult> out;
  Statement s(db_, path_,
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
  { const ResultsStore other(other_path, StoreAccess::kReadOnly); }  // a granary store, or a clear error now
  const std::size_t before = trial_count();
  std::lock_guard<std::mutex> lock(mutex_);
  {
    Statement attach(db_, path_, "ATTACH DATABASE ?1 AS other");
    attach.text(1, uri_of(other_path) + "?mode=ro").step();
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
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    sqlite3_exec(db_, "DETACH DATABASE other;", nullptr, nullptr, nullptr);
    throw;
  }
  exec("DETACH DATABASE other;");
  Statement count(db_, path_, "SELECT COUNT(*) FROM trials");
  count.step();
  return static_cast<std::size_t>(count.column_int(0)) - before;
}

}  // namespace granary::studies
