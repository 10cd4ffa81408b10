// The counts and shares that summarise one solid's classification
// (demold/summary.hpp).
#include "demold/summary.hpp"

#include <vector>

namespace demold {

SolidSummary summarize(const AccessResult& access, const FaceGraph& graph) {
  SolidSummary s;
  double side_area = 0, blocked_area = 0;
  for (const FaceAccess& f : access.faces) {
    ++s.faces;
    s.area += f.area;
    switch (f.orientation) {
      case Orientation::kPositive:
        ++s.positive;
        break;
      case Orientation::kNegative:
        ++s.negative;
        break;
      case Orientation::kPerpendicular:
        ++s.perpendicular;
        break;
      case Orientation::kDual:
        ++s.dual;
        break;
      case Orientation::kUnknown:
        break;
    }
    switch (f.access) {
      case Access::kFullyAccessible:
        ++s.fully_accessible;
        break;
      case Access::kPartiallyAccessible:
        ++s.partially_accessible;
        break;
      case Access::kFullyInaccessible:
        ++s.fully_inaccessible;
        break;
      case Access::kUnknown:
        ++s.unknown;
        break;
    }
    switch (f.element) {
      case Element::kCavity:
        ++s.cavity;
        break;
      case Element::kCore:
        ++s.core;
        break;
      case Element::kCoreCavity:
        ++s.core_cavity;
        break;
      case Element::kSideCore:
      case Element::kAdditional:
        ++s.side_core;
        break;
      case Element::kUnknown:
        break;
    }
    s.ambiguous += f.ambiguous;
    if (f.element == Element::kSideCore) side_area += f.area;
    if (f.access != Access::kUnknown)
      blocked_area += f.area * (1.0 - f.accessible_fraction);
  }
  // Side-core faces joined through the graph, each group one side core.
  std::vector<FaceId> side;
  for (const FaceAccess& f : access.faces)
    if (f.element == Element::kSideCore) side.push_back(f.id);
  s.side_core_groups = static_cast<int>(graph.components(side).size());
  if (s.area > 0) {
    s.side_core_area_share = side_area / s.area;
    s.undercut_area_share = blocked_area / s.area;
  }
  return s;
}

}  // namespace demold
