// `demold screen`, `merge` and `report` end to end: broken files give error
// rows, killed workers and a killed screener lose nothing, shards merge to
// the unsharded result, and resume skips what is done.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <thread>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& args, std::string* out = nullptr,
        const std::string& env = "") {
  const fs::path o =
      fs::temp_directory_path() /
      ("demold_screen_test_" + std::to_string(getpid()) + ".out");
  const std::string cmd = env + " " + DEMOLD_EXE + " " + args + " >" +
                          o.string() + " 2>&1 </dev/null";
  const int status = std::system(cmd.c_str());
  if (out) *out = slurp(o);
  fs::remove(o);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Rows of a query, each row its columns joined by '|'.
std::vector<std::string> query(const fs::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  std::vector<std::string> rows;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) !=
      SQLITE_OK) {
    sqlite3_close(h);
    return rows;
  }
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(h, sql.c_str(), -1, &st, nullptr) == SQLITE_OK) {
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::string row;
      for (int c = 0; c < sqlite3_column_count(st); ++c) {
        const unsigned char* t = sqlite3_column_text(st, c);
        row += (c ? "|" : "") +
               std::string(t ? reinterpret_cast<const char*>(t) : "NULL");
      }
      rows.push_back(row);
    }
  }
  sqlite3_finalize(st);
  sqlite3_close(h);
  return rows;
}

// Runs statements on a database (to set up a case the report must show).
void exec(const fs::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(h, sql.c_str(), nullptr, nullptr, &err);
  EXPECT_EQ(rc, SQLITE_OK) << (err ? err : "") << " in " << sql;
  sqlite3_free(err);
  sqlite3_close(h);
}

// The lines of `text` after the line starting with `heading`, up to the
// next line that does not start with two spaces.
std::vector<std::string> section(const std::string& text,
                                 const std::string& heading) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (inside && line.rfind("  ", 0) != 0) break;
    if (inside) lines.push_back(line);
    if (line.rfind(heading, 0) == 0) inside = true;
  }
  return lines;
}

class Screen : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() /
            ("demold_screen_" + std::to_string(getpid()));
    fs::create_directories(root_ / "parts");
    const std::string cmd = std::string(DEMOLD_DATASETS_EXE) + " " +
                            (root_ / "parts").string() + " 2>/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    fs::remove(root_ / "parts" / "catalogue.tsv");
    for (const auto& e : fs::directory_iterator(root_ / "parts"))
      if (e.path().extension() == ".json") fs::remove(e.path());
    good_ = static_cast<int>(std::distance(
        fs::directory_iterator(root_ / "parts"), fs::directory_iterator()));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  void SetUp() override {
    dir_ =
        root_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
  }
  static fs::path root_;
  static int good_;
  fs::path dir_;
};
fs::path Screen::root_;
int Screen::good_ = 0;

TEST_F(Screen, GoodAndBrokenPartsEachGetARow) {
  const fs::path in = dir_ / "catalogue";
  fs::create_directories(in / "sub");
  fs::copy(root_ / "parts", in / "sub");
  std::mt19937 rng(1);
  {
    std::ofstream noise(in / "noise.STP", std::ios::binary);
    for (int i = 0; i < 5000; ++i) noise.put(static_cast<char>(rng()));
    std::ofstream(in / "empty.step");
    const std::string whole = slurp(in / "sub" / "plain_box.step");
    std::ofstream(in / "cut.step") << whole.substr(0, whole.size() / 3);
    fs::create_directories(in / "folder.step");
    std::ofstream(in / "notes.txt") << "not a part, not in the catalogue";
  }
  int broken = 4;
  const fs::path real = fs::path(DEMOLD_SHARED_DIR) / "datasets/real/occt";
  if (fs::exists(real / "bug29241.stp")) {
    fs::copy(real / "bug29241.stp", in / "bug29241.stp");
    broken += 1;
  }
  const fs::path db = dir_ / "r.db";
  std::string out;
  // A folder as input: notes.txt is not a part and is not listed.
  ASSERT_EQ(run("screen " + in.string() + " -o " + db.string() + " -j 2", &out),
            0)
      << out;
  EXPECT_NE(out.find(std::to_string(broken) + " failed"), std::string::npos)
      << out;
  const auto files = query(db, "SELECT COUNT(DISTINCT path) FROM part");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0], std::to_string(good_ + broken));
  const auto errors = query(
      db,
      "SELECT path, error_code FROM part WHERE status = 'error' ORDER BY path");
  ASSERT_EQ(errors.size(), static_cast<size_t>(broken));
  for (const std::string& e : errors) {
    const int code = std::stoi(e.substr(e.rfind('|') + 1));
    EXPECT_TRUE(code == 3 || code == 4) << e;  // unreadable or no solid
  }
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM part WHERE status = 'ok'")[0],
            std::to_string(good_));
  // Faces of the good parts are in the face table.
  EXPECT_EQ(
      query(db,
            "SELECT COUNT(*) FROM part p WHERE status = 'ok' AND "
            "faces != (SELECT COUNT(*) FROM face f WHERE f.part_id = p.id)")[0],
      "0");
  // And the report summarises it.
  std::string report;
  ASSERT_EQ(run("report " + db.string(), &report), 0);
  EXPECT_NE(report.find("unreadable_file ("), std::string::npos) << report;
  // Every failed file is listed, not one per kind of error.
  const auto failed = section(report, "failed files");
  EXPECT_EQ(failed.size(), errors.size() + 2) << report;  // + 2 kinds' heads
  for (const std::string& e : errors) {
    const std::string path = e.substr(0, e.find('|'));
    EXPECT_NE(report.find("    " + path + " [fast]: "), std::string::npos)
        << path << "\n"
        << report;
  }
}

TEST_F(Screen, ResumeSkipsDonePartsAndForceRedoesThem) {
  const fs::path db = dir_ / "r.db";
  std::string out;
  ASSERT_EQ(
      run("screen " + (root_ / "parts").string() + " -o " + db.string(), &out),
      0);
  ASSERT_EQ(
      run("screen " + (root_ / "parts").string() + " -o " + db.string(), &out),
      0);
  EXPECT_NE(
      out.find("0 ok, 0 failed, " + std::to_string(good_) + " already done"),
      std::string::npos)
      << out;
  // Another direction is another option set: all redone.
  ASSERT_EQ(run("screen " + (root_ / "parts").string() + " -o " + db.string() +
                    " -d -x",
                &out),
            0);
  EXPECT_NE(out.find(std::to_string(good_) + " ok"), std::string::npos) << out;
  ASSERT_EQ(run("screen " + (root_ / "parts").string() + " -o " + db.string() +
                    " --force",
                &out),
            0);
  EXPECT_NE(out.find(std::to_string(good_) + " ok"), std::string::npos) << out;
  // Still one row per part and option set.
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM part")[0],
            std::to_string(2 * good_));
}

TEST_F(Screen, ManifestWithDirectionsAndExport) {
  const fs::path manifest = dir_ / "list.txt";
  {
    std::ofstream m(manifest);
    m << "# parts and their directions\n";
    m << (root_ / "parts" / "plain_box.step").string() << " -y\n";
    m << (root_ / "parts" / "free_rod.step").string() << "\n";
    m << "missing.step +z  # relative to the manifest, and missing\n";
  }
  const fs::path db = dir_ / "r.db";
  ASSERT_EQ(run("screen " + manifest.string() + " -o " + db.string() +
                " --export csv"),
            0);
  const auto rows =
      query(db, "SELECT path, status, direction FROM part ORDER BY path");
  ASSERT_EQ(rows.size(), 3u);
  auto has = [&](const std::string& what) {
    return std::any_of(rows.begin(), rows.end(), [&](const std::string& r) {
      return r.find(what) != std::string::npos;
    });
  };
  // The default direction (+z) where the manifest gives none.
  EXPECT_TRUE(has("parts/free_rod.step|ok|[0.0,0.0,1.0]"));
  EXPECT_TRUE(has("ManifestWithDirectionsAndExport/missing.step|error|+z"));
  EXPECT_TRUE(has("parts/plain_box.step|ok|[0.0,-1.0,0.0]"));
  const std::string csv = slurp(dir_ / "r.db.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header + 3
}

// A database made before the stage columns gains them (NULL in its old
// rows); new rows hold every stage of the report's timings_ms, which add up
// to no more than its total, and a one-solid part's solid_ms is the sum of
// its solid stages (bvh to features).
TEST_F(Screen, EveryStageIsStoredAndOldDatabasesGainTheColumns) {
  const fs::path db = dir_ / "old.db";
  {
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
    const char* v1 =
        "CREATE TABLE part (id INTEGER PRIMARY KEY, run_id INTEGER, "
        "path TEXT NOT NULL, content_hash TEXT NOT NULL, options_key TEXT "
        "NOT NULL, solid_index INTEGER, status TEXT NOT NULL, error_code "
        "INTEGER, error TEXT, direction TEXT, mode TEXT, faces INTEGER, "
        "undercut_faces INTEGER, undercut_area_share REAL, "
        "side_core_area_share REAL, side_cores INTEGER, release_directions "
        "TEXT, ambiguous_faces INTEGER, read_ms REAL, heal_ms REAL, "
        "tessellate_ms REAL, rays_ms REAL, total_ms REAL, wall_ms REAL, "
        "peak_rss_mb REAL, finished_at TEXT);"
        "INSERT INTO part (path, content_hash, options_key, status, total_ms) "
        "VALUES ('old.step', 'h', 'k', 'ok', 12.5);";
    ASSERT_EQ(sqlite3_exec(h, v1, nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(h);
  }
  const fs::path in = dir_ / "in";
  fs::create_directories(in);
  for (const char* part : {"plain_box.step", "free_rod.step"})
    fs::copy(root_ / "parts" / part, in / part);
  std::string out;
  ASSERT_EQ(run("screen " + in.string() + " -o " + db.string(), &out), 0)
      << out;
  EXPECT_EQ(query(db,
                  "SELECT features_ms IS NULL, solid_ms IS NULL, startup_ms IS "
                  "NULL, total_ms "
                  "FROM part WHERE path = 'old.step'"),
            std::vector<std::string>{"1|1|1|12.5"});
  const std::string stages =
      "read_ms + heal_ms + tessellate_ms + sample_ms + graph_ms + "
      "direction_ms + bvh_ms + rays_ms + classify_ms + exact_ms + features_ms";
  const auto rows = query(
      db, "SELECT path, " + stages +
              ", total_ms, solid_ms, features_ms, bvh_ms + rays_ms + "
              "classify_ms + exact_ms + features_ms, startup_ms FROM part "
              "WHERE path != "
              "'old.step' AND status = 'ok'");
  ASSERT_EQ(rows.size(), 2u);
  for (const std::string& row : rows) {
    std::vector<double> v;
    std::stringstream cells(row.substr(row.find('|') + 1));
    for (std::string c; std::getline(cells, c, '|');) v.push_back(std::stod(c));
    ASSERT_EQ(v.size(), 6u) << row;
    const double sum = v[0], total = v[1], solid = v[2], features = v[3],
                 solid_stages = v[4];
    EXPECT_LE(sum, total + 0.01) << row;
    EXPECT_GT(sum, 0.5 * total) << row;
    EXPECT_GT(features, 0) << row;
    EXPECT_NEAR(solid, solid_stages, 0.01) << row;
    EXPECT_GE(v[5], 0) << row;  // startup, outside the total
  }
}

// Workers forked from the screener (the default) and workers that exec
// `demold analyze` (--exec-workers) store the same faces and features.
TEST_F(Screen, ForkedWorkersGiveTheRowsOfExecutedOnes) {
  const fs::path in = dir_ / "in";
  fs::create_directories(in);
  for (const char* part : {"plain_box.step", "free_rod.step"})
    fs::copy(root_ / "parts" / part, in / part);
  const std::string faces =
      "SELECT p.path, f.face_id, f.access, f.element, f.accessible_fraction "
      "FROM face f JOIN part p ON p.id = f.part_id ORDER BY 1, 2";
  const std::string features =
      "SELECT p.path, t.feature_id, t.type, t.faces, t.release_direction "
      "FROM feature t JOIN part p ON p.id = t.part_id ORDER BY 1, 2";
  std::map<std::string, std::vector<std::string>> rows;
  for (const char* how : {"", " --exec-workers"}) {
    const fs::path db = dir_ / ("r" + std::to_string(rows.size()) + ".db");
    std::string out;
    ASSERT_EQ(run("screen " + in.string() + " -o " + db.string() + how, &out),
              0)
        << out;
    rows[how] = query(db, faces);
    const auto f = query(db, features);
    rows[how].insert(rows[how].end(), f.begin(), f.end());
  }
  EXPECT_GT(rows[""].size(), 10u);
  EXPECT_EQ(rows[""], rows[" --exec-workers"]);
}

TEST_F(Screen, ShardsMergeToTheUnshardedRun) {
  const std::string in = (root_ / "parts").string();
  ASSERT_EQ(run("screen " + in + " -o " + (dir_ / "all.db").string()), 0);
  std::string merge_args;
  for (int i = 1; i <= 3; ++i) {
    const fs::path db = dir_ / ("s" + std::to_string(i) + ".db");
    ASSERT_EQ(run("screen " + in + " -o " + db.string() + " --shard " +
                  std::to_string(i) + "/3"),
              0);
    merge_args += " " + db.string();
  }
  // SLURM_ARRAY_* picks the same shard as --shard.
  ASSERT_EQ(run("screen " + in + " -o " + (dir_ / "env.db").string(), nullptr,
                "SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=4 "
                "SLURM_ARRAY_TASK_COUNT=3"),
            0);
  const std::string cols =
      "SELECT path, solid_index, status, faces, undercut_faces, side_cores "
      "FROM part ORDER BY path, solid_index";
  EXPECT_EQ(query(dir_ / "env.db", cols), query(dir_ / "s2.db", cols));
  ASSERT_EQ(run("merge " + (dir_ / "merged.db").string() + merge_args), 0);
  const auto merged = query(dir_ / "merged.db", cols);
  EXPECT_EQ(merged, query(dir_ / "all.db", cols));
  EXPECT_EQ(merged.size(), static_cast<size_t>(good_));
  EXPECT_EQ(query(dir_ / "merged.db", "SELECT COUNT(*) FROM run")[0], "3");
  EXPECT_EQ(query(dir_ / "merged.db", "SELECT COUNT(*) FROM face")[0],
            query(dir_ / "all.db", "SELECT COUNT(*) FROM face")[0]);
  // Draft classes, side actions and parting loops survive the merge.
  const std::string added =
      "SELECT (SELECT COUNT(*) FROM face WHERE draft_class IS NOT NULL), "
      "(SELECT COUNT(*) FROM feature WHERE side_action IS NOT NULL), "
      "(SELECT SUM(parting_loops) FROM part)";
  const auto added_all = query(dir_ / "all.db", added);
  EXPECT_EQ(query(dir_ / "merged.db", added), added_all);
  ASSERT_EQ(added_all.size(), 1u);
  const std::string faces =
      query(dir_ / "all.db", "SELECT COUNT(*) FROM face")[0];
  EXPECT_EQ(added_all[0].substr(0, added_all[0].find('|')), faces)
      << "every face has a draft class: " << added_all[0];
  EXPECT_EQ(added_all[0].find("|0|"), std::string::npos)
      << "some feature has a side action: " << added_all[0];
  // Merging again adds nothing.
  std::string out;
  ASSERT_EQ(run("merge " + (dir_ / "merged.db").string() + merge_args, &out),
            0);
  EXPECT_NE(out.find(": 0 part rows added"), std::string::npos) << out;
}

// Pids of the running `demold analyze` workers whose parent is `parent`.
std::vector<pid_t> workers_of(pid_t parent) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string pid, comm, state;
    pid_t ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    // Every child of a screener is a worker (a fork of it, or an exec of
    // `demold analyze` with --exec-workers).
    if (ppid == parent && state != "Z" && state != "X")
      out.push_back(std::stoi(pid));
  }
  return out;
}

pid_t start_screen(const std::string& args, double delay_s) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("DEMOLD_TEST_DELAY_S", std::to_string(delay_s).c_str(), 1);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    std::vector<std::string> words{DEMOLD_EXE};
    std::istringstream in(args);
    for (std::string w; in >> w;) words.push_back(w);
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(DEMOLD_EXE, argv.data());
    _exit(127);
  }
  return pid;
}

TEST_F(Screen, AKilledWorkerCostsOnlyItsPart) {
  const fs::path db = dir_ / "r.db";
  const pid_t screen = start_screen(
      "screen " + (root_ / "parts").string() + " -o " + db.string() + " -j 2",
      1.5);
  std::vector<pid_t> workers;
  for (int i = 0; i < 200 && workers.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    workers = workers_of(screen);
  }
  ASSERT_FALSE(workers.empty());
  kill(workers[0], SIGKILL);
  int status = 0;
  waitpid(screen, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(query(db, "SELECT COUNT(DISTINCT path) FROM part")[0],
            std::to_string(good_));
  const auto crashed =
      query(db, "SELECT error FROM part WHERE status = 'error'");
  ASSERT_EQ(crashed.size(), 1u);
  EXPECT_NE(crashed[0].find("signal 9"), std::string::npos) << crashed[0];
}

TEST_F(Screen, AKilledScreenerResumesWithEveryPartOnce) {
  const fs::path db = dir_ / "r.db";
  const std::string args =
      "screen " + (root_ / "parts").string() + " -o " + db.string() + " -j 2";
  const pid_t screen = start_screen(args, 0.4);
  // Kill it -9 once a few parts are in.
  for (int i = 0; i < 500; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto n = query(db, "SELECT COUNT(*) FROM part");
    if (!n.empty() && std::stoi(n[0]) >= 3) break;
  }
  kill(screen, SIGKILL);
  waitpid(screen, nullptr, 0);
  const int before = std::stoi(query(db, "SELECT COUNT(*) FROM part")[0]);
  EXPECT_GE(before, 3);
  EXPECT_LT(before, good_);
  std::string out;
  ASSERT_EQ(run(args, &out), 0) << out;
  EXPECT_NE(out.find(std::to_string(before) + " already done"),
            std::string::npos)
      << out;
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM part")[0], std::to_string(good_));
  EXPECT_EQ(query(db,
                  "SELECT COUNT(*) FROM (SELECT path FROM part GROUP BY path "
                  "HAVING COUNT(*) > 1)")[0],
            "0");
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM part WHERE status != 'ok'")[0],
            "0");
}

TEST_F(Screen, TimeoutGivesATimeoutRow) {
  const fs::path db = dir_ / "r.db";
  const fs::path one = dir_ / "one";
  fs::create_directories(one);
  fs::copy(root_ / "parts" / "plain_box.step", one / "plain_box.step");
  ASSERT_EQ(
      run("screen " + one.string() + " -o " + db.string() + " --timeout 0.3",
          nullptr, "DEMOLD_TEST_DELAY_S=5"),
      0);
  EXPECT_EQ(query(db, "SELECT status, error_code FROM part")[0], "error|7");
}

}  // namespace

namespace {

TEST_F(Screen, CtrlCStopsCleanlyKeepingFinishedRows) {
  const fs::path db = dir_ / "r.db";
  const pid_t screen = start_screen(
      "screen " + (root_ / "parts").string() + " -o " + db.string() + " -j 2",
      0.4);
  for (int i = 0; i < 500; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto n = query(db, "SELECT COUNT(*) FROM part");
    if (!n.empty() && std::stoi(n[0]) >= 2) break;
  }
  kill(screen, SIGINT);
  int status = 0;
  waitpid(screen, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const int kept = std::stoi(query(db, "SELECT COUNT(*) FROM part")[0]);
  EXPECT_GE(kept, 2);
  EXPECT_LT(kept, good_);
  // Every kept row is a finished part, none an error made by the stop.
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM part WHERE status != 'ok'")[0],
            "0");
  // No worker is left behind: none still writes to this screener's folder.
  const std::string mark = "demold-screen-" + std::to_string(screen) + "/";
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    EXPECT_EQ(slurp(e.path() / "cmdline").find(mark), std::string::npos)
        << name;
  }
}

}  // namespace

namespace {

TEST_F(Screen, MergeKeepsThumbnails) {
  const fs::path two = dir_ / "two";
  fs::create_directories(two);
  fs::copy(root_ / "parts" / "plain_box.step", two / "plain_box.step");
  fs::copy(root_ / "parts" / "free_rod.step", two / "free_rod.step");
  std::string merge_args;
  for (int i = 1; i <= 2; ++i) {
    const fs::path db = dir_ / ("s" + std::to_string(i) + ".db");
    ASSERT_EQ(run("screen " + two.string() + " -o " + db.string() +
                  " --thumbnails --shard " + std::to_string(i) + "/2"),
              0);
    merge_args += " " + db.string();
  }
  const fs::path merged = dir_ / "merged.db";
  ASSERT_EQ(run("merge " + merged.string() + merge_args), 0);
  EXPECT_EQ(query(merged, "SELECT COUNT(*) FROM part")[0], "2");
  // Every part row keeps its picture, under its new id.
  EXPECT_EQ(query(merged,
                  "SELECT COUNT(*) FROM part p JOIN image i ON "
                  "i.part_id = p.id WHERE length(i.png) > 100")[0],
            "2");
}

}  // namespace

namespace {

// --thumbnails on a finished database renders the pictures it lacks, and
// leaves the rows as they were.
TEST_F(Screen, ThumbnailsOnAFinishedDatabaseAddTheMissingPictures) {
  const fs::path two = dir_ / "two";
  fs::create_directories(two);
  fs::copy(root_ / "parts" / "plain_box.step", two / "plain_box.step");
  fs::copy(root_ / "parts" / "free_rod.step", two / "free_rod.step");
  std::ofstream(two / "empty.step");  // an error row: no picture to make
  const fs::path db = dir_ / "r.db";
  ASSERT_EQ(run("screen " + two.string() + " -o " + db.string()), 0);
  const std::string rows_sql =
      "SELECT id, run_id, path, status, finished_at FROM part ORDER BY id";
  const auto rows = query(db, rows_sql);
  ASSERT_EQ(rows.size(), 3u);
  std::string out;
  ASSERT_EQ(
      run("screen " + two.string() + " -o " + db.string() + " --thumbnails",
          &out),
      0)
      << out;
  EXPECT_NE(out.find("3 already done"), std::string::npos) << out;
  EXPECT_NE(out.find("pictures added for 2 runs already done"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("--force redoes them"), std::string::npos) << out;
  EXPECT_EQ(query(db, rows_sql), rows);
  EXPECT_EQ(query(db,
                  "SELECT p.status, length(i.png) > 100 FROM part p JOIN "
                  "image i ON i.part_id = p.id"),
            (std::vector<std::string>{"ok|1", "ok|1"}));
  // Once they are there, nothing more to do.
  ASSERT_EQ(
      run("screen " + two.string() + " -o " + db.string() + " --thumbnails",
          &out),
      0);
  EXPECT_EQ(out.find("pictures added"), std::string::npos) << out;
  EXPECT_NE(out.find("--force redoes them"), std::string::npos) << out;
}

TEST_F(Screen, ReportComparesFastAndExactRunsOfTheSameParts) {
  const fs::path two = dir_ / "two";
  fs::create_directories(two);
  fs::copy(root_ / "parts" / "plain_box.step", two / "plain_box.step");
  fs::copy(root_ / "parts" / "box_through_side_hole.step",
           two / "box_through_side_hole.step");
  const fs::path db = dir_ / "r.db";
  ASSERT_EQ(run("screen " + two.string() + " -o " + db.string()), 0);
  ASSERT_EQ(
      run("screen " + two.string() + " -o " + db.string() + " --mode exact"),
      0);
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM part WHERE mode = 'exact'")[0],
            "2");
  std::string report;
  ASSERT_EQ(run("report " + db.string(), &report), 0);
  // 6 + 7 faces, on which fast and exact agree on these simple parts.
  EXPECT_NE(
      report.find("exact: 2 solids, 13 faces, agreement 100.00% of faces"),
      std::string::npos)
      << report;
  EXPECT_NE(report.find("hybrid: no part screened both ways"),
            std::string::npos);
  EXPECT_EQ(report.find("faces differ"), std::string::npos) << report;
  // Where they differ, the report names the solid and its faces: fast made
  // two faces of the box a side core, one face of the holed box additional.
  exec(db,
       "UPDATE face SET element = 'side_core', access = "
       "'fully_inaccessible' WHERE face_id IN (2, 5) AND part_id = (SELECT "
       "id FROM part WHERE mode = 'fast' AND path LIKE '%plain_box.step'); "
       "UPDATE face SET element = 'additional' WHERE face_id = 3 AND part_id "
       "= (SELECT id FROM part WHERE mode = 'fast' AND path LIKE "
       "'%box_through_side_hole.step')");
  // The exact classes of the box's two faces, which the report sets against.
  const auto exact_box = query(
      db,
      "SELECT f.face_id, f.element FROM face f JOIN part p ON p.id = "
      "f.part_id WHERE p.mode = 'exact' AND p.path LIKE '%plain_box.step' "
      "AND f.face_id IN (2, 5) ORDER BY f.face_id");
  ASSERT_EQ(exact_box.size(), 2u);
  ASSERT_EQ(run("report " + db.string(), &report), 0);
  const std::string box =
      (two / "plain_box.step").string() + " #1 [0.0,0.0,1.0]";
  const std::string holed =
      (two / "box_through_side_hole.step").string() + " #1 [0.0,0.0,1.0]";
  // Most differing faces first.
  const size_t at_box = report.find("    " + box + ": 2 faces differ\n");
  const size_t at_holed = report.find("    " + holed + ": 1 faces differ\n");
  ASSERT_NE(at_box, std::string::npos) << report;
  ASSERT_NE(at_holed, std::string::npos) << report;
  EXPECT_LT(at_box, at_holed);
  // Each face on the line of its pair of classes, between the box's heading
  // and the holed box's.
  const std::string box_lines = report.substr(at_box, at_holed - at_box);
  for (const std::string& f : exact_box) {
    const std::string id = f.substr(0, f.find('|'));
    const std::string exact = f.substr(f.find('|') + 1);
    const size_t line =
        box_lines.find("      fast side_core FI, exact " + exact + " ");
    ASSERT_NE(line, std::string::npos) << f << "\n" << report;
    const std::string text =
        box_lines.substr(line, box_lines.find('\n', line) - line);
    const std::string ids = " " + text.substr(text.find("): ") + 2) + " ";
    EXPECT_NE(ids.find(" " + id + " "), std::string::npos) << text;
  }
  EXPECT_NE(report.find("      fast additional "), std::string::npos) << report;
  EXPECT_NE(report.find("1 faces (", at_holed), std::string::npos);
  EXPECT_NE(report.find("exact: 2 solids, 13 faces, agreement 76.92% of faces"),
            std::string::npos)
      << report;
  // --top 1 keeps the solid with the most, and says what it left.
  ASSERT_EQ(run("report " + db.string() + " --top 1", &report), 0);
  EXPECT_NE(report.find(box + ": 2 faces differ"), std::string::npos);
  EXPECT_EQ(report.find(holed + ": 1 faces differ"), std::string::npos);
  EXPECT_NE(report.find("... and 1 more solids (--top 2 lists them)"),
            std::string::npos)
      << report;
}

// The ranked solids: --top rows, in --sort order, each with its mode.
TEST_F(Screen, ReportRanksSolidsByTheSortKeyWithTheirMode) {
  const fs::path db = dir_ / "r.db";
  ASSERT_EQ(run("screen " + (root_ / "parts").string() + " -o " + db.string()),
            0);
  struct Key {
    std::string sort, column;
  };
  for (const Key& key :
       {Key{"side_cores", "side_cores"},
        Key{"undercut_share", "undercut_area_share"}, Key{"time", "wall_ms"}}) {
    std::string report;
    ASSERT_EQ(
        run("report " + db.string() + " --top 4 --sort " + key.sort, &report),
        0);
    const auto rows = section(report, "solids by ");
    ASSERT_EQ(rows.size(), 5u) << report;  // a header and 4 solids
    // The 4 listed are the 4 largest: none left out is larger.
    const auto largest = query(db, "SELECT path, " + key.column +
                                       " FROM part WHERE status = 'ok' ORDER "
                                       "BY " +
                                       key.column + " DESC LIMIT 5");
    ASSERT_EQ(largest.size(), 5u);
    for (int i = 1; i <= 4; ++i) {
      EXPECT_EQ(rows[i].rfind("  fast ", 0), 0u) << rows[i];
      const std::string& q = largest[i - 1];
      const std::string value = q.substr(q.find('|') + 1);
      const std::string path = q.substr(0, q.find('|'));
      // Ties may swap: a listed path has the value of the i-th largest.
      const auto listed = query(
          db, "SELECT " + key.column + " FROM part WHERE status = 'ok' AND '" +
                  rows[i] + "' LIKE '%' || path || ' #%'");
      ASSERT_EQ(listed.size(), 1u) << rows[i];
      EXPECT_EQ(listed[0], value)
          << key.sort << ": " << rows[i] << " vs " << path;
    }
  }
  std::string out;
  EXPECT_EQ(run("report " + db.string() + " --sort size", &out), 2) << out;
  EXPECT_EQ(run("report " + db.string() + " --top 0", &out), 2) << out;
}

}  // namespace

namespace {

// Live (not zombie) processes whose command line contains `mark`.
TEST_F(Screen, ConcurrentScreenersScreenEveryPartOnce) {
  const fs::path db = dir_ / "r.db";
  const std::string args =
      "screen " + (root_ / "parts").string() + " -o " + db.string() + " -j 1";
  const pid_t a = start_screen(args, 0.3);
  const pid_t b = start_screen(args, 0.3);
  for (pid_t p : {a, b}) {
    int status = 0;
    waitpid(p, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM part")[0], std::to_string(good_));
  EXPECT_EQ(query(db,
                  "SELECT COUNT(*) FROM (SELECT path FROM part GROUP BY path "
                  "HAVING COUNT(*) > 1)")[0],
            "0");
  // Both took a share: the runs overlapped, and the claims parted them.
  EXPECT_EQ(query(db, "SELECT COUNT(DISTINCT run_id) FROM part")[0], "2");
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM claim")[0], "0");
}

TEST_F(Screen, WorkersDieWithAKilledScreener) {
  const fs::path db = dir_ / "r.db";
  const pid_t screen = start_screen(
      "screen " + (root_ / "parts").string() + " -o " + db.string() + " -j 2",
      30);
  std::vector<pid_t> workers;
  // Each worker is a supervisor and its analysing child: wait for both.
  for (int i = 0; i < 500 && workers.size() < 4; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    workers.clear();
    for (pid_t w : workers_of(screen)) {
      workers.push_back(w);
      for (pid_t c : workers_of(w)) workers.push_back(c);
    }
  }
  ASSERT_GE(workers.size(), 2u);
  kill(screen, SIGKILL);
  waitpid(screen, nullptr, 0);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  for (pid_t w : workers) {
    std::ifstream stat("/proc/" + std::to_string(w) + "/stat");
    std::string pid, comm, state = "gone";
    stat >> pid >> comm >> state;
    EXPECT_TRUE(state == "gone" || state == "Z" || state == "X")
        << "worker " << w << " outlived its screener (" << state << ")";
  }
}

TEST_F(Screen, FoldersOfDeadScreenersAreRemoved) {
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const fs::path stale =
      fs::temp_directory_path() / ("demold-screen-" + std::to_string(dead));
  fs::create_directories(stale);
  std::ofstream(stale / "0.json") << "{}";
  const fs::path one = dir_ / "one";
  fs::create_directories(one);
  fs::copy(root_ / "parts" / "plain_box.step", one / "plain_box.step");
  ASSERT_EQ(run("screen " + one.string() + " -o " + (dir_ / "r.db").string()),
            0);
  EXPECT_FALSE(fs::exists(stale));
}

TEST_F(Screen, MaxMemoryStopsAWorkerWithAnOutOfMemoryRow) {
  const fs::path one = dir_ / "one";
  fs::create_directories(one);
  fs::copy(root_ / "parts" / "plain_box.step", one / "plain_box.step");
  ASSERT_EQ(run("screen " + one.string() + " -o " +
                (dir_ / "small.db").string() + " --max-memory 150"),
            0);
  EXPECT_EQ(query(dir_ / "small.db", "SELECT status, error_code FROM part")[0],
            "error|8");
  // The same part under a roomy cap is analyzed: the cap is what stopped it.
  ASSERT_EQ(run("screen " + one.string() + " -o " +
                (dir_ / "roomy.db").string() + " --max-memory 4000"),
            0);
  EXPECT_EQ(query(dir_ / "roomy.db", "SELECT status FROM part")[0], "ok");
}

TEST_F(Screen, ScratchDatabaseIsPublishedAsSnapshots) {
  const fs::path scratch = dir_ / "scratch";
  const fs::path out = dir_ / "shared" / "r.db";
  fs::create_directories(out.parent_path());
  const std::string args = "screen " + (root_ / "parts").string() + " -o " +
                           out.string() + " -j 2 --scratch " +
                           scratch.string() + " --snapshot-every 2";
  // Killed after its first snapshots: the output holds whole batches.
  const pid_t screen = start_screen(args, 0.4);
  for (int i = 0; i < 1000; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto n = query(out, "SELECT COUNT(*) FROM part");
    if (!n.empty() && std::stoi(n[0]) >= 4) break;
  }
  kill(screen, SIGKILL);
  waitpid(screen, nullptr, 0);
  const int before = std::stoi(query(out, "SELECT COUNT(*) FROM part")[0]);
  EXPECT_GE(before, 4);
  EXPECT_LT(before, good_);
  EXPECT_EQ(before % 2, 0);  // whole batches of two
  // The next run resumes from the snapshot and publishes everything.
  std::string text;
  ASSERT_EQ(run(args, &text), 0) << text;
  EXPECT_NE(text.find(std::to_string(before) + " already done"),
            std::string::npos)
      << text;
  EXPECT_EQ(query(out, "SELECT COUNT(*) FROM part")[0], std::to_string(good_));
  EXPECT_EQ(query(out,
                  "SELECT COUNT(*) FROM (SELECT path FROM part GROUP BY path "
                  "HAVING COUNT(*) > 1)")[0],
            "0");
  // Published with a rollback journal (no WAL on a network filesystem), and
  // the finished run leaves nothing on scratch but the dead run's copy.
  EXPECT_EQ(query(out, "PRAGMA journal_mode")[0], "delete");
  EXPECT_FALSE(fs::exists(out.string() + "-wal"));
  int left = 0;
  for (const auto& e : fs::directory_iterator(scratch))
    left += e.path().filename().string().find(
                "demold-" + std::to_string(screen) + "-") != 0;
  EXPECT_EQ(left, 0);
}

}  // namespace

namespace {

TEST_F(Screen, AManifestListingAPartTwiceGivesTwoResults) {
  const fs::path manifest = dir_ / "list.txt";
  {
    std::ofstream m(manifest);
    m << (root_ / "parts" / "plain_box.step").string() << " +z\n";
    m << (root_ / "parts" / "plain_box.step").string() << " +x\n";
    m << (root_ / "parts" / "plain_box.step").string() << " +z  # again\n";
  }
  const fs::path db = dir_ / "r.db";
  std::string out;
  ASSERT_EQ(run("screen " + manifest.string() + " -o " + db.string() +
                    " --export csv",
                &out),
            0)
      << out;
  EXPECT_EQ(query(db, "SELECT direction FROM part ORDER BY direction"),
            (std::vector<std::string>{"[0.0,0.0,1.0]", "[1.0,0.0,0.0]"}));
  EXPECT_NE(out.find("screened 2 files"), std::string::npos) << out;
  EXPECT_NE(out.find("exported the part table to " + db.string() + ".csv"),
            std::string::npos)
      << out;
  // Again: nothing to do, and the hint says how to redo it.
  ASSERT_EQ(run("screen " + manifest.string() + " -o " + db.string(), &out), 0);
  EXPECT_NE(out.find("2 already done"), std::string::npos) << out;
  EXPECT_NE(out.find("--force redoes them"), std::string::npos) << out;
}

TEST_F(Screen, AnEmptyFolderIsAWarning) {
  const fs::path empty = dir_ / "empty";
  fs::create_directories(empty);
  std::string out;
  ASSERT_EQ(
      run("screen " + empty.string() + " -o " + (dir_ / "r.db").string(), &out),
      0);
  EXPECT_NE(out.find("demold: warning: no STEP, IGES or BREP file"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("screened 0 files"), std::string::npos) << out;
}

}  // namespace
