// The exit statuses of the `demold` executable (README "Exit codes"): the
// command line gives them (src/cli/exit_codes.hpp maps an ErrorKind to one),
// and the screener reads them back from its worker processes and stores them
// (screen.hpp). The library never throws them: it throws an ErrorKind.
#pragma once

namespace demold {

/// Process exit codes of the `demold` executable. Stable: scripts rely on
/// them.
enum class ExitCode : int {
  kOk = 0,
  kInternal = 1,          ///< a bug or an unexpected exception
  kBadOption = 2,         ///< command line could not be parsed
  kUnreadableFile = 3,    ///< missing, unreadable or unparsable file
  kNoSolid = 4,           ///< the file holds no solid and none could be made
  kInvalidShape = 5,      ///< the solid fails the validity check after healing
  kInvalidDirection = 6,  ///< zero, NaN or unparsable parting direction
  kTimeout = 7,           ///< a time budget ran out
  kOutOfMemory = 8,       ///< memory ran out (--max-memory, or the machine's)
  kCrashed = 9,           ///< the analysis died by a signal (a crash in OCCT)
  kWriteFailed = 10,  ///< a report, picture or database could not be written
};

/// The largest exit code demold gives.
constexpr ExitCode kLastExitCode = ExitCode::kWriteFailed;

/// Short machine name of an exit code ("no_solid", ...), used in messages.
inline const char* exit_code_name(ExitCode code) {
  switch (code) {
    case ExitCode::kOk:
      return "ok";
    case ExitCode::kInternal:
      return "internal_error";
    case ExitCode::kBadOption:
      return "bad_option";
    case ExitCode::kUnreadableFile:
      return "unreadable_file";
    case ExitCode::kNoSolid:
      return "no_solid";
    case ExitCode::kInvalidShape:
      return "invalid_shape";
    case ExitCode::kInvalidDirection:
      return "invalid_direction";
    case ExitCode::kTimeout:
      return "timeout";
    case ExitCode::kOutOfMemory:
      return "out_of_memory";
    case ExitCode::kCrashed:
      return "crashed";
    case ExitCode::kWriteFailed:
      return "write_failed";
  }
  return "internal_error";
}

}  // namespace demold
