// The screening results database: schema, rows from analyze reports, the
// resume lookup. Schema documented in README ("Results database").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sqlite_db.hpp"

namespace demold {

/// Creates the tables if needed (schema version 1), WAL journal.
void create_results_schema(SqliteDb& db);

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
/// record_part drops it. Tests: tests/src/test_screen.cpp
/// (Screen.ConcurrentScreenersScreenEveryPartOnce).
ClaimResult claim_part(SqliteDb& db, int64_t run_id, const std::string& path,
                       const std::string& hash, const std::string& options_key,
                       double lease_s);

/// Drops every claim of `run_id` (parts it will not finish).
void release_claims(SqliteDb& db, int64_t run_id);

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
