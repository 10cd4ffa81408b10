// Meshes on the command line: exit codes (an open mesh: no_solid; exact,
// hybrid and compare on a mesh: bad_option), fast by default, --mesh-out,
// render, and a mesh-only catalogue screened into the same database and HTML
// report as its STEP twin.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliRun {
  int code = -1;
  std::string out, err;
};

CliRun run(const std::string& args) {
  const fs::path o = fs::temp_directory_path() /
                     ("demold_mesh_cli_" + std::to_string(getpid()) + ".out");
  const fs::path e = fs::temp_directory_path() /
                     ("demold_mesh_cli_" + std::to_string(getpid()) + ".err");
  const std::string cmd = std::string(DEMOLD_EXE) + " " + args + " >" +
                          o.string() + " 2>" + e.string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(o);
  r.err = slurp(e);
  fs::remove(o);
  fs::remove(e);
  return r;
}

std::vector<std::string> query(const fs::path& db, const std::string& sql) {
  std::vector<std::string> rows;
  sqlite3* h = nullptr;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) !=
      SQLITE_OK) {
    sqlite3_close(h);
    return rows;
  }
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(h, sql.c_str(), -1, &st, nullptr) == SQLITE_OK)
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::string row;
      for (int c = 0; c < sqlite3_column_count(st); ++c) {
        const unsigned char* t = sqlite3_column_text(st, c);
        row += (c ? "|" : "") +
               std::string(t ? reinterpret_cast<const char*>(t) : "");
      }
      rows.push_back(row);
    }
  sqlite3_finalize(st);
  sqlite3_close(h);
  return rows;
}

class MeshCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() /
           ("demold_mesh_cli_parts_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    const std::string cmd = std::string(DEMOLD_DATASETS_EXE) + " " +
                            dir_.string() + " --stl 2e-4 2>/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream cat(dir_ / "catalogue.tsv");
    std::string line;
    std::getline(cat, line);
    while (std::getline(cat, line)) {
      std::istringstream row(line);
      std::string file, direction, name;
      std::getline(row, file, '\t');
      std::getline(row, direction, '\t');
      std::getline(row, name, '\t');
      directions_[name] = direction;
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string stl(const std::string& name) {
    return (dir_ / (name + ".stl")).string();
  }
  static fs::path dir_;
  static std::map<std::string, std::string> directions_;
};
fs::path MeshCli::dir_;
std::map<std::string, std::string> MeshCli::directions_;

TEST_F(MeshCli, OpenMeshExitsWithNoSolid) {
  const fs::path open = dir_ / "open.stl";
  {
    std::ofstream out(open);
    out << "solid open\n";
    // Two triangles of a square: a sheet, no volume.
    const double v[2][3][3] = {{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}},
                               {{0, 0, 0}, {10, 10, 0}, {0, 10, 0}}};
    for (const auto& t : v) {
      out << "facet normal 0 0 1\nouter loop\n";
      for (const auto& p : t)
        out << "vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
      out << "endloop\nendfacet\n";
    }
    out << "endsolid open\n";
  }
  const CliRun r = run("analyze " + open.string() + " -d +z");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("no_solid"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bounds no volume"), std::string::npos) << r.err;
}

TEST_F(MeshCli, RepairWarningsGoToStderrAndTheReport) {
  const fs::path flipped = dir_ / "flipped.obj";
  {
    // A cube whose first facet is wound the wrong way.
    std::ofstream out(flipped);
    for (int i = 0; i < 8; ++i)
      out << "v " << (i & 1) * 10 << " " << ((i >> 1) & 1) * 10 << " "
          << ((i >> 2) & 1) * 10 << "\n";
    const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                         {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    bool first = true;
    for (const auto& f : q) {
      if (first)
        out << "f " << f[0] + 1 << " " << f[2] + 1 << " " << f[1] + 1 << "\n";
      else
        out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
      first = false;
      out << "f " << f[0] + 1 << " " << f[2] + 1 << " " << f[3] + 1 << "\n";
    }
  }
  const CliRun r = run("analyze " + flipped.string() + " -d +z --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("demold: warning: solid 1: flipped normals"),
            std::string::npos)
      << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_EQ(j["solids"][0]["faces"].size(), 6u);
}

TEST_F(MeshCli, ExactHybridAndCompareOnAMeshAreBadOptions) {
  const std::string part = stl("t_slot");
  for (const std::string mode : {"hybrid", "exact"}) {
    const CliRun r = run("analyze " + part + " -d +z --mode " + mode);
    EXPECT_EQ(r.code, 2) << mode << ": " << r.err;
    EXPECT_NE(r.err.find("only --mode fast"), std::string::npos) << r.err;
  }
  const CliRun c = run("compare " + part + " -d +z");
  EXPECT_EQ(c.code, 2) << c.err;
  EXPECT_NE(c.err.find("compare needs a B-rep"), std::string::npos) << c.err;
  // Without --mode a mesh runs fast, as --help says.
  const CliRun f = run("analyze " + part + " -d +z --json -");
  ASSERT_EQ(f.code, 0) << f.err;
  const auto j = nlohmann::json::parse(f.out);
  EXPECT_EQ(j["mode"], "fast");
  EXPECT_EQ(j["format"], "stl");
  EXPECT_NE(run("analyze --help").out.find("fast, its default"),
            std::string::npos);
}

TEST_F(MeshCli, MeshOutWritesTheClassesAsFaceProperties) {
  const std::string part = stl("t_slot");
  const fs::path om = dir_ / "t_slot.om", ply = dir_ / "t_slot.ply";
  const std::string d = " -d " + directions_.at("t_slot") + " -q";
  ASSERT_EQ(run("analyze " + part + d + " --mesh-out " + om.string()).code, 0);
  ASSERT_EQ(run("analyze " + part + d + " --mesh-out " + ply.string() +
                " --json " + (dir_ / "t.json").string())
                .code,
            0);
  EXPECT_EQ(
      run("analyze " + part + d + " --mesh-out " + (dir_ / "t.obj").string())
          .code,
      2);
  const std::string header = slurp(ply).substr(0, 2000);
  for (const char* p : {"face_id", "element", "access", "feature_id"})
    EXPECT_NE(header.find(p), std::string::npos) << p;
  // Read back: every triangle's element is its face's, as in the report.
  using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;
  Mesh m;
  OpenMesh::FPropHandleT<int> id, element, feature;
  m.add_property(id, "face_id");
  m.add_property(element, "element");
  m.add_property(feature, "feature_id");
  ASSERT_TRUE(OpenMesh::IO::read_mesh(m, om.string()));
  const auto report =
      nlohmann::json::parse(slurp(dir_ / "t.json"))["solids"][0];
  const auto& faces = report["faces"];
  const std::vector<std::string> names = {"cavity", "core", "core_cavity",
                                          "side_core", "additional"};
  int side = 0;
  for (auto f : m.faces()) {
    const int face = m.property(id, f);
    ASSERT_GE(face, 1);
    ASSERT_LE(face, static_cast<int>(faces.size()));
    EXPECT_EQ(names.at(m.property(element, f)), faces[face - 1]["element"]);
    side += m.property(element, f) == 3 && m.property(feature, f) > 0;
  }
  EXPECT_GT(side, 0) << "the slot's side core faces carry its feature";
}

TEST_F(MeshCli, RenderTakesAMesh) {
  const fs::path png = dir_ / "r.png";
  const CliRun r = run("render " + stl("box_top_pocket") + " -d +z -o " +
                       png.string() + " --size 320x120");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(fs::file_size(png), 1000u);
}

TEST_F(MeshCli, MeshOnlyCatalogueScreensLikeItsStepTwin) {
  const fs::path meshes = dir_ / "meshes", steps = dir_ / "steps";
  fs::create_directories(meshes);
  fs::create_directories(steps);
  std::ofstream mm(meshes / "catalogue.txt"), sm(steps / "catalogue.txt");
  for (const auto& [name, direction] : directions_) {
    fs::copy(dir_ / (name + ".stl"), meshes / (name + ".stl"));
    fs::copy(dir_ / (name + ".step"), steps / (name + ".step"));
    mm << name << ".stl " << direction << "\n";
    sm << name << ".step " << direction << "\n";
  }
  mm.close();
  sm.close();
  const fs::path mdb = dir_ / "meshes.db", sdb = dir_ / "steps.db";
  CliRun r = run("screen " + (meshes / "catalogue.txt").string() + " -o " +
                 mdb.string() + " -j 2");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  r = run("screen " + (steps / "catalogue.txt").string() + " -o " +
          sdb.string() + " -j 2");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string sql =
      "SELECT replace(replace(path, rtrim(path, replace(path, '/', '')), ''), "
      "'.stl', '.step'), status, side_cores, undercut_faces FROM part ORDER BY "
      "1";
  const auto mesh_rows = query(mdb, sql), step_rows = query(sdb, sql);
  ASSERT_EQ(mesh_rows.size(), directions_.size());
  EXPECT_EQ(mesh_rows, step_rows);
  EXPECT_EQ(query(mdb, "SELECT COUNT(*) FROM part WHERE status = 'ok'")[0],
            std::to_string(directions_.size()));
  const fs::path html = dir_ / "html";
  r = run("report " + mdb.string() + " --html " + html.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(html / "index.html").find("t_slot.stl"), std::string::npos);
}

}  // namespace
