#pragma once
// Parting directions as the command line spells them.
#include <string>

#include "demold/geometry.hpp"

namespace demold {

/// Parses a parting direction: "x,y,z" (any non-zero finite vector, made
/// unit) or an axis shorthand "+x", "-y", "z". Throws
/// Error(kInvalidDirection) for zero, NaN, infinite or unparsable input.
Vec3 parse_direction(const std::string& text);

}  // namespace demold
