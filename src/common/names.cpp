// Report names of the classification enums. These strings are part of the
// JSON schema (README, "Classes").
#include "demold/accessibility.hpp"
#include "demold/error.hpp"
#include "demold/mode.hpp"

namespace demold {

const char* orientation_name(Orientation o) {
  switch (o) {
    case Orientation::kPositive:
      return "positive";
    case Orientation::kNegative:
      return "negative";
    case Orientation::kPerpendicular:
      return "perpendicular";
    case Orientation::kDual:
      return "dual";
    case Orientation::kUnknown:
      break;
  }
  return "unknown";
}

const char* access_name(Access a) {
  switch (a) {
    case Access::kFullyAccessible:
      return "fully_accessible";
    case Access::kFullyInaccessible:
      return "fully_inaccessible";
    case Access::kPartiallyAccessible:
      return "partially_accessible";
    case Access::kUnknown:
      break;
  }
  return "unknown";
}

const char* boundary_name(Boundary b) {
  switch (b) {
    case Boundary::kOuterBoundaryInaccessible:
      return "outer_boundary_inaccessible";
    case Boundary::kPartialOuterBoundaryAccessible:
      return "partial_outer_boundary_accessible";
    case Boundary::kNone:
      break;
  }
  return "";
}

const char* element_name(Element e) {
  switch (e) {
    case Element::kCavity:
      return "cavity";
    case Element::kCore:
      return "core";
    case Element::kCoreCavity:
      return "core_cavity";
    case Element::kSideCore:
      return "side_core";
    case Element::kAdditional:
      return "additional";
    case Element::kUnknown:
      break;
  }
  return "unknown";
}

}  // namespace demold

namespace demold {

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::kFast:
      return "fast";
    case Mode::kExact:
      return "exact";
    case Mode::kHybrid:
      return "hybrid";
  }
  return "fast";
}

Mode parse_mode(const std::string& name) {
  for (Mode mode : {Mode::kFast, Mode::kExact, Mode::kHybrid})
    if (name == mode_name(mode)) return mode;
  throw Error(ErrorKind::kBadParameter,
              "unknown mode '" + name + "' (fast, exact or hybrid)");
}

}  // namespace demold
