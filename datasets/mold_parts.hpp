// Labelled parts for the answers a mold designer asks after the classes
// (issue 35): the draft class of faces, the side action of side-core
// features, and the parting line's loops. Each part states only what it is
// built to show; the comment above each builder derives every expectation.
#pragma once

#include <TopoDS_Shape.hxx>
#include <string>
#include <vector>

#include "demold/geometry.hpp"

namespace demold::datasets {

/// The draft class of the face at `probe` ("draft_ok", "requires_draft",
/// "negative", "straddle") and its range, degrees, within tolerance_deg.
struct ExpectedDraft {
  Vec3 probe;
  std::string cls;
  double min_deg = 0, max_deg = 0;
  double tolerance_deg = 0.05;
};

/// The side action ("slider", "lifter", "bump_off", "none") of the
/// side-core feature holding the face at `probe`, and, unless `direction`
/// is zero, its pull within tolerance_deg.
struct ExpectedSideAction {
  Vec3 probe;
  std::string action;
  Vec3 direction;
  double tolerance_deg = 10;
};

/// The parting line: how many loops, how many of them planar, and their
/// total length (mm, within length_tolerance of it; 0: not checked).
struct ExpectedPartingLine {
  int loops = -1;  ///< -1: not checked
  int planar = -1;
  double length = 0;
  double length_tolerance = 1e-3;  ///< relative
};

struct MoldPart {
  std::string name;
  std::string description;
  TopoDS_Shape shape;  ///< a TopoDS_Solid, mm
  Vec3 direction;      ///< unit parting direction d
  std::vector<ExpectedDraft> drafts;
  std::vector<ExpectedSideAction> actions;
  ExpectedPartingLine parting;
  /// Expected side-core count (features with side_core()), -1: any.
  int side_cores = -1;
  /// Unless zero: the axis `--direction auto` must choose (either sign,
  /// within 1 degree).
  Vec3 auto_axis;
};

/// Names of every mold part, in build order (no OCCT call).
std::vector<std::string> mold_part_names();
/// Builds one by name; throws std::invalid_argument for an unknown name.
MoldPart build_mold_part(const std::string& name);

}  // namespace demold::datasets
