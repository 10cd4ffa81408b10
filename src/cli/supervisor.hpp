// Runs a command that reads untrusted files in a child process, so that no
// input can kill the process that must answer. OCCT's readers and BRepCheck
// crash (SIGSEGV, stack overflow) or spin on malformed files; the child does
// the work and writes the outputs, the parent only watches it: a death by
// signal becomes `crashed` (exit 9) with the stage it happened in, a reader
// that does not finish in its budget a `timeout` (exit 7).
// Tests: tests/cli/test_untrusted_input.cpp.
#pragma once

#include <functional>
#include <string>

namespace demold {

struct SupervisorParams {
  /// The input, for messages ("reading 'part.step' crashed ...").
  std::string input;
  /// The reader's name for the read stage ("STEP reader").
  std::string reader = "file reader";
  /// Seconds the reading stages (read, heal, check) may take from the
  /// start; 0: no limit. Default 60, far above what a sound file of a
  /// molded part takes to read.
  double read_timeout_s = 60;
  /// Seconds the whole command may take; 0: no limit.
  double timeout_s = 0;
  /// The child's address-space cap, MB; 0: none.
  double max_memory_mb = 0;
  /// Back the child's heap with huge pages (heap_pages.hpp).
  bool huge_pages = true;
  /// Run `body` in this process, unsupervised (for a debugger).
  bool in_process = false;
};

/// Runs `body` in a forked child and returns its exit code; a child killed
/// by a signal gives ExitCode::kCrashed, one past a budget kTimeout, each
/// after one line on stderr. The child dies with the parent
/// (PR_SET_PDEATHSIG).
/// @param params the limits and the names for messages
/// @param body the command; its return value is the exit code
int run_supervised(const SupervisorParams& params,
                   const std::function<int()>& body);

/// The reader's name for a path's extension: "STEP reader", "IGES reader",
/// "BREP reader", "mesh reader" (STL, OBJ, PLY, OFF), else "file reader".
std::string reader_name(const std::string& path);

}  // namespace demold
