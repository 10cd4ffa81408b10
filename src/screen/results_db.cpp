#include "results_db.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <ctime>
#include <filesystem>

#include "demold/error.hpp"
#include "demold/exit_code.hpp"

namespace demold {
namespace {

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string str(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>()
                                               : std::string();
}

double num(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0;
}

// The solid's one side-core count (side_core_count in analyze.hpp: the
// report's summary.side_cores); older reports without it: their features
// with side_core, else their groups of side-core faces.
int64_t side_core_count(const nlohmann::json& solid) {
  const auto& s = solid["summary"];
  if (s.contains("side_cores") && s["side_cores"].is_number())
    return s["side_cores"].get<int64_t>();
  if (solid.contains("features") && solid["features"].is_array()) {
    int64_t n = 0;
    for (const auto& f : solid["features"]) n += f.value("side_core", false);
    return n;
  }
  return s.contains("side_core_groups") && s["side_core_groups"].is_number()
             ? s["side_core_groups"].get<int64_t>()
             : -1;
}

bool has_column(SqliteDb& db, const std::string& schema,
                const std::string& table, const std::string& column) {
  SqliteStatement st(db.handle(),
                     "PRAGMA " + schema + ".table_info(" + table + ")");
  while (st.step())
    if (st.column_text(1) == column) return true;
  return false;
}

// Columns added after schema version 1's first release: databases made
// before them get them (null in their old rows).
struct AddedColumn {
  const char* table;
  const char* column;
  const char* type;
};
constexpr AddedColumn kAddedColumns[] = {
    {"part", "side_actions", "TEXT"},
    {"part", "parting_loops", "INTEGER"},
    {"face", "draft_min_deg", "REAL"},
    {"face", "draft_max_deg", "REAL"},
    {"face", "draft_class", "TEXT"},
    {"feature", "side_action", "TEXT"},
    {"feature", "side_action_stroke", "REAL"},
    // Every stage of the report's timings_ms (the file's, like read_ms to
    // total_ms), and the solid's own total (bvh to features of this row).
    {"part", "sample_ms", "REAL"},
    {"part", "graph_ms", "REAL"},
    {"part", "direction_ms", "REAL"},
    {"part", "bvh_ms", "REAL"},
    {"part", "classify_ms", "REAL"},
    {"part", "exact_ms", "REAL"},
    {"part", "features_ms", "REAL"},
    {"part", "solid_ms", "REAL"},
    {"part", "startup_ms", "REAL"},
};

}  // namespace

std::string select_columns(SqliteDb& db, const std::string& schema,
                           const std::string& table,
                           const std::vector<std::string>& columns) {
  std::string out;
  for (const std::string& c : columns) {
    if (!out.empty()) out += ", ";
    out += has_column(db, schema, table, c) ? c : "NULL";
  }
  return out;
}

void create_results_schema(SqliteDb& db) {
  db.exec("PRAGMA journal_mode=WAL");
  db.exec("PRAGMA synchronous=NORMAL");
  // One transaction under the write lock: concurrent screeners of a new
  // database create its tables and add missing columns one after another.
  SqliteTransaction tx(db);
  db.exec(R"sql(
CREATE TABLE IF NOT EXISTS run (
  id INTEGER PRIMARY KEY,
  started TEXT, finished TEXT, version TEXT, host TEXT,
  options TEXT, shard TEXT, command TEXT);
CREATE TABLE IF NOT EXISTS part (
  id INTEGER PRIMARY KEY,
  run_id INTEGER REFERENCES run(id),
  path TEXT NOT NULL, content_hash TEXT NOT NULL, options_key TEXT NOT NULL,
  solid_index INTEGER,
  status TEXT NOT NULL,
  error_code INTEGER, error TEXT,
  direction TEXT, mode TEXT,
  faces INTEGER, undercut_faces INTEGER,
  undercut_area_share REAL, side_core_area_share REAL,
  side_cores INTEGER, release_directions TEXT, ambiguous_faces INTEGER,
  read_ms REAL, heal_ms REAL, tessellate_ms REAL, rays_ms REAL,
  total_ms REAL, wall_ms REAL, peak_rss_mb REAL, finished_at TEXT);
CREATE INDEX IF NOT EXISTS part_key ON part(path, content_hash, options_key);
CREATE TABLE IF NOT EXISTS face (
  part_id INTEGER REFERENCES part(id), face_id INTEGER,
  surface TEXT, area REAL, orientation TEXT, access TEXT,
  inaccessible_type INTEGER, boundary TEXT, accessible_fraction REAL,
  element TEXT, source TEXT, ambiguous INTEGER, feature INTEGER,
  PRIMARY KEY (part_id, face_id));
CREATE TABLE IF NOT EXISTS claim (
  path TEXT NOT NULL, content_hash TEXT NOT NULL, options_key TEXT NOT NULL,
  run_id INTEGER, host TEXT, pid INTEGER, expires REAL,
  PRIMARY KEY (path, content_hash, options_key));
CREATE TABLE IF NOT EXISTS feature (
  part_id INTEGER REFERENCES part(id), feature_id INTEGER,
  type TEXT, faces TEXT, release_direction TEXT, verified INTEGER,
  stroke REAL, projected_area REAL,
  PRIMARY KEY (part_id, feature_id));
)sql");
  for (const AddedColumn& a : kAddedColumns)
    if (!has_column(db, "main", a.table, a.column))
      db.exec(std::string("ALTER TABLE ") + a.table + " ADD COLUMN " +
              a.column + " " + a.type);
  tx.commit();
}

int64_t begin_run(SqliteDb& db, const nlohmann::json& options,
                  const std::string& shard, const std::string& command) {
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  SqliteStatement st(db.handle(),
                     "INSERT INTO run (started, version, host, options, "
                     "shard, command) VALUES (?, ?, ?, ?, ?, ?)");
  st.bind(1, now_iso())
      .bind(2, std::string("demold 0.1.0"))
      .bind(3, std::string(host))
      .bind(4, options.dump())
      .bind(5, shard)
      .bind(6, command);
  st.step();
  return db.last_insert_id();
}

void end_run(SqliteDb& db, int64_t run_id) {
  SqliteStatement st(db.handle(), "UPDATE run SET finished = ? WHERE id = ?");
  st.bind(1, now_iso()).bind(2, run_id);
  st.step();
}

bool part_done(SqliteDb& db, const std::string& path, const std::string& hash,
               const std::string& options_key) {
  SqliteStatement st(db.handle(),
                     "SELECT 1 FROM part WHERE path = ? AND content_hash = ? "
                     "AND options_key = ? LIMIT 1");
  st.bind(1, path).bind(2, hash).bind(3, options_key);
  return st.step();
}

void forget_part(SqliteDb& db, const std::string& path,
                 const std::string& options_key) {
  SqliteTransaction tx(db);
  for (const char* table : {"face", "feature"}) {
    SqliteStatement st(db.handle(),
                       std::string("DELETE FROM ") + table +
                           " WHERE part_id IN (SELECT id FROM part WHERE "
                           "path = ? AND options_key = ?)");
    st.bind(1, path).bind(2, options_key);
    st.step();
  }
  SqliteStatement st(db.handle(),
                     "DELETE FROM part WHERE path = ? AND options_key = ?");
  st.bind(1, path).bind(2, options_key);
  st.step();
  tx.commit();
}

namespace {

std::string host_name() {
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  return host;
}

double unix_seconds() {
  return std::chrono::duration<double>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// A claim is stale when its lease ran out, or when it was made on this host
// by a process that no longer runs.
bool claim_is_stale(const std::string& host, int64_t pid, double expires) {
  if (expires < unix_seconds()) return true;
  if (host != host_name()) return false;
  return kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

void drop_claim(SqliteDb& db, const PartOutcome& o) {
  SqliteStatement st(db.handle(),
                     "DELETE FROM claim WHERE path = ? AND content_hash = ? "
                     "AND options_key = ?");
  st.bind(1, o.path).bind(2, o.hash).bind(3, o.options_key);
  st.step();
}

}  // namespace

ClaimResult claim_part(SqliteDb& db, int64_t run_id, const std::string& path,
                       const std::string& hash, const std::string& options_key,
                       double lease_s) {
  SqliteTransaction tx(db);
  if (part_done(db, path, hash, options_key)) return ClaimResult::kDone;
  {
    SqliteStatement st(db.handle(),
                       "SELECT host, pid, expires, run_id FROM claim WHERE "
                       "path = ? AND content_hash = ? AND options_key = ?");
    st.bind(1, path).bind(2, hash).bind(3, options_key);
    if (st.step() && st.column_int(3) != run_id &&
        !claim_is_stale(st.column_text(0), st.column_int(1),
                        st.column_double(2)))
      return ClaimResult::kTaken;
  }
  SqliteStatement ins(db.handle(),
                      "INSERT OR REPLACE INTO claim (path, content_hash, "
                      "options_key, run_id, host, pid, expires) VALUES (?, ?, "
                      "?, ?, ?, ?, ?)");
  ins.bind(1, path).bind(2, hash).bind(3, options_key).bind(4, run_id);
  ins.bind(5, host_name()).bind(6, static_cast<int64_t>(getpid()));
  ins.bind(7, unix_seconds() + lease_s);
  ins.step();
  tx.commit();
  return ClaimResult::kClaimed;
}

void release_claims(SqliteDb& db, int64_t run_id) {
  SqliteStatement st(db.handle(), "DELETE FROM claim WHERE run_id = ?");
  st.bind(1, run_id);
  st.step();
}

void record_part(SqliteDb& db, int64_t run_id, const PartOutcome& o,
                 const nlohmann::json* report) {
  SqliteTransaction tx(db);
  SqliteStatement part(
      db.handle(),
      "INSERT INTO part (run_id, path, content_hash, options_key, "
      "solid_index, status, error_code, error, direction, mode, faces, "
      "undercut_faces, undercut_area_share, side_core_area_share, side_cores, "
      "release_directions, ambiguous_faces, read_ms, heal_ms, tessellate_ms, "
      "rays_ms, total_ms, wall_ms, peak_rss_mb, finished_at, side_actions, "
      "parting_loops, sample_ms, graph_ms, direction_ms, bvh_ms, classify_ms, "
      "exact_ms, features_ms, solid_ms, startup_ms) VALUES (?, ?, ?, ?, ?, ?, "
      "?, ?, ?, ?, "
      "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
      "?, ?)");
  auto common = [&](int64_t solid_index, const std::string& status) {
    part.reset();
    part.bind(1, run_id).bind(2, o.path).bind(3, o.hash).bind(4, o.options_key);
    if (solid_index > 0)
      part.bind(5, solid_index);
    else
      part.bind_null(5);
    part.bind(6, status).bind(9, o.direction).bind(10, o.mode);
    part.bind(23, o.wall_ms).bind(24, o.peak_rss_mb).bind(25, now_iso());
  };
  if (!report) {
    common(0, "error");
    part.bind(7, static_cast<int64_t>(o.exit_code)).bind(8, o.error);
    part.step();
    drop_claim(db, o);
    tx.commit();
    return;
  }
  const nlohmann::json& t = (*report)["timings_ms"];
  const std::string direction = (*report)["direction"].dump();
  for (const auto& solid : (*report)["solids"]) {
    common(solid.value("index", int64_t{0}), "ok");
    const auto& s = solid["summary"];
    int64_t undercut = 0;
    nlohmann::json releases = nlohmann::json::array();
    for (const auto& f : solid["faces"])
      undercut += str(f, "element") == "side_core";
    if (solid.contains("features"))
      for (const auto& f : solid["features"])
        if (f.contains("release_direction") &&
            !f["release_direction"].is_null())
          releases.push_back(f["release_direction"]);
    part.bind(9, direction);
    part.bind(11, static_cast<int64_t>(solid["faces"].size()))
        .bind(12, undercut)
        .bind(13, num(s, "undercut_area_share"))
        .bind(14, num(s, "side_core_area_share"));
    const int64_t cores = side_core_count(solid);
    if (cores >= 0)
      part.bind(15, cores);
    else
      part.bind_null(15);
    part.bind(16, releases.dump())
        .bind(17, s.value("ambiguous", int64_t{0}))
        .bind(18, num(t, "read"))
        .bind(19, num(t, "heal"))
        .bind(20, num(t, "tessellate"))
        .bind(21, num(t, "rays"))
        .bind(22, num(t, "total"));
    // Columns 28 to 34 in kAddedColumns' order; reports without a stage
    // (older ones) leave it NULL.
    const char* const kStages[] = {"sample",   "graph", "direction", "bvh",
                                   "classify", "exact", "features"};
    int column = 28;
    for (const char* stage : kStages) {
      if (t.contains(stage) && t[stage].is_number())
        part.bind(column, t[stage].get<double>());
      else
        part.bind_null(column);
      ++column;
    }
    const nlohmann::json solid_t =
        solid.contains("timings_ms") ? solid["timings_ms"] : nlohmann::json();
    if (solid_t.is_object() && solid_t.contains("total"))
      part.bind(35, num(solid_t, "total"));
    else
      part.bind_null(35);
    if (t.contains("startup") && t["startup"].is_number())
      part.bind(36, t["startup"].get<double>());
    else
      part.bind_null(36);
    if (solid.contains("feature_summary") &&
        solid["feature_summary"].contains("side_actions"))
      part.bind(26, solid["feature_summary"]["side_actions"].dump());
    else
      part.bind_null(26);
    if (solid.contains("parting_line") &&
        solid["parting_line"].contains("loops"))
      part.bind(27,
                static_cast<int64_t>(solid["parting_line"]["loops"].size()));
    else
      part.bind_null(27);
    part.step();
    const int64_t part_id = db.last_insert_id();
    SqliteStatement face(
        db.handle(),
        "INSERT INTO face (part_id, face_id, surface, area, orientation, "
        "access, inaccessible_type, boundary, accessible_fraction, element, "
        "source, ambiguous, feature, draft_min_deg, draft_max_deg, "
        "draft_class) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    auto text_or_null = [&](int i, const nlohmann::json& v) {
      if (v.is_string())
        face.bind(i, v.get<std::string>());
      else
        face.bind_null(i);
    };
    for (const auto& f : solid["faces"]) {
      face.reset();
      face.bind(1, part_id).bind(2, f.value("id", int64_t{0}));
      text_or_null(3, f["surface"]);
      face.bind(4, num(f, "area"));
      text_or_null(5, f["orientation"]);
      text_or_null(6, f["access"]);
      if (f["inaccessible_type"].is_number())
        face.bind(7, f["inaccessible_type"].get<int64_t>());
      else
        face.bind_null(7);
      text_or_null(8, f["boundary"]);
      face.bind(9, num(f, "accessible_fraction"));
      text_or_null(10, f["element"]);
      text_or_null(11, f["source"]);
      face.bind(12, static_cast<int64_t>(f.value("ambiguous", false)));
      if (f.contains("feature") && f["feature"].is_number())
        face.bind(13, f["feature"].get<int64_t>());
      else
        face.bind_null(13);
      const nlohmann::json draft =
          f.contains("draft") ? f["draft"] : nlohmann::json();
      if (draft.is_object()) {
        face.bind(14, num(draft, "min_deg"))
            .bind(15, num(draft, "max_deg"))
            .bind(16, str(draft, "class"));
      } else {
        face.bind_null(14).bind_null(15).bind_null(16);
      }
      face.step();
    }
    if (solid.contains("features")) {
      SqliteStatement feat(
          db.handle(),
          "INSERT INTO feature (part_id, feature_id, type, faces, "
          "release_direction, verified, stroke, projected_area, side_action, "
          "side_action_stroke) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
      for (const auto& f : solid["features"]) {
        feat.reset();
        feat.bind(1, part_id)
            .bind(2, f.value("id", int64_t{0}))
            .bind(3, str(f, "type"))
            .bind(4, f.value("faces", nlohmann::json::array()).dump())
            .bind(5, f.value("release_direction", nlohmann::json()).dump())
            .bind(6, static_cast<int64_t>(f.value("verified", false)));
        // Null in the report (no release, no action): NULL in the table.
        const auto number_or_null = [&](int column, const char* key) {
          if (f.contains(key) && f[key].is_number())
            feat.bind(column, f[key].get<double>());
          else
            feat.bind_null(column);
        };
        number_or_null(7, "stroke");
        number_or_null(8, "projected_area");
        number_or_null(10, "side_action_stroke");
        if (f.contains("side_action") && f["side_action"].is_string())
          feat.bind(9, f["side_action"].get<std::string>());
        else
          feat.bind_null(9);
        feat.step();
      }
    }
  }
  if ((*report)["solids"].empty()) {
    common(0, "error");
    part.bind(7, static_cast<int64_t>(ExitCode::kInvalidShape))
        .bind(8, std::string("no solid could be analyzed"));
    part.step();
  }
  drop_claim(db, o);
  tx.commit();
}

WorkDatabase::WorkDatabase(const std::string& out, const std::string& scratch,
                           int snapshot_every)
    : out_(out), work_(out), every_(std::max(1, snapshot_every)) {
  if (!scratch.empty()) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(scratch, ec);
    work_ = (fs::path(scratch) / ("demold-" + std::to_string(getpid()) + "-" +
                                  fs::path(out).filename().string()))
                .string();
    for (const char* suffix : {"", "-wal", "-shm"})
      fs::remove(work_ + suffix, ec);
    if (fs::exists(out, ec)) {  // resume from the last snapshot
      SqliteDb last(out);
      copy_database(last.handle(), work_);
    }
  }
  db_ = std::make_unique<SqliteDb>(work_);
}

WorkDatabase::~WorkDatabase() = default;

void WorkDatabase::part_recorded() {
  if (work_ == out_ || ++since_snapshot_ < every_) return;
  snapshot();
}

void WorkDatabase::snapshot() {
  namespace fs = std::filesystem;
  since_snapshot_ = 0;
  const std::string partial = out_ + ".partial-" + std::to_string(getpid());
  std::error_code ec;
  fs::remove(partial, ec);
  copy_database(db_->handle(), partial);
  // A stale WAL beside `out` would be replayed into the new file.
  fs::remove(out_ + "-wal", ec);
  fs::remove(out_ + "-shm", ec);
  fs::rename(partial, out_, ec);
  if (ec)
    throw Error(ErrorKind::kWriteFailed,
                "cannot publish '" + out_ + "': " + ec.message());
}

void WorkDatabase::finish() {
  if (work_ == out_) return;
  snapshot();
  db_.reset();
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm"})
    std::filesystem::remove(work_ + suffix, ec);
}

}  // namespace demold
