// A prepared SQLite statement of a results store, and what SQLite's failures mean in granary's
// words: every error names the store's file and says what is wrong with it, in one line.
#pragma once

#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "granary/core/config_error.hpp"

namespace granary::studies::detail {

// Corrupt, foreign, truncated or locked stores are invalid input (ConfigError, exit 2); a write
// the disk refused is a failure of this run (std::runtime_error, exit 1).
[[noreturn]] inline void throw_store_error(const std::string& path, sqlite3* db, int rc) {
  const int extended = db != nullptr ? sqlite3_extended_errcode(db) : rc;
  switch (rc & 0xff) {
    case SQLITE_NOTADB:
      throw core::ConfigError(path, 0, "", "not a granary results store (not an SQLite database)");
    case SQLITE_CORRUPT:
      throw core::ConfigError(path, 0, "", "the results store is corrupt");
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      throw core::ConfigError(path, 0, "", "the results store is locked by another process");
    case SQLITE_READONLY:
      throw core::ConfigError(path, 0, "", "the results store is read-only");
    case SQLITE_CANTOPEN:
      throw core::ConfigError(path, 0, "", "cannot open the results store");
    case SQLITE_FULL:
      throw std::runtime_error(path + ": cannot write the results store (the disk is full)");
    case SQLITE_IOERR:
      if (extended == SQLITE_IOERR_SHORT_READ) throw core::ConfigError(path, 0, "", "the results store is truncated");
      throw std::runtime_error(path + ": cannot read or write the results store (I/O error)");
    default:
      throw std::runtime_error(path + ": results store: " + sqlite3_errstr(rc));
  }
}

inline void exec(sqlite3* db, const std::string& path, const std::string& sql) {
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) throw_store_error(path, db, rc);
}

// Finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& path, const std::string& sql) : db_(db), path_(path) {
    const int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr);
    if (rc != SQLITE_OK) {
      sqlite3_finalize(stmt_);
      // A store whose tables lack granary's columns prepares with SQLITE_ERROR: it is not ours.
      if (rc == SQLITE_ERROR) throw core::ConfigError(path, 0, "", "not a granary results store (unknown tables)");
      throw_store_error(path, db, rc);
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
    throw_store_error(path_, db_, rc);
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
  std::string path_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace granary::studies::detail
