// Report names of the classification enums and the ambiguity reasons. These
// strings are part of the JSON schema (README, "Classes").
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

const char* reason_name(Reason r) {
  switch (r) {
    case Reason::kNearHit:
      return "near_hit";
    case Reason::kGrazingHit:
      return "grazing_hit";
    case Reason::kInsideHit:
      return "inside_hit";
    case Reason::kOffsetSensitive:
      return "offset_sensitive";
    case Reason::kNearPerpendicular:
      return "near_perpendicular";
    case Reason::kFewSamples:
      return "few_samples";
    case Reason::kNoSamples:
      return "no_samples";
    case Reason::kNoWireSamples:
      return "no_wire_samples";
    case Reason::kWireOnly:
      return "wire_only";
    case Reason::kWireStrip:
      return "wire_strip";
    case Reason::kSmallFace:
      return "small_face";
    case Reason::kCurvedInBand:
      return "curved_in_band";
    case Reason::kUnsampledPiece:
      return "unsampled_piece";
    case Reason::kBesideUnsampledPiece:
      return "beside_unsampled_piece";
    case Reason::kThinOccluder:
      return "thin_occluder";
    case Reason::kEdgePartial:
      return "edge_partial";
    case Reason::kLinesBlocked:
      return "lines_blocked";
    case Reason::kSweepOverruled:
      return "sweep_overruled";
    case Reason::kExactTimeout:
      return "exact_timeout";
    case Reason::kExactFailed:
      return "exact_failed";
    case Reason::kExactTypeTimeout:
      return "exact_type_timeout";
    case Reason::kExactTypeFailed:
      return "exact_type_failed";
    case Reason::kExactTypeFromRays:
      return "exact_type_from_rays";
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
