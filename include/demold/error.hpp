// Errors the library throws for bad input or a failed output. Each says what
// went wrong (its ErrorKind); only the command line turns a kind into a
// process exit code (src/cli/exit_codes.hpp, README "Exit codes").
#pragma once

#include <stdexcept>
#include <string>

namespace demold {

/// What went wrong.
enum class ErrorKind : int {
  kInternal,          ///< a bug or an unexpected state
  kBadParameter,      ///< a parameter, option value or name out of its domain
  kUnreadableFile,    ///< missing, unreadable or unparsable file
  kNoSolid,           ///< the file holds no solid and none could be made
  kInvalidShape,      ///< the solid fails the validity check after healing
  kInvalidDirection,  ///< zero, NaN or unparsable parting direction
  kTimeout,           ///< a time budget ran out
  kOutOfMemory,       ///< memory ran out
  kWriteFailed,       ///< a report, picture, mesh or database was not written
};

/// Short machine name of a kind ("no_solid", ...), used in reports' rows of
/// rejected solids. The kinds that share an exit code share its name
/// (README "Exit codes"), but for kBadParameter ("bad_parameter").
inline const char* error_kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kInternal:
      return "internal_error";
    case ErrorKind::kBadParameter:
      return "bad_parameter";
    case ErrorKind::kUnreadableFile:
      return "unreadable_file";
    case ErrorKind::kNoSolid:
      return "no_solid";
    case ErrorKind::kInvalidShape:
      return "invalid_shape";
    case ErrorKind::kInvalidDirection:
      return "invalid_direction";
    case ErrorKind::kTimeout:
      return "timeout";
    case ErrorKind::kOutOfMemory:
      return "out_of_memory";
    case ErrorKind::kWriteFailed:
      return "write_failed";
  }
  return "internal_error";
}

/// The one exception type demold throws for bad input and failed outputs.
class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

}  // namespace demold
