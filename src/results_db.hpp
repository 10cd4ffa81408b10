// The screening results database: schema, rows from analyze reports, the
// resume lookup. Schema documented in README ("Results database").
#pragma once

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
