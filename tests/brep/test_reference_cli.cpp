// `demold reference`: its JSON is shaped like the report's faces, and bad
// input gets its own exit code.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "reference_shapes.hpp"

namespace demold::test {
namespace {

int run(const std::string& args, const std::string& out) {
  const std::string cmd =
      std::string(DEMOLD_EXE) + " " + args + " >" + out + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ReferenceCli, JsonHasTheReportsFaceFieldsAndChecksReleases) {
  ScratchDir dir;
  const std::string part = dir.file("plate.brep");
  write_brep(pocket_plate(30, 10, 10, 20, 10, 20, 5), part);
  // A hand-written report: one verified release along +z of the pocket's
  // floor (free) and one along -z (blocked by the plate).
  const std::string report = dir.file("report.json");
  {
    const TopoDS_Shape solid = read_back(part);
    const FaceId floor = planar_faces(solid, {0, 0, 1}, 5).at(0);
    nlohmann::json j = {{"mode", "hand"},
                        {"solids",
                         {{{"index", 1},
                           {"features",
                            {{{"id", 1},
                              {"verified", true},
                              {"faces", {floor}},
                              {"release_direction", {0, 0, 1}}},
                             {{"id", 2},
                              {"verified", true},
                              {"faces", {floor}},
                              {"release_direction", {0, 0, -1}}},
                             {{"id", 3},
                              {"verified", false},
                              {"faces", {floor}},
                              {"release_direction", {0, 0, -1}}}}}}}}};
    std::ofstream(report) << j.dump();
  }
  const std::string json = dir.file("ref.json");
  ASSERT_EQ(run("reference " + part +
                    " -d +x -q --samples-per-face 32 --samples-per-solid 2000 "
                    "--json " +
                    json + " --releases " + report,
                dir.file("out")),
            0)
      << slurp(dir.file("out"));
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["schema"], "demold.reference/1");
  const auto& faces = j["solids"][0]["faces"];
  ASSERT_EQ(faces.size(), 11u);
  int inaccessible = 0;
  for (const auto& f : faces) {
    for (const char* key :
         {"id", "area", "access", "accessible_fraction", "samples", "blocked"})
      EXPECT_TRUE(f.contains(key)) << key;
    inaccessible += f["access"] == "fully_inaccessible";
  }
  EXPECT_EQ(inaccessible, 5);  // the pocket's floor and four walls
  ASSERT_EQ(j["releases"].size(), 2u);
  EXPECT_EQ(j["releases"][0]["label"], "hand");
  EXPECT_TRUE(j["releases"][0]["free"].get<bool>());
  EXPECT_FALSE(j["releases"][1]["free"].get<bool>());
}

TEST(ReferenceCli, BadInputGetsItsOwnExitCode) {
  ScratchDir dir;
  EXPECT_EQ(
      run("reference " + dir.file("missing.step") + " -d z", dir.file("out")),
      3)
      << slurp(dir.file("out"));
  const std::string part = dir.file("plate.brep");
  write_brep(pocket_plate(30, 10, 10, 20, 10, 20, 5), part);
  const std::string junk = dir.file("junk.json");
  std::ofstream(junk) << "not json";
  EXPECT_EQ(
      run("reference " + part + " -d z --releases " + junk, dir.file("out")), 2)
      << slurp(dir.file("out"));
  EXPECT_EQ(run("reference " + part + " -d 0,0,0", dir.file("out")), 6)
      << slurp(dir.file("out"));
}

}  // namespace
}  // namespace demold::test
