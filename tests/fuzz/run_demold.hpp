// Runs `demold` on one input as a user would and judges how it ended: a
// clean answer, a clean error, or one of the outcomes no input may cause (a
// death by signal, an internal error, a run past its limit, bad JSON).
#pragma once

#include <string>
#include <vector>

namespace demold::fuzz {

struct RunResult {
  int exit_code = -1;  ///< the exit status, or -1 when killed by a signal
  int signal = 0;      ///< the signal that ended it, or 0
  double wall_s = 0;
  bool killed_by_backstop = false;  ///< ran past `kill_after_s`
  std::string last_error_line;      ///< the last line on stderr
  bool json_valid = false;          ///< the JSON report parses, with solids
};

/// Runs `exe args...` with stdout to /dev/null, stderr captured; kills it
/// (SIGKILL) past `kill_after_s`. When `json_path` is not empty, checks the
/// report written there.
RunResult run_demold(const std::string& exe,
                     const std::vector<std::string>& args,
                     const std::string& json_path, double kill_after_s);

/// "ok" (exit 0 with a valid report), "error" (a clean error: an exit code
/// of demold's own and its one line), else "BAD:signal", "BAD:internal",
/// "BAD:overrun", "BAD:json" or "BAD:message".
/// @param limit_s the run's own limit (--timeout); longer is an overrun
std::string verdict(const RunResult& r, double limit_s);

}  // namespace demold::fuzz
