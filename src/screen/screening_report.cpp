// `demold report results.db`: the text summary of a screened catalogue —
// status, side-core counts, the parts ranked by --sort, fast against exact
// (and hybrid) face by face with the faces that differ, the slowest files
// and every failed file. Tests: tests/screen/test_screen.cpp (Screen.Report*).
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "demold/error.hpp"
#include "demold/exit_code.hpp"
#include "demold/screen.hpp"
#include "results_db.hpp"

namespace demold {
namespace {

std::string error_name(int64_t code) {
  if (code >= 0 && code <= static_cast<int64_t>(kLastExitCode))
    return exit_code_name(static_cast<ExitCode>(code));
  if (code > 128) return "crashed (signal " + std::to_string(code - 128) + ")";
  return "exit " + std::to_string(code);
}

std::string text_or(const SqliteStatement& st, int c, const char* missing) {
  return st.column_is_null(c) ? std::string(missing) : st.column_text(c);
}

std::string percent(double share, int decimals = 1) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f%%", decimals, 100 * share);
  return buf;
}

void status_section(SqliteDb& db, std::ostream& out) {
  out << "status\n";
  SqliteStatement st(db.handle(),
                     "SELECT status, COUNT(*), COUNT(DISTINCT path) FROM "
                     "part GROUP BY status ORDER BY status");
  while (st.step())
    out << "  " << std::left << std::setw(8) << st.column_text(0) << std::right
        << std::setw(7) << st.column_int(1) << " rows, " << st.column_int(2)
        << " files\n";
}

void side_core_section(SqliteDb& db, std::ostream& out) {
  out << "\nside cores per solid (connected groups of side-core faces, or "
         "undercut features when recognized)\n";
  SqliteStatement st(db.handle(),
                     "SELECT side_cores, COUNT(*) FROM part WHERE status = "
                     "'ok' GROUP BY side_cores ORDER BY side_cores");
  while (st.step())
    out << "  " << std::setw(4) << text_or(st, 0, "?") << ": "
        << st.column_int(1) << "\n";
}

// The solids of ok rows, best first by `sort`, `top` of them; one row per
// solid and mode, the mode in its own column.
void ranked_section(SqliteDb& db, const ReportParams& p, std::ostream& out) {
  std::string order, title;
  if (p.sort == "side_cores") {
    order = "side_cores DESC, undercut_area_share DESC";
    title = "side cores";
  } else if (p.sort == "time") {
    order = "wall_ms DESC";
    title = "worker wall time";
  } else {
    order = "undercut_area_share DESC";
    title = "undercut share (inaccessible area / area)";
  }
  out << "\nsolids by " << title << ", top " << p.top << " (--sort " << p.sort
      << ")\n";
  out << "  " << std::left << std::setw(7) << "mode" << std::right
      << std::setw(9) << "undercut" << std::setw(11) << "side-core"
      << std::setw(7) << "cores" << std::setw(10) << "ms"
      << "  file #solid direction\n";
  SqliteStatement st(db.handle(),
                     "SELECT path, solid_index, mode, undercut_area_share, "
                     "side_core_area_share, side_cores, wall_ms, direction "
                     "FROM part WHERE status = 'ok' ORDER BY " +
                         order + ", path, solid_index, mode LIMIT ?");
  st.bind(1, static_cast<int64_t>(p.top));
  while (st.step()) {
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.0f", st.column_double(6));
    out << "  " << std::left << std::setw(7) << text_or(st, 2, "?")
        << std::right << std::setw(9) << percent(st.column_double(3))
        << std::setw(11) << percent(st.column_double(4)) << std::setw(7)
        << text_or(st, 5, "?") << std::setw(10) << ms << "  "
        << st.column_text(0) << " #" << st.column_int(1) << " "
        << text_or(st, 7, "") << "\n";
  }
}

// Pairs of ok rows of one solid along one direction, fast and `reference`.
const char* kPairJoin =
    "FROM part pa JOIN part pb ON pa.path = pb.path AND pa.content_hash = "
    "pb.content_hash AND pa.solid_index = pb.solid_index AND pa.direction = "
    "pb.direction JOIN face a ON a.part_id = pa.id JOIN face b ON b.part_id "
    "= pb.id AND b.face_id = a.face_id WHERE pa.mode = 'fast' AND pb.mode = "
    "? AND pa.status = 'ok' AND pb.status = 'ok'";
const char* kDiffer = "NOT (a.access IS b.access AND a.element IS b.element)";

// A face's class in a line: its element and its access (FA, FI, PA).
const char* kClassSql =
    "COALESCE(%c.element, '?') || ' ' || CASE %c.access WHEN "
    "'fully_accessible' THEN 'FA' WHEN 'fully_inaccessible' THEN 'FI' WHEN "
    "'partially_accessible' THEN 'PA' ELSE '?' END";

std::string class_sql(char alias) {
  std::string out;
  for (const char* c = kClassSql; *c; ++c) {
    if (c[0] == '%' && c[1] == 'c') {
      out += alias;
      ++c;
    } else {
      out += *c;
    }
  }
  return out;
}

// The faces where fast and `reference` differ, per solid, most first;
// grouped by the pair of classes. At most `top` solids.
void differing_faces(SqliteDb& db, const std::string& reference, int top,
                     std::ostream& out) {
  SqliteStatement st(
      db.handle(), "SELECT pa.path, pa.solid_index, pa.direction, " +
                       class_sql('a') + ", " + class_sql('b') +
                       ", group_concat(a.face_id, ' '), COUNT(*), SUM(b.area), "
                       "(SELECT SUM(area) FROM face WHERE part_id = pb.id), "
                       "SUM(COUNT(*)) OVER (PARTITION BY pa.id, pb.id) AS n " +
                       kPairJoin + " AND " + kDiffer +
                       " GROUP BY pa.id, pb.id, 4, 5 ORDER BY n DESC, pa.path, "
                       "pa.solid_index, pa.direction, 7 DESC, 4, 5");
  st.bind(1, reference);
  std::string current;
  int solids = 0, more = 0;
  while (st.step()) {
    const std::string key = st.column_text(0) + " #" +
                            std::to_string(st.column_int(1)) + " " +
                            text_or(st, 2, "");
    if (key != current) {
      current = key;
      if (++solids > top) {
        ++more;
        continue;
      }
      out << "    " << key << ": " << st.column_int(9) << " faces differ\n";
    }
    if (solids > top) continue;
    const double area = st.column_double(8);
    out << "      fast " << st.column_text(3) << ", " << reference << " "
        << st.column_text(4) << ": " << st.column_int(6) << " faces ("
        << percent(area > 0 ? st.column_double(7) / area : 0)
        << " of the area): " << st.column_text(5) << "\n";
  }
  if (more > 0)
    out << "    ... and " << more << " more solids (--top " << top + more
        << " lists them)\n";
}

void fast_vs_exact_section(SqliteDb& db, int top, std::ostream& out) {
  out << "\nfast vs exact (parts screened in both modes, same file and "
         "direction; FA/FI/PA: fully accessible, fully inaccessible, "
         "partially accessible)\n";
  for (const char* reference : {"exact", "hybrid"}) {
    // Face by face: the fast row's classes against the reference row's.
    SqliteStatement st(
        db.handle(),
        std::string(
            "SELECT COUNT(DISTINCT pa.id), COUNT(*), "
            "SUM(a.access IS b.access AND a.element IS b.element), "
            "SUM(b.area), SUM(CASE WHEN a.access IS b.access AND a.element "
            "IS b.element THEN b.area ELSE 0 END), "
            "SUM(a.element IS NOT 'side_core' AND b.element IS 'side_core'), "
            "SUM(a.element IS 'side_core' AND b.element IS NOT 'side_core') ") +
            kPairJoin);
    st.bind(1, std::string(reference));
    if (!st.step() || st.column_int(1) == 0) {
      out << "  " << reference << ": no part screened both ways\n";
      continue;
    }
    const double faces = static_cast<double>(st.column_int(1));
    const double area = st.column_double(3);
    out << "  " << reference << ": " << st.column_int(0) << " solids, "
        << st.column_int(1) << " faces, agreement "
        << percent(st.column_int(2) / faces, 2) << " of faces, "
        << percent(area > 0 ? st.column_double(4) / area : 1.0, 2)
        << " of area; missed undercut faces (fast says core/cavity) "
        << st.column_int(5) << ", false undercut faces " << st.column_int(6)
        << "\n";
    if (st.column_int(2) < st.column_int(1))
      differing_faces(db, reference, top, out);
  }
}

void slowest_section(SqliteDb& db, int top, std::ostream& out) {
  out << "\nslowest files (worker wall time), top " << top << "\n";
  SqliteStatement st(db.handle(),
                     "SELECT path, MAX(wall_ms), MAX(peak_rss_mb), "
                     "group_concat(DISTINCT status) FROM part GROUP BY path "
                     "ORDER BY MAX(wall_ms) DESC LIMIT ?");
  st.bind(1, static_cast<int64_t>(top));
  while (st.step()) {
    char line[64];
    std::snprintf(line, sizeof line, "%8.0f ms %6.0f MB  ", st.column_double(1),
                  st.column_double(2));
    out << "  " << line << st.column_text(3) << "  " << st.column_text(0)
        << "\n";
  }
}

// Every failed file, under its kind of error, with its message.
void failed_section(SqliteDb& db, std::ostream& out) {
  out << "\nfailed files, by kind of error\n";
  SqliteStatement st(db.handle(),
                     "SELECT error_code, path, group_concat(DISTINCT mode), "
                     "MIN(error), COUNT(*) OVER (PARTITION BY error_code) "
                     "FROM part WHERE status = 'error' GROUP BY error_code, "
                     "path ORDER BY 5 DESC, error_code, path");
  bool any = false;
  int64_t kind = -1;
  while (st.step()) {
    if (!any || st.column_int(0) != kind) {
      kind = st.column_int(0);
      out << "  " << error_name(kind) << " (" << st.column_int(4)
          << (st.column_int(4) == 1 ? " file)\n" : " files)\n");
    }
    any = true;
    out << "    " << st.column_text(1) << " [" << text_or(st, 2, "?")
        << "]: " << text_or(st, 3, "") << "\n";
  }
  if (!any) out << "  none\n";
}

}  // namespace

std::string screening_report(const std::string& db_path,
                             const ReportParams& params) {
  if (params.top < 1)
    throw Error(ErrorKind::kBadParameter, "--top must be at least 1");
  if (params.sort != "side_cores" && params.sort != "undercut_share" &&
      params.sort != "time")
    throw Error(ErrorKind::kBadParameter,
                "--sort must be side_cores, undercut_share or time, not '" +
                    params.sort + "'");
  {
    std::ifstream probe(db_path);
    if (!probe)
      throw Error(ErrorKind::kUnreadableFile,
                  "cannot read database '" + db_path + "'");
  }
  SqliteDb db(db_path);
  std::ostringstream out;
  auto scalar = [&](const std::string& sql) {
    SqliteStatement st(db.handle(), sql);
    return st.step() ? st.column_int(0) : 0;
  };
  out << "demold report: " << db_path << "\n";
  out << "runs: " << scalar("SELECT COUNT(*) FROM run")
      << ", files: " << scalar("SELECT COUNT(DISTINCT path) FROM part")
      << ", rows (one per solid and mode, or one error row per file and "
         "mode): "
      << scalar("SELECT COUNT(*) FROM part") << "\n\n";
  status_section(db, out);
  side_core_section(db, out);
  ranked_section(db, params, out);
  fast_vs_exact_section(db, params.top, out);
  slowest_section(db, params.top, out);
  failed_section(db, out);
  return out.str();
}

}  // namespace demold
