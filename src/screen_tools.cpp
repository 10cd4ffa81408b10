// Results databases after screening: merge shards, export the part table,
// and summarise a run (`demold report`).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "demold/error.hpp"
#include "demold/screen.hpp"
#include "results_db.hpp"
#include "results_images.hpp"

namespace demold {
namespace {

const char* kPartColumns =
    "run_id, path, content_hash, options_key, solid_index, status, "
    "error_code, error, direction, mode, faces, undercut_faces, "
    "undercut_area_share, side_core_area_share, side_cores, "
    "release_directions, ambiguous_faces, read_ms, heal_ms, tessellate_ms, "
    "rays_ms, total_ms, wall_ms, peak_rss_mb, finished_at, side_actions, "
    "parting_loops, sample_ms, graph_ms, direction_ms, bvh_ms, classify_ms, "
    "exact_ms, features_ms, solid_ms, startup_ms";
constexpr int kPartColumnCount = 36;

// The part columns of an attached database, NULL for those it lacks.
std::string src_part_columns(SqliteDb& db) {
  std::vector<std::string> cols;
  std::string all = kPartColumns, c;
  for (char ch : all + ",") {
    if (ch == ',') {
      cols.push_back(c);
      c.clear();
    } else if (ch != ' ') {
      c += ch;
    }
  }
  return select_columns(db, "src", "part", cols);
}

}  // namespace

int merge_databases(const std::string& out,
                    const std::vector<std::string>& inputs) {
  SqliteDb db(out);
  create_results_schema(db);
  create_image_table(db);
  int added = 0;
  for (const std::string& in : inputs) {
    {
      std::ifstream probe(in);
      if (!probe)
        throw Error(ExitCode::kUnreadableFile,
                    "cannot read database '" + in + "'");
    }
    SqliteStatement attach(db.handle(), "ATTACH DATABASE ? AS src");
    attach.bind(1, in);
    attach.step();
    SqliteTransaction tx(db);
    // Runs keep their rows under new ids; parts follow their run.
    std::map<int64_t, int64_t> run_ids;
    {
      SqliteStatement runs(db.handle(),
                           "SELECT id, started, finished, version, host, "
                           "options, shard, command FROM src.run");
      SqliteStatement ins(
          db.handle(),
          "INSERT INTO run (started, finished, version, host, "
          "options, shard, command) VALUES (?, ?, ?, ?, ?, ?, ?)");
      while (runs.step()) {
        ins.reset();
        for (int c = 1; c <= 7; ++c) ins.bind_column(c, runs, c);
        ins.step();
        run_ids[runs.column_int(0)] = db.last_insert_id();
      }
    }
    SqliteStatement parts(db.handle(),
                          std::string("SELECT id, ") + src_part_columns(db) +
                              " FROM src.part p WHERE NOT EXISTS (SELECT 1 "
                              "FROM main.part m WHERE m.path = p.path AND "
                              "m.content_hash = p.content_hash AND "
                              "m.options_key = p.options_key AND "
                              "m.solid_index IS p.solid_index)");
    std::string placeholders = "?";
    for (int c = 1; c < kPartColumnCount; ++c) placeholders += ", ?";
    SqliteStatement ins(db.handle(), std::string("INSERT INTO part (") +
                                         kPartColumns + ") VALUES (" +
                                         placeholders + ")");
    SqliteStatement faces(
        db.handle(),
        "INSERT INTO face (part_id, face_id, surface, area, orientation, "
        "access, inaccessible_type, boundary, accessible_fraction, element, "
        "source, ambiguous, feature, draft_min_deg, draft_max_deg, "
        "draft_class) SELECT ?, face_id, surface, area, orientation, "
        "access, inaccessible_type, boundary, accessible_fraction, element, "
        "source, ambiguous, feature, " +
            select_columns(db, "src", "face",
                           {"draft_min_deg", "draft_max_deg", "draft_class"}) +
            " FROM src.face WHERE part_id = ?");
    SqliteStatement feats(
        db.handle(),
        "INSERT INTO feature (part_id, feature_id, type, faces, "
        "release_direction, verified, stroke, projected_area, side_action, "
        "side_action_stroke) SELECT ?, feature_id, type, faces, "
        "release_direction, verified, stroke, projected_area, " +
            select_columns(db, "src", "feature",
                           {"side_action", "side_action_stroke"}) +
            " FROM src.feature WHERE part_id = ?");
    // Shards screened without --thumbnails have no image table.
    bool images = false;
    {
      SqliteStatement has_images(db.handle(),
                                 "SELECT 1 FROM src.sqlite_master WHERE "
                                 "type = 'table' AND name = 'image'");
      images = has_images.step();
    }
    std::unique_ptr<SqliteStatement> pictures;
    if (images)
      pictures = std::make_unique<SqliteStatement>(
          db.handle(),
          "INSERT INTO image SELECT ?, png FROM src.image WHERE part_id = ?");
    while (parts.step()) {
      ins.reset();
      for (int c = 1; c <= kPartColumnCount; ++c) {
        if (c == 1 && !parts.column_is_null(c))
          ins.bind(c, run_ids[parts.column_int(c)]);
        else
          ins.bind_column(c, parts, c);
      }
      ins.step();
      const int64_t new_id = db.last_insert_id();
      faces.reset();
      faces.bind(1, new_id).bind(2, parts.column_int(0));
      faces.step();
      feats.reset();
      feats.bind(1, new_id).bind(2, parts.column_int(0));
      feats.step();
      if (pictures) {
        pictures->reset();
        pictures->bind(1, new_id).bind(2, parts.column_int(0));
        pictures->step();
      }
      ++added;
    }
    tx.commit();
    db.exec("DETACH DATABASE src");
  }
  return added;
}

}  // namespace demold

namespace demold {
namespace {

std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string error_name(int64_t code) {
  if (code >= 0 && code <= static_cast<int64_t>(kLastExitCode))
    return exit_code_name(static_cast<ExitCode>(code));
  if (code > 128) return "crashed (signal " + std::to_string(code - 128) + ")";
  return "exit " + std::to_string(code);
}

}  // namespace

void export_parts(const std::string& db_path, const std::string& format,
                  const std::string& out_path) {
  if (format != "csv" && format != "jsonl")
    throw Error(ExitCode::kBadOption,
                "--export must be csv or jsonl, not '" + format + "'");
  SqliteDb db(db_path);
  create_results_schema(db);  // a database from before the added columns
  SqliteStatement st(db.handle(), std::string("SELECT id, ") + kPartColumns +
                                      " FROM part ORDER BY path, solid_index");
  std::ofstream out(out_path);
  if (!out)
    throw Error(ExitCode::kWriteFailed, "cannot write '" + out_path + "'");
  const int n = st.column_count();
  std::vector<std::string> names;
  for (int c = 0; c < n; ++c) names.push_back(st.column_name(c));
  if (format == "csv") {
    for (int c = 0; c < n; ++c) out << (c ? "," : "") << names[c];
    out << "\n";
  }
  while (st.step()) {
    if (format == "csv") {
      for (int c = 0; c < n; ++c)
        out << (c ? "," : "")
            << (st.column_is_null(c) ? "" : csv_field(st.column_text(c)));
      out << "\n";
    } else {
      nlohmann::json row;
      for (int c = 0; c < n; ++c) {
        const int type = st.column_type(c);
        if (type == SQLITE_NULL)
          row[names[c]] = nullptr;
        else if (type == SQLITE_INTEGER)
          row[names[c]] = st.column_int(c);
        else if (type == SQLITE_FLOAT)
          row[names[c]] = st.column_double(c);
        else
          row[names[c]] = st.column_text(c);
      }
      out << row.dump() << "\n";
    }
  }
  out.close();
  if (!out)
    throw Error(ExitCode::kWriteFailed, "cannot write '" + out_path + "'");
}

std::string screening_report(const std::string& db_path) {
  {
    std::ifstream probe(db_path);
    if (!probe)
      throw Error(ExitCode::kUnreadableFile,
                  "cannot read database '" + db_path + "'");
  }
  SqliteDb db(db_path);
  std::ostringstream out;
  out << std::fixed;
  auto scalar = [&](const std::string& sql) {
    SqliteStatement st(db.handle(), sql);
    return st.step() ? st.column_int(0) : 0;
  };
  out << "demold report: " << db_path << "\n";
  out << "runs: " << scalar("SELECT COUNT(*) FROM run")
      << ", files: " << scalar("SELECT COUNT(DISTINCT path) FROM part")
      << ", rows (one per solid, or one error row per file): "
      << scalar("SELECT COUNT(*) FROM part") << "\n\n";

  out << "status\n";
  {
    SqliteStatement st(db.handle(),
                       "SELECT status, COUNT(*), COUNT(DISTINCT path) FROM "
                       "part GROUP BY status ORDER BY status");
    while (st.step())
      out << "  " << std::left << std::setw(8) << st.column_text(0)
          << std::right << std::setw(7) << st.column_int(1) << " rows, "
          << st.column_int(2) << " files\n";
  }
  out << "\nside cores per solid (connected groups of side-core faces, or "
         "undercut features when recognized)\n";
  {
    SqliteStatement st(db.handle(),
                       "SELECT side_cores, COUNT(*) FROM part WHERE status = "
                       "'ok' GROUP BY side_cores ORDER BY side_cores");
    while (st.step())
      out << "  " << std::setw(4)
          << (st.column_is_null(0) ? std::string("?") : st.column_text(0))
          << ": " << st.column_int(1) << "\n";
  }
  out << "\nlargest undercut share (inaccessible area / area)\n";
  {
    SqliteStatement st(
        db.handle(),
        "SELECT path, solid_index, undercut_area_share, "
        "side_core_area_share, side_cores FROM part WHERE "
        "status = 'ok' ORDER BY undercut_area_share DESC LIMIT 10");
    while (st.step())
      out << "  " << std::setprecision(1) << std::setw(6)
          << 100 * st.column_double(2) << "%  side-core faces " << std::setw(5)
          << 100 * st.column_double(3) << "%  " << st.column_text(0) << " #"
          << st.column_int(1) << "\n";
  }
  out << "\nfast vs exact (parts screened in both modes, same file and "
         "direction)\n";
  for (const char* reference : {"exact", "hybrid"}) {
    // Face by face: the fast row's classes against the reference row's.
    SqliteStatement st(
        db.handle(),
        "SELECT COUNT(DISTINCT pa.id), COUNT(*), "
        "SUM(a.access IS b.access AND a.element IS b.element), SUM(b.area), "
        "SUM(CASE WHEN a.access IS b.access AND a.element IS b.element THEN "
        "b.area ELSE 0 END), "
        "SUM(a.element IS NOT 'side_core' AND b.element IS 'side_core'), "
        "SUM(a.element IS 'side_core' AND b.element IS NOT 'side_core') "
        "FROM part pa JOIN part pb ON pa.path = pb.path AND pa.content_hash "
        "= pb.content_hash AND pa.solid_index = pb.solid_index AND "
        "pa.direction = pb.direction JOIN face a ON a.part_id = pa.id JOIN "
        "face b ON b.part_id = pb.id AND b.face_id = a.face_id WHERE pa.mode "
        "= 'fast' AND pb.mode = ? AND pa.status = 'ok' AND pb.status = 'ok'");
    st.bind(1, std::string(reference));
    if (!st.step() || st.column_int(1) == 0) {
      out << "  " << reference << ": no part screened both ways\n";
      continue;
    }
    const double faces = static_cast<double>(st.column_int(1));
    const double area = st.column_double(3);
    out << "  " << reference << ": " << st.column_int(0) << " solids, "
        << st.column_int(1) << " faces, agreement " << std::setprecision(2)
        << 100.0 * st.column_int(2) / faces << "% of faces, "
        << (area > 0 ? 100.0 * st.column_double(4) / area : 100.0)
        << "% of area; missed undercut faces (fast says core/cavity) "
        << st.column_int(5) << ", false undercut faces " << st.column_int(6)
        << "\n";
  }
  out << "\nslowest parts (worker wall time)\n";
  {
    SqliteStatement st(db.handle(),
                       "SELECT path, MAX(wall_ms), MAX(peak_rss_mb), status "
                       "FROM part GROUP BY path ORDER BY MAX(wall_ms) DESC "
                       "LIMIT 10");
    while (st.step())
      out << "  " << std::setprecision(0) << std::setw(8) << st.column_double(1)
          << " ms " << std::setw(6) << st.column_double(2) << " MB  "
          << st.column_text(3) << "  " << st.column_text(0) << "\n";
  }
  out << "\nerrors by kind\n";
  {
    SqliteStatement st(db.handle(),
                       "SELECT error_code, COUNT(*), MIN(path), MIN(error) "
                       "FROM part WHERE status = 'error' GROUP BY error_code "
                       "ORDER BY COUNT(*) DESC");
    bool any = false;
    while (st.step()) {
      any = true;
      out << "  " << std::left << std::setw(20) << error_name(st.column_int(0))
          << std::right << std::setw(5) << st.column_int(1) << "  e.g. "
          << st.column_text(2) << ": " << st.column_text(3) << "\n";
    }
    if (!any) out << "  none\n";
    out << std::flush;
  }
  return out.str();
}

}  // namespace demold
