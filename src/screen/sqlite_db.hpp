// A thin RAII wrapper over the SQLite C API: what the results database
// needs, nothing more.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <vector>

namespace demold {

class SqliteStatement {
 public:
  SqliteStatement(sqlite3* db, const std::string& sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  // Binders are 1-based, like SQLite's.
  SqliteStatement& bind(int i, int64_t v);
  SqliteStatement& bind(int i, double v);
  SqliteStatement& bind(int i, const std::string& v);
  SqliteStatement& bind_null(int i);
  /// Binds column `col` of `row`'s current row, type and all.
  SqliteStatement& bind_column(int i, const SqliteStatement& row, int col);
  /// Steps once: true while a row is available, false when done.
  bool step();
  void reset();  ///< reset and clear bindings, for the next row
  int64_t column_int(int i) const;
  double column_double(int i) const;
  std::string column_text(int i) const;
  bool column_is_null(int i) const;
  int column_type(int i) const;  ///< SQLITE_INTEGER, SQLITE_FLOAT, ...
  int column_count() const;
  std::string column_name(int i) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

class SqliteDb {
 public:
  /// Opens (creating) `path`. Throws Error(kUnreadableFile) on failure.
  explicit SqliteDb(const std::string& path);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  void exec(const std::string& sql);
  int64_t last_insert_id() const;
  sqlite3* handle() const { return db_; }

 private:
  sqlite3* db_ = nullptr;
};

/// BEGIN IMMEDIATE ... COMMIT, rolled back if not committed.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteDb& db);
  ~SqliteTransaction();
  void commit();

 private:
  SqliteDb& db_;
  bool done_ = false;
};

/// Copies the database `from` (an open connection) into the file `to_path`
/// with SQLite's online backup API, a consistent snapshot even while other
/// connections write. The copy uses a rollback journal (no WAL), which is
/// safe on network filesystems. Throws Error(kWriteFailed).
void copy_database(sqlite3* from, const std::string& to_path);

}  // namespace demold
