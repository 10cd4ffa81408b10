#include "sqlite_db.hpp"

#include "demold/error.hpp"

namespace demold {

namespace {
[[noreturn]] void fail(sqlite3* db, const std::string& what) {
  throw Error(ErrorKind::kUnreadableFile,
              what + ": " + (db ? sqlite3_errmsg(db) : "sqlite error"));
}
}  // namespace

SqliteStatement::SqliteStatement(sqlite3* db, const std::string& sql)
    : db_(db) {
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
    fail(db, "cannot prepare '" + sql.substr(0, 60) + "'");
}
SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

SqliteStatement& SqliteStatement::bind(int i, int64_t v) {
  sqlite3_bind_int64(stmt_, i, v);
  return *this;
}
SqliteStatement& SqliteStatement::bind(int i, double v) {
  sqlite3_bind_double(stmt_, i, v);
  return *this;
}
SqliteStatement& SqliteStatement::bind(int i, const std::string& v) {
  sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()),
                    SQLITE_TRANSIENT);
  return *this;
}
SqliteStatement& SqliteStatement::bind_null(int i) {
  sqlite3_bind_null(stmt_, i);
  return *this;
}
SqliteStatement& SqliteStatement::bind_column(int i, const SqliteStatement& row,
                                              int col) {
  sqlite3_bind_value(stmt_, i, sqlite3_column_value(row.stmt_, col));
  return *this;
}
bool SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_, "sqlite step failed");
}
void SqliteStatement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}
int64_t SqliteStatement::column_int(int i) const {
  return sqlite3_column_int64(stmt_, i);
}
double SqliteStatement::column_double(int i) const {
  return sqlite3_column_double(stmt_, i);
}
std::string SqliteStatement::column_text(int i) const {
  const unsigned char* t = sqlite3_column_text(stmt_, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}
int SqliteStatement::column_type(int i) const {
  return sqlite3_column_type(stmt_, i);
}
int SqliteStatement::column_count() const {
  return sqlite3_column_count(stmt_);
}
std::string SqliteStatement::column_name(int i) const {
  return sqlite3_column_name(stmt_, i);
}
bool SqliteStatement::column_is_null(int i) const {
  return sqlite3_column_type(stmt_, i) == SQLITE_NULL;
}

SqliteDb::SqliteDb(const std::string& path) {
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "cannot open";
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error(ErrorKind::kUnreadableFile,
                "cannot open database '" + path + "': " + msg);
  }
  sqlite3_busy_timeout(db_, 30000);
}
SqliteDb::~SqliteDb() { sqlite3_close(db_); }

void SqliteDb::exec(const std::string& sql) {
  char* err = nullptr;
  int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  // Some locks (a journal-mode change, a read upgraded to a write) return
  // BUSY without the busy handler: retry as the handler would, 30 s at most.
  for (int attempt = 0;
       (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) && attempt < 600; ++attempt) {
    sqlite3_free(err);
    err = nullptr;
    sqlite3_sleep(50);
    rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  }
  if (rc != SQLITE_OK) {
    const std::string msg = err ? err : "sqlite error";
    sqlite3_free(err);
    throw Error(ErrorKind::kUnreadableFile, "database: " + msg);
  }
}
int64_t SqliteDb::last_insert_id() const {
  return sqlite3_last_insert_rowid(db_);
}

SqliteTransaction::SqliteTransaction(SqliteDb& db) : db_(db) {
  db_.exec("BEGIN IMMEDIATE");
}
SqliteTransaction::~SqliteTransaction() {
  if (!done_) {
    try {
      db_.exec("ROLLBACK");
    } catch (...) {
    }
  }
}
void SqliteTransaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

void copy_database(sqlite3* from, const std::string& to_path) {
  sqlite3* to = nullptr;
  const auto fail = [&](const std::string& why) {
    const std::string msg = to ? sqlite3_errmsg(to) : why;
    sqlite3_close(to);
    throw Error(ErrorKind::kWriteFailed,
                "cannot write database '" + to_path + "': " + msg);
  };
  if (sqlite3_open(to_path.c_str(), &to) != SQLITE_OK) fail("cannot open");
  sqlite3_backup* backup = sqlite3_backup_init(to, "main", from, "main");
  if (!backup) fail("cannot start the backup");
  int rc;
  do {
    rc = sqlite3_backup_step(backup, -1);
    if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) sqlite3_sleep(50);
  } while (rc == SQLITE_OK || rc == SQLITE_BUSY || rc == SQLITE_LOCKED);
  sqlite3_backup_finish(backup);
  if (rc != SQLITE_DONE) fail("backup failed");
  if (sqlite3_exec(to, "PRAGMA journal_mode=DELETE", nullptr, nullptr,
                   nullptr) != SQLITE_OK)
    fail("cannot set the journal mode");
  sqlite3_close(to);
}

}  // namespace demold
