// The screening results database: schema, rows from analyze reports, the
// resume lookup. Schema documented in README ("Results database").
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sqlite_db.hpp"

namespace demold {

/// Creates the tables if needed (schema version 1), WAL journal.
void create_results_schema(SqliteDb& db);

/// `columns` of `schema`.`table` as a SELECT list, NULL for those it lacks
/// (a database made before they were added).
std::string select_columns(SqliteDb& db, const std::string& schema,
                           const std::string& table,
                           const std::vector<std::string>& columns);

/// Starts a run row; returns its id.
int64_t begin_run(SqliteDb& db, const nlohmann::json& options,
                  const std::string& shard, const std::string& command);
void end_run(SqliteDb& db, int64_t run_id);

/// True when a part row for (path, hash, options) exists.
bool part_done(SqliteDb& db, const std::string& path, const std::string& hash,
               const std::string& options_key);
/// Deletes the rows of (path, options) (for --force).
void forget_part(SqliteDb& db, const std::string& path,
                 const std::string& options_key);

/// What the screener knows about one worker run.
/// What claim_part found.
enum class ClaimResult {
  kClaimed,  ///< this run screens the part
  kDone,     ///< a row for it is in the database already
  kTaken,    ///< another screener holds a live claim on it
};

/// Claims a part for `run_id` in one transaction, so that concurrent
/// screeners of one database screen each part once. A claim lasts
/// `lease_s` seconds, or until its process is seen dead on its own host;
/// record_part drops it. Tests: tests/screen/test_screen.cpp
/// (Screen.ConcurrentScreenersScreenEveryPartOnce).
ClaimResult claim_part(SqliteDb& db, int64_t run_id, const std::string& path,
                       const std::string& hash, const std::string& options_key,
                       double lease_s);

/// Drops every claim of `run_id` (parts it will not finish).
void release_claims(SqliteDb& db, int64_t run_id);

/// The database a screener writes: `out` itself, or a working copy on
/// node-local scratch that is published to `out` as consistent snapshots
/// (copy_database, then an atomic rename) every `snapshot_every` parts and
/// at finish(). A new run resumes from the last snapshot. Tests:
/// tests/screen/test_screen.cpp (Screen.ScratchDatabase*).
class WorkDatabase {
 public:
  /// @param out the results database the user named
  /// @param scratch node-local folder for the working copy ("" = none)
  /// @param snapshot_every parts between two snapshots
  WorkDatabase(const std::string& out, const std::string& scratch,
               int snapshot_every);
  ~WorkDatabase();
  SqliteDb& db() { return *db_; }
  /// Counts a recorded part; publishes a snapshot every `snapshot_every`.
  void part_recorded();
  /// Publishes the last snapshot and removes the working copy.
  void finish();

 private:
  void snapshot();
  std::string out_, work_;
  int every_ = 0, since_snapshot_ = 0;
  std::unique_ptr<SqliteDb> db_;
};

struct PartOutcome {
  std::string path, hash, options_key, direction, mode;
  int exit_code = 0;   ///< the worker's exit status (0 = report present)
  std::string error;   ///< one line when it failed
  double wall_ms = 0;  ///< worker wall time
  double peak_rss_mb = 0;
};

/// Writes the rows of one part in one transaction: a part row per solid
/// (with its faces and features) from `report`, or one error row.
void record_part(SqliteDb& db, int64_t run_id, const PartOutcome& outcome,
                 const nlohmann::json* report);

}  // namespace demold
