// Results databases after screening: merge shards and export the part
// table (`demold report` is in screening_report.cpp).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "demold/error.hpp"
#include "demold/exit_code.hpp"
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
        throw Error(ErrorKind::kUnreadableFile,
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
          "INSERT INTO image (part_id, png, glb) SELECT ?, png, " +
              select_columns(db, "src", "image", {"glb"}) +
              " FROM src.image WHERE part_id = ?");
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

}  // namespace

void export_parts(const std::string& db_path, const std::string& format,
                  const std::string& out_path) {
  if (format != "csv" && format != "jsonl")
    throw Error(ErrorKind::kBadParameter,
                "--export must be csv or jsonl, not '" + format + "'");
  SqliteDb db(db_path);
  create_results_schema(db);  // a database from before the added columns
  SqliteStatement st(db.handle(), std::string("SELECT id, ") + kPartColumns +
                                      " FROM part ORDER BY path, solid_index");
  std::ofstream out(out_path);
  if (!out)
    throw Error(ErrorKind::kWriteFailed, "cannot write '" + out_path + "'");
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
    throw Error(ErrorKind::kWriteFailed, "cannot write '" + out_path + "'");
}

}  // namespace demold
