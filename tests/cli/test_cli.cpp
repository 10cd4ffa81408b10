// `demold analyze` end to end, as a user runs it: exit codes for each kind of
// bad input, machine-clean JSON on stdout, and the parts datasets/ makes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;  // exit status, or 128 + signal
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun run(const std::string& args) {
  static int counter = 0;
  const fs::path dir = fs::temp_directory_path();
  const fs::path out = dir / ("demold_cli_" + std::to_string(getpid()) + "_" +
                              std::to_string(counter) + ".out");
  const fs::path err = dir / ("demold_cli_" + std::to_string(getpid()) + "_" +
                              std::to_string(counter++) + ".err");
  const std::string cmd = std::string(DEMOLD_EXE) + " " + args + " >" +
                          out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

class Cli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() /
           ("demold_cli_parts_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    const std::string cmd =
        std::string(DEMOLD_DATASETS_EXE) + " " + dir_.string() + " 2>/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream cat(dir_ / "catalogue.tsv");
    std::string line;
    std::getline(cat, line);  // header
    while (std::getline(cat, line)) {
      std::istringstream row(line);
      std::string file, direction, name;
      std::getline(row, file, '\t');
      std::getline(row, direction, '\t');
      std::getline(row, name, '\t');
      parts_.push_back({file, direction});
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::string part(size_t i) {
    return (dir_ / parts_.at(i).first).string();
  }

  static fs::path dir_;
  static std::vector<std::pair<std::string, std::string>> parts_;
};
fs::path Cli::dir_;
std::vector<std::pair<std::string, std::string>> Cli::parts_;

TEST_F(Cli, AnalyzesEveryBundledPartWithCleanJsonOnStdout) {
  ASSERT_GE(parts_.size(), 8u);
  for (size_t i = 0; i < parts_.size(); ++i) {
    const CliRun r = run("analyze " + part(i) + " --direction " +
                         parts_[i].second + " --json -");
    ASSERT_EQ(r.code, 0) << parts_[i].first << ": " << r.err;
    // Nothing but the JSON document on stdout (OCCT's messenger silenced).
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out.substr(0, 300);
    EXPECT_EQ(j["schema"], "demold.report/2");
    ASSERT_EQ(j["solids"].size(), 1u) << parts_[i].first;
    for (const auto& f : j["solids"][0]["faces"]) {
      EXPECT_FALSE(f["access"].is_null())
          << parts_[i].first << " face " << f["id"];
      EXPECT_TRUE(f["element"].is_string());
    }
  }
}

TEST_F(Cli, JsonHasNullWhereAValueDoesNotApplyAndNoNoiseInDirections) {
  int without_release = 0;
  for (size_t i = 0; i < parts_.size(); ++i) {
    const CliRun r = run("analyze " + part(i) + " -d " + parts_[i].second +
                         " --mode fast --json -");
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const auto& f : j["solids"][0]["features"]) {
      const bool released = !f["release_direction"].is_null();
      for (const char* key : {"stroke", "projected_area", "depth"})
        EXPECT_EQ(f[key].is_null(), !released) << parts_[i].first << " " << key;
      without_release += !released;
      if (!released) continue;
      for (const auto& c : f["release_direction"])
        EXPECT_TRUE(c.get<double>() == 0.0 || std::abs(c.get<double>()) >= 1e-9)
            << parts_[i].first << ": " << f["release_direction"];
    }
  }
  EXPECT_GT(without_release, 0);  // the null case was seen
}

TEST_F(Cli, WritesTheTableAndAJsonFile) {
  const fs::path json = dir_ / "report.json";
  const CliRun r = run("analyze " + part(0) + " -d " + parts_[0].second +
                       " --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("summary:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("timings ms:"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["input"], part(0));
  // The CLI times its own start-up (the process began before analyze_file).
  EXPECT_GT(j["timings_ms"]["startup"].get<double>(), 0);
}

TEST_F(Cli, EachKindOfBadInputHasItsExitCode) {
  EXPECT_EQ(run("analyze /nonexistent/part.step -d +z").code, 3);
  const CliRun zero = run("analyze " + part(0) + " -d 0,0,0");
  EXPECT_EQ(zero.code, 6);
  EXPECT_NE(zero.err.find("invalid_direction"), std::string::npos) << zero.err;
  EXPECT_EQ(run("analyze " + part(0) + " -d nan,0,1").code, 6);
  EXPECT_EQ(run("analyze " + part(0) + " -d up").code, 6);
  EXPECT_EQ(run("analyze " + part(0) + " -d +z --samples -3").code, 2);
  EXPECT_EQ(run("analyze " + part(0) + " -d +z --no-such-flag").code, 2);
  EXPECT_EQ(run("analyze " + part(0)).code, 2);  // direction is required
  EXPECT_EQ(run("").code, 2);                    // no subcommand
  EXPECT_EQ(run("analyze " + part(0) + " -d +z --timeout 0.0001").code, 7);
  // An address-space cap far below what reading a part takes (it applies
  // once the process runs): out of memory, not an internal error.
  const CliRun oom = run("analyze " + part(0) + " -d +z --max-memory 1");
  EXPECT_EQ(oom.code, 8) << oom.err;
  EXPECT_NE(oom.err.find("out_of_memory"), std::string::npos) << oom.err;
  EXPECT_EQ(run("compare " + part(0) + " -d +z -q --max-memory 1").code, 8);
  EXPECT_EQ(run("analyze " + part(0) + " -d +z -q --max-memory 4000").code, 0);
}

TEST_F(Cli, TypoedOptionsAndCommandsAreNamedWithTheClosestMatch) {
  const CliRun option = run("analyze " + part(0) + " --direciton +z");
  EXPECT_EQ(option.code, 2);
  EXPECT_NE(option.err.find("unknown option '--direciton' of 'analyze' (did "
                            "you mean '--direction'?)"),
            std::string::npos)
      << option.err;
  const CliRun command = run("anlyze " + part(0) + " -d +z");
  EXPECT_EQ(command.code, 2);
  EXPECT_NE(command.err.find("unknown command 'anlyze' (did you mean "
                             "'analyze'?)"),
            std::string::npos)
      << command.err;
  // A word far from every option gets no guess, and "--opt=value" is known.
  EXPECT_EQ(run("analyze " + part(0) + " -d +z --zzzzzzzz").err.find("did you"),
            std::string::npos);
  EXPECT_EQ(run("analyze " + part(0) + " -d +z -q --mode=fast").code, 0);
}

TEST_F(Cli, NumbersMustBeFiniteAndInRange) {
  for (const std::string option :
       {"--band nan", "--band inf", "--band 50", "--band -1",
        "--deflection nan", "--deflection 0", "--max-memory nan",
        "--timeout nan", "--timeout -inf", "--read-timeout -1",
        "--samples 1e400", "--exact-timeout nan"}) {
    const CliRun r = run("analyze " + part(0) + " -d +z -q " + option);
    EXPECT_EQ(r.code, 2) << option << ": " << r.err;
    EXPECT_NE(r.err.find("must be a"), std::string::npos)
        << option << ": " << r.err;
    // Readable: no 300-digit DBL_MAX in the message.
    EXPECT_LT(r.err.size(), 200u) << option << ": " << r.err;
  }
  const CliRun screen = run("screen " + dir_.string() + " --timeout nan");
  EXPECT_EQ(screen.code, 2) << screen.err;
}

TEST_F(Cli, AnUnwritableOutputIsRefusedBeforeTheWork) {
  // The analysis would sleep 5 s first: a refusal after the work would show.
  setenv("DEMOLD_TEST_DELAY_S", "5", 1);
  for (const std::string& output : std::vector<std::string>{
           "--json /missing/dir/x.json", "--png /missing/dir/x.png",
           "--gltf /missing/dir/x.glb", "--json " + dir_.string()}) {
    const auto start = std::chrono::steady_clock::now();
    const CliRun r = run("analyze " + part(0) + " -d +z -q " + output);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    EXPECT_EQ(r.code, 2) << output << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write the"), std::string::npos) << r.err;
    EXPECT_LT(s, 4.0) << output;
  }
  unsetenv("DEMOLD_TEST_DELAY_S");
  const CliRun render =
      run("render " + part(0) + " -d +z -o /missing/dir/x.png");
  EXPECT_EQ(render.code, 2) << render.err;
}

TEST_F(Cli, AFullDiskIsAWriteFailure) {
  const std::string base =
      std::string(DEMOLD_EXE) + " analyze " + part(0) + " -d +z --mode fast";
  int status = std::system((base + " --json - >/dev/full 2>/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 10);
  status = std::system((base + " -q --json /dev/full 2>/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 10);
  status = std::system((base + " >/dev/full 2>/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 10);
}

TEST_F(Cli, BrokenFilesGetAnErrorNotACrash) {
  const fs::path junk = dir_ / "junk";
  fs::create_directories(junk);
  std::mt19937 rng(3);
  {
    std::ofstream(junk / "header_only.step")
        << "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n#1=GARBAGE(;\nENDSEC;\n";
    std::ofstream bytes(junk / "noise.stp", std::ios::binary);
    for (int i = 0; i < 8192; ++i) bytes.put(static_cast<char>(rng()));
    std::ofstream(junk / "empty.step");
    std::ofstream(junk / "empty.iges");
    std::ofstream(junk / "empty.brep");
    std::ofstream(junk / "part.txt") << "not a part";
    fs::create_directories(junk / "folder.step");
    // A real part cut in half.
    const std::string whole = slurp(part(0));
    std::ofstream(junk / "truncated.step") << whole.substr(0, whole.size() / 2);
  }
  for (const auto& entry : fs::directory_iterator(junk)) {
    const CliRun r = run("analyze " + entry.path().string() + " -d +z");
    EXPECT_TRUE(r.code == 3 || r.code == 4 || r.code == 5)
        << entry.path() << " exit " << r.code << ": " << r.err;
    // One line, naming the error.
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("demold: error: ", 0), 0u) << r.err;
  }
}

TEST(CliRealParts, NaturallyBrokenPartsGetTheirErrors) {
  const fs::path real = fs::path(DEMOLD_SHARED_DIR) / "datasets" / "real";
  if (!fs::exists(real / "MANIFEST.tsv")) GTEST_SKIP() << "no " << real;
  // No roots to transfer: no solid.
  const CliRun roots =
      run("analyze " + (real / "occt/bug29241.stp").string() + " -d +z");
  EXPECT_TRUE(roots.code == 3 || roots.code == 4) << roots.err;
  // Fails BRepCheck even after healing, unless the user allows it.
  const std::string trj7 = (real / "occt/trj7_b1-ec-214.stp").string();
  EXPECT_EQ(run("analyze " + trj7 + " -d +z -q").code, 5);
  EXPECT_EQ(run("analyze " + trj7 + " -d +z -q --allow-invalid").code, 0);
  // Surfaces only: no solid, unless sewing closes them into one.
  const CliRun bearing =
      run("analyze " + (real / "occt/bearing.iges").string() + " -d +z -q");
  EXPECT_TRUE(bearing.code == 4 || bearing.code == 0) << bearing.err;
  const CliRun screw =
      run("analyze " + (real / "occt/screw.step").string() + " -d -x --json -");
  ASSERT_EQ(screw.code, 0) << screw.err;
  EXPECT_EQ(nlohmann::json::parse(screw.out)["solids"][0]["faces"].size(), 10u);
}

}  // namespace

namespace {

// --direction auto picks the direction the part was designed for: the one
// with no side core (folded: ±d is one direction).
TEST_F(Cli, AutoDirectionPicksTheIntendedDirection) {
  auto labelled = [](const std::string& name) {
    for (size_t i = 0; i < parts_.size(); ++i)
      if (parts_[i].first == name + ".step") return i;
    ADD_FAILURE() << "no part " << name;
    return size_t{0};
  };
  auto parse3 = [](const std::string& text) {
    std::vector<double> v;
    std::stringstream in(text);
    for (std::string c; std::getline(in, c, ',');) v.push_back(std::stod(c));
    return v;
  };
  for (const std::string name :
       {"box_top_pocket", "box_top_pocket_oblique", "box_top_boss"}) {
    const size_t i = labelled(name);
    const CliRun r = run("analyze " + part(i) + " -d auto --json -");
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.contains("direction_auto")) << name;
    const auto want = parse3(parts_[i].second);
    double c = 0;
    for (int k = 0; k < 3; ++k) c += want[k] * j["direction"][k].get<double>();
    EXPECT_GT(std::abs(c), std::cos(1.0 * M_PI / 180))
        << name << " " << j["direction"];
    EXPECT_EQ(j["direction_auto"]["candidates"][0]["side_core_groups"], 0)
        << name;
    // The ranking is by the side actions' cost, then undercut area.
    const auto& cands = j["direction_auto"]["candidates"];
    EXPECT_EQ(cands[0]["cost"], 0) << name;
    for (size_t k = 1; k < cands.size(); ++k)
      EXPECT_GE(cands[k]["cost"].get<int>(), cands[k - 1]["cost"].get<int>());
  }
  // A blind side hole molds without side cores only along its own axis,
  // which is not the part's labelled +z.
  const size_t hole = labelled("box_blind_side_hole");
  const CliRun r = run("analyze " + part(hole) + " -d auto --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_LT(std::abs(j["direction"][2].get<double>()), 1e-6) << j["direction"];
  EXPECT_EQ(j["direction_auto"]["candidates"][0]["side_core_groups"], 0);
}

}  // namespace
