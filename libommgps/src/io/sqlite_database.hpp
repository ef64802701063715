#pragma once
// A GeoPackage opened with SQLite itself, for the writers that bypass OGR's row path (the
// packed R-tree, the row writer). Every failure throws std::runtime_error naming the file,
// what the connection is for and the statement.

#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ommgps::io {

// "name" with embedded quotes doubled: an SQL identifier.
std::string quotedIdentifier(const std::string& identifier);

class Database {
 public:
  // purpose: what the connection does, e.g. "spatial index"; it prefixes every error.
  Database(const std::string& path, std::string purpose);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const std::string& sql);
  [[noreturn]] void fail(const std::string& what) const;
  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }
  const std::string& purpose() const { return purpose_; }

 private:
  std::string path_;
  std::string purpose_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Database& db, const std::string& sql);
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  bool step();  // true while rows come
  void run() {  // one insert: step, then ready for the next bindings
    step();
    sqlite3_reset(s_);
  }
  void bind(int i, std::int64_t v) { sqlite3_bind_int64(s_, i, v); }
  void bind(int i, double v) { sqlite3_bind_double(s_, i, v); }
  void bind(int i, const std::string& text) {
    sqlite3_bind_text(s_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  }
  void bind(int i, const std::vector<unsigned char>& blob) {
    sqlite3_bind_blob(s_, i, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
  }
  void bindNull(int i) { sqlite3_bind_null(s_, i); }
  sqlite3_stmt* handle() const { return s_; }
  const std::string& sql() const { return sql_; }

 private:
  Database& db_;
  std::string sql_;
  sqlite3_stmt* s_ = nullptr;
};

}  // namespace ommgps::io
