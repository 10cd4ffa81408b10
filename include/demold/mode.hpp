// The analysis modes. Their names are strings only at the edges: the command
// line's --mode and the JSON report's "mode" (README).
#pragma once

#include <string>

namespace demold {

enum class Mode {
  kFast,    ///< rays only
  kExact,   ///< the exact path on every face
  kHybrid,  ///< the exact path on the faces the rays mark ambiguous
};

/// "fast", "exact" or "hybrid".
const char* mode_name(Mode mode);

/// The mode named `name` ("fast", "exact" or "hybrid"); throws
/// Error(ErrorKind::kBadParameter) for any other name.
Mode parse_mode(const std::string& name);

}  // namespace demold
