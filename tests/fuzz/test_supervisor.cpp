// The supervisor (src/cli/supervisor.hpp) on faults injected at a named stage
// (DEMOLD_TEST_FAULT): a crash is exit 9 naming the stage and the reader, a
// hung reader ends at --read-timeout, a hung analysis at --timeout, and no
// child outlives a killed command.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "parts_fixture.hpp"
#include "run_demold.hpp"

namespace demold::fuzz {
namespace {

RunResult analyze_with_fault(const std::string& part, const std::string& fault,
                             std::vector<std::string> extra = {}) {
  setenv("DEMOLD_TEST_FAULT", fault.c_str(), 1);
  std::vector<std::string> args = {
      "analyze", (test_parts() / part).string(), "-d", "+z", "--mode", "fast",
      "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  const RunResult r = run_demold(DEMOLD_EXE, args, "", 60);
  unsetenv("DEMOLD_TEST_FAULT");
  return r;
}

TEST(Supervisor, ACrashInTheReaderIsExitNineNamingTheReader) {
  for (const auto& [part, reader] :
       {std::pair<std::string, std::string>{"box_top_pocket.step", "STEP"},
        {"box_top_pocket.brep", "BREP"},
        {"box_top_pocket.igs", "IGES"}}) {
    const RunResult r = analyze_with_fault(part, "crash:read");
    EXPECT_EQ(r.signal, 0) << part;
    EXPECT_EQ(r.exit_code, 9) << part;
    EXPECT_EQ(r.last_error_line, "demold: error: crashed: reading '" +
                                     (test_parts() / part).string() +
                                     "' crashed (SIGSEGV) in the " + reader +
                                     " reader");
  }
}

TEST(Supervisor, ACrashInALaterStageNamesThatStage) {
  const RunResult check =
      analyze_with_fault("box_top_pocket.step", "crash:check");
  EXPECT_EQ(check.exit_code, 9);
  EXPECT_NE(check.last_error_line.find(
                "crashed (SIGSEGV) in the validity check (BRepCheck)"),
            std::string::npos)
      << check.last_error_line;
  const RunResult mesh =
      analyze_with_fault("box_top_pocket.step", "crash:tessellate");
  EXPECT_EQ(mesh.exit_code, 9);
  EXPECT_NE(mesh.last_error_line.find("analyzing '"), std::string::npos);
  EXPECT_NE(mesh.last_error_line.find("while meshing (BRepMesh)"),
            std::string::npos)
      << mesh.last_error_line;
}

TEST(Supervisor, AHungReaderEndsAtTheReadTimeout) {
  const RunResult r = analyze_with_fault("box_top_pocket.step", "stop:read",
                                         {"--read-timeout", "0.5"});
  EXPECT_EQ(r.exit_code, 7);
  EXPECT_LT(r.wall_s, 5.0);
  EXPECT_NE(r.last_error_line.find("did not finish in 0.5 s"),
            std::string::npos)
      << r.last_error_line;
}

TEST(Supervisor, AHungAnalysisEndsAtTheTimeout) {
  const RunResult r = analyze_with_fault("box_top_pocket.step", "stop:classify",
                                         {"--timeout", "1"});
  EXPECT_EQ(r.exit_code, 7);
  EXPECT_LT(r.wall_s, 6.0);
  EXPECT_NE(r.last_error_line.find("analysis exceeded 1 s"), std::string::npos)
      << r.last_error_line;
  // Without a fault the same run succeeds: the timeout is what stopped it.
  const RunResult ok = analyze_with_fault("box_top_pocket.step", "none:none",
                                          {"--timeout", "60"});
  EXPECT_EQ(ok.exit_code, 0) << ok.last_error_line;
}

// The child of a supervised command, found by its parent's pid.
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> out;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string pid, comm, state;
    pid_t ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    if (ppid == parent && state != "Z") out.push_back(std::stoi(pid));
  }
  return out;
}

bool alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string p, comm, state;
  if (!(stat >> p >> comm >> state)) return false;
  return state != "Z" && state != "X";
}

TEST(Supervisor, NoChildOutlivesAKilledCommand) {
  // Made here: the first test_parts() runs demold-datasets, which in the
  // forked child would be the child this test finds and expects to die.
  const std::string part = (test_parts() / "box_top_pocket.step").string();
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("DEMOLD_TEST_DELAY_S", "30", 1);
    execl(DEMOLD_EXE, DEMOLD_EXE, "analyze", part.c_str(), "-d", "+z", "-q",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Waits are generous and polled: a loaded machine starts and ends
  // processes slowly, and only the end state is the rule under test.
  std::vector<pid_t> children;
  for (int i = 0; i < 3000 && children.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    children = children_of(pid);
  }
  ASSERT_EQ(children.size(), 1u);
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  bool child_alive = true;
  for (int i = 0; i < 500 && child_alive; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    child_alive = alive(children[0]);
  }
  EXPECT_FALSE(child_alive);
}

}  // namespace
}  // namespace demold::fuzz
