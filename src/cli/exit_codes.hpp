// The one place where what went wrong (ErrorKind) becomes the process exit
// code (README "Exit codes"). Pinned by tests/cli/test_exit_codes.cpp.
#pragma once

#include "demold/error.hpp"
#include "demold/exit_code.hpp"

namespace demold {

/// The exit code of a command that stopped on an Error of `kind`.
inline ExitCode exit_code_of(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kInternal:
      return ExitCode::kInternal;
    case ErrorKind::kBadParameter:
      return ExitCode::kBadOption;
    case ErrorKind::kUnreadableFile:
      return ExitCode::kUnreadableFile;
    case ErrorKind::kNoSolid:
      return ExitCode::kNoSolid;
    case ErrorKind::kInvalidShape:
      return ExitCode::kInvalidShape;
    case ErrorKind::kInvalidDirection:
      return ExitCode::kInvalidDirection;
    case ErrorKind::kTimeout:
      return ExitCode::kTimeout;
    case ErrorKind::kOutOfMemory:
      return ExitCode::kOutOfMemory;
    case ErrorKind::kWriteFailed:
      return ExitCode::kWriteFailed;
  }
  return ExitCode::kInternal;
}

}  // namespace demold
