#include "supervisor.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "address_space.hpp"
#include "demold/exit_code.hpp"
#include "demold/file_format.hpp"
#include "demold/stage.hpp"
#include "heap_pages.hpp"

namespace demold {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void report_line(ExitCode code, const std::string& message) {
  std::fprintf(stderr, "demold: error: %s: %s\n", exit_code_name(code),
               message.c_str());
  std::fflush(stderr);
}

std::string signal_name(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

// Testing aid: DEMOLD_TEST_FAULT=crash:STAGE raises SIGSEGV, stop:STAGE
// SIGSTOP (a hang), when the child enters STAGE (stage_key), so that tests
// of the supervisor need no OCCT bug.
std::string& test_fault_stage() {
  static std::string key;
  return key;
}
bool g_fault_stops = false;

void on_stage_for_test(Stage stage) {
  if (test_fault_stage() == stage_key(stage))
    raise(g_fault_stops ? SIGSTOP : SIGSEGV);
}

void arm_test_fault() {
  const char* fault = std::getenv("DEMOLD_TEST_FAULT");
  if (!fault) return;
  const std::string text = fault;
  const size_t colon = text.find(':');
  if (colon == std::string::npos) return;
  g_fault_stops = text.substr(0, colon) == "stop";
  test_fault_stage() = text.substr(colon + 1);
  stage_hook() = on_stage_for_test;
}

// The child's side: bound, tied to the parent, publishing its stage.
[[noreturn]] void run_child(const SupervisorParams& params, pid_t parent,
                            std::atomic<int32_t>* slot,
                            const std::function<int()>& body) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(static_cast<int>(ExitCode::kInternal));
  cap_address_space(params.max_memory_mb);
  // After the cap, which sizes the reservation; before any part is read.
  if (params.huge_pages) back_heap_with_huge_pages();
  stage_slot() = slot;
  arm_test_fault();
  const int code = body();
  std::fflush(nullptr);
  // Outputs are written and closed: the child's heap and the libraries'
  // statics (OCCT, TBB, Embree) end with the process, unfreed.
  _exit(code);
}

// A descriptor that polls readable when `pid` ends, or -1 (then the parent
// polls on a timer).
int process_fd(pid_t pid) {
#ifdef SYS_pidfd_open
  return static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
#else
  (void)pid;
  return -1;
#endif
}

}  // namespace

std::string reader_name(const std::string& path) {
  const FileFormat format = file_format_of(path);
  if (format == FileFormat::kStep) return "STEP reader";
  if (format == FileFormat::kIges) return "IGES reader";
  if (format == FileFormat::kBrep) return "BREP reader";
  if (is_mesh_format(format)) return "mesh reader";
  return "file reader";
}

int run_supervised(const SupervisorParams& params,
                   const std::function<int()>& body) {
  if (params.in_process) {
    cap_address_space(params.max_memory_mb);
    if (params.huge_pages) back_heap_with_huge_pages();
    return body();
  }
  void* shared =
      mmap(nullptr, sizeof(std::atomic<int32_t>), PROT_READ | PROT_WRITE,
           MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) {
    report_line(ExitCode::kInternal, "cannot map the supervisor's page");
    return static_cast<int>(ExitCode::kInternal);
  }
  auto* slot = new (shared) std::atomic<int32_t>(0);
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t parent = getpid();
  const auto start = Clock::now();
  const pid_t child = fork();
  if (child < 0) {
    report_line(ExitCode::kInternal,
                std::string("cannot fork: ") + std::strerror(errno));
    return static_cast<int>(ExitCode::kInternal);
  }
  if (child == 0) run_child(params, parent, slot, body);

  const int fd = process_fd(child);
  int status = 0;
  std::string killed_for;  // why the parent killed the child, if it did
  while (true) {
    const pid_t done = waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0 && errno != EINTR) {
      status = 0;
      break;
    }
    const Stage stage = static_cast<Stage>(slot->load());
    const double elapsed = seconds_since(start);
    if (killed_for.empty() && params.read_timeout_s > 0 &&
        is_reading_stage(stage) && elapsed > params.read_timeout_s) {
      char text[64];
      std::snprintf(text, sizeof text, "%g s", params.read_timeout_s);
      killed_for = "reading '" + params.input + "' did not finish in " + text +
                   " (" + stage_phrase(stage) + "; --read-timeout)";
      kill(child, SIGKILL);
    } else if (killed_for.empty() && params.timeout_s > 0 &&
               elapsed > params.timeout_s) {
      char text[64];
      std::snprintf(text, sizeof text, "analysis exceeded %.3g s",
                    params.timeout_s);
      killed_for = text;
      kill(child, SIGKILL);
    }
    if (fd >= 0) {
      pollfd p{fd, POLLIN, 0};
      poll(&p, 1, 20);
    } else {
      usleep(5000);
    }
  }
  if (fd >= 0) close(fd);
  const Stage stage = static_cast<Stage>(slot->load());
  munmap(shared, sizeof(std::atomic<int32_t>));
  if (!killed_for.empty()) {
    report_line(ExitCode::kTimeout, killed_for);
    return static_cast<int>(ExitCode::kTimeout);
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  const bool reading = is_reading_stage(stage);
  std::string where = stage_phrase(stage);
  if (stage == Stage::kRead) where = "in the " + params.reader;
  report_line(ExitCode::kCrashed,
              std::string(reading ? "reading '" : "analyzing '") +
                  params.input + "' crashed (" + signal_name(sig) + ") " +
                  where);
  return static_cast<int>(ExitCode::kCrashed);
}

}  // namespace demold
