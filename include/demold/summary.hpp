// The counts and shares that summarise one solid's classification: what
// the report's summary prints and what --direction auto ranks by.
#pragma once

#include "demold/accessibility.hpp"
#include "demold/part.hpp"

namespace demold {

/// Counts and shares that summarise one solid.
struct SolidSummary {
  int faces = 0;
  int positive = 0, negative = 0, perpendicular = 0, dual = 0;
  int fully_accessible = 0, partially_accessible = 0, fully_inaccessible = 0,
      unknown = 0;
  int cavity = 0, core = 0, core_cavity = 0, side_core = 0;
  int ambiguous = 0;
  /// Connected groups of side-core faces in the face graph: how many side
  /// cores the part needs, before feature recognition says better.
  int side_core_groups = 0;
  double area = 0;
  /// Area of faces that need a side core, over the solid's area.
  double side_core_area_share = 0;
  /// Inaccessible area (by the accessible fractions), over the solid's area.
  double undercut_area_share = 0;
};

/// The summary of `access`; side-core groups are connected through `graph`.
SolidSummary summarize(const AccessResult& access, const FaceGraph& graph);

}  // namespace demold
