// Catalogue screening: many parts, each analyzed in its own worker process,
// results kept in an SQLite database that survives crashes and resumes.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "demold/geometry.hpp"

namespace demold {

/// One part to screen.
struct CatalogueEntry {
  std::string path;
  std::string direction;  ///< as given ("+z", "x,y,z", "auto"); "" = default
};

/// Collects the inputs: folders are searched recursively for .step/.stp/
/// .iges/.igs/.brep and meshes .stl/.obj/.ply/.off (any case); any other file
/// is a manifest, one path a line (relative paths are relative to the
/// manifest's folder), optionally followed by whitespace and a direction; '#'
/// starts a comment. Sorted by path, then direction; an entry given twice with
/// the same direction is kept once, with two directions twice. Throws
/// Error(kUnreadableFile) for an input that does not exist.
std::vector<CatalogueEntry> collect_catalogue(
    const std::vector<std::string>& inputs);

/// A stable share of a catalogue: entry e belongs to shard I of N (1-based)
/// when hash(path) mod N == I - 1, so shards do not move when the catalogue
/// grows.
struct Shard {
  int index = 1, count = 1;
};
/// "I/N" → Shard; throws Error(kBadOption) when malformed or out of range.
Shard parse_shard(const std::string& text);
/// The shard from SLURM_ARRAY_TASK_ID (less SLURM_ARRAY_TASK_MIN) and
/// SLURM_ARRAY_TASK_COUNT when set, else 1/1.
Shard shard_from_environment();
bool in_shard(const std::string& path, const Shard& shard);

/// 64-bit FNV-1a of a file's bytes, as 16 hex digits; "" if unreadable.
std::string content_hash(const std::string& path);

struct ScreenParams {
  std::vector<std::string> inputs;
  std::string direction = "+z";  ///< default for entries without one
  /// Passed to `demold analyze --mode` (fast, hybrid or exact); "compare"
  /// screens every part twice, fast and exact. Default fast: screening
  /// favours throughput; hybrid costs up to the exact budgets more.
  std::string mode = "fast";
  std::string out = "results.db";
  int jobs = 0;              ///< worker processes; 0 = the core count
  double timeout_s = 600;    ///< per part, seconds (0 = none)
  double max_memory_mb = 0;  ///< per worker address space (0 = no limit)
  bool force = false;        ///< redo parts already in the database
  Shard shard;
  /// Extra options passed to every analyze run (e.g. "--samples 5000").
  std::vector<std::string> analyze_args;
  std::string export_format;  ///< "", "csv" or "jsonl": also write OUT.EXT
  /// Store a picture of each part in the `image` table (workers run
  /// analyze --png; `demold report --html` shows them). Parts already done
  /// without a picture are analyzed again for their picture alone.
  bool thumbnails = false;
  bool progress_tty = false;  ///< draw a bar (else plain periodic lines)
  /// Node-local folder for the working database ("" = work on `out`
  /// directly). With one, `out` gets a consistent snapshot (SQLite's backup
  /// API, then an atomic rename) every `snapshot_every` parts and at the
  /// end, and a new run resumes from it: a killed shard loses at most one
  /// batch, and `out` may sit on a network filesystem.
  std::string scratch;
  int snapshot_every = 25;  ///< parts between snapshots (with `scratch`)
  std::string self_exe;     ///< the demold executable to run as a worker
  /// Runs a worker's command line (argv[0] first) in a forked copy of the
  /// screener, whose libraries are loaded and file readers initialised
  /// once (warm_up_readers), instead of executing self_exe for every part.
  /// Each part still has a process of its own. Empty: exec self_exe.
  std::function<int(std::vector<std::string>)> run_worker;
};

struct ScreenSummary {
  int total = 0;    ///< entries in this shard
  int skipped = 0;  ///< already in the database (resume)
  int taken = 0;    ///< being screened by another screener of the database
  int ok = 0;       ///< analyzed
  int failed = 0;   ///< error rows written
  int not_run = 0;  ///< left when interrupted
  /// --thumbnails: pictures rendered for parts done before without one
  /// (counted in `skipped` too), and those whose worker failed.
  int pictures_added = 0, pictures_failed = 0;
  bool interrupted = false;
  double wall_s = 0;
};

/// Screens every entry of the shard. Returns what happened; never throws
/// for a bad part (it becomes an error row). Throws Error for a database
/// that cannot be opened.
ScreenSummary screen_catalogue(const ScreenParams& params);

/// Merges the results of shard databases into `out` (created if needed):
/// every part row once (by path, content hash and options), runs kept.
/// Returns the number of part rows added.
int merge_databases(const std::string& out,
                    const std::vector<std::string>& inputs);

/// Writes the part table as CSV or JSON lines.
void export_parts(const std::string& db, const std::string& format,
                  const std::string& out_path);

/// What `demold report` lists.
struct ReportParams {
  int top = 10;  ///< rows of each ranked list, and solids whose faces differ
  /// Order of the ranked solids: "undercut_share" (inaccessible area /
  /// area), "side_cores" or "time" (worker wall time); largest first.
  std::string sort = "undercut_share";
};

/// The text summary of `demold report results.db`: status, side cores, the
/// solids ranked by `params.sort` with their mode, fast against exact and
/// hybrid with the faces that differ per solid, the slowest files and every
/// failed file. Throws Error(kBadOption) for a bad `params`,
/// Error(kUnreadableFile) for a missing database.
std::string screening_report(const std::string& db,
                             const ReportParams& params = {});

}  // namespace demold
