// Labelled test parts: solids built procedurally with OCCT, each with a
// parting direction and the expected accessibility class of every face
// (Bassi, Reddy & Bedi 2010, section 3). The pipeline's tests compare their
// output against these expectations and the demo analyzes the parts.
//
// Class names are the strings of the report contract:
//   orientation: "positive" | "negative" | "perpendicular" | "dual"
//   access:      "fully_accessible" | "fully_inaccessible" |
//                "partially_accessible"
//   boundary:    "outer_boundary_inaccessible" |
//                "partial_outer_boundary_accessible"
//   element:     "cavity" | "core" | "core_cavity" | "side_core"
//   inaccessible_type: 1 | 2
#pragma once

#include <TopoDS_Shape.hxx>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "demold/geometry.hpp"

namespace demold::datasets {

// The class names, spelled once so that builders and tests cannot disagree
// on a typo.
inline constexpr const char* kPositive = "positive";
inline constexpr const char* kNegative = "negative";
inline constexpr const char* kPerpendicular = "perpendicular";
inline constexpr const char* kDual = "dual";
inline constexpr const char* kFullyAccessible = "fully_accessible";
inline constexpr const char* kFullyInaccessible = "fully_inaccessible";
inline constexpr const char* kPartiallyAccessible = "partially_accessible";
inline constexpr const char* kOuterBoundaryInaccessible =
    "outer_boundary_inaccessible";
inline constexpr const char* kPartialOuterBoundaryAccessible =
    "partial_outer_boundary_accessible";
inline constexpr const char* kCavity = "cavity";
inline constexpr const char* kCore = "core";
inline constexpr const char* kCoreCavity = "core_cavity";
inline constexpr const char* kSideCore = "side_core";

/// The expected classes of one face, identified by a probe point because
/// face ids (TopExp::MapShapes order) need not survive a STEP round trip.
///
/// "Don't check" versus "expect null": a field that is genuinely borderline
/// for a face is left unchecked rather than guessed.
///  - orientation, access: always set.
///  - element: "" means don't check.
///  - boundary: std::nullopt means don't check; "" means the report must say
///    null (the face is not a partially accessible positive/negative face);
///    otherwise one of the two boundary names.
///  - inaccessible_type: std::nullopt means don't check; 0 means the report
///    must say null (the face is not fully inaccessible); otherwise 1 or 2.
///  - regions: only for dual faces (empty = don't check, and always empty
///    for non-dual faces). One {orientation, access} entry per orientation
///    class present on the face ("positive", "negative"), the union of all
///    its points of that class; order is not significant. The thin
///    perpendicular silhouette band (|n.d| within 0.5 degrees) of a curved
///    dual face is not listed.
struct ExpectedFace {
  std::string name;  ///< unique within the part, snake_case
  Vec3 probe;        ///< a point strictly inside the face, far from its edges
  Vec3 normal;       ///< unit outward normal of the face at `probe`
  std::string orientation;
  std::string access;
  std::optional<std::string> boundary;
  std::string element;
  std::optional<int> inaccessible_type;
  std::vector<std::pair<std::string, std::string>> regions;
};

/// One test part: a single valid closed solid in millimetres.
struct LabelledPart {
  std::string name;  ///< snake_case, used as the file stem
  std::string description;
  TopoDS_Shape shape;               ///< a TopoDS_Solid
  Vec3 direction;                   ///< unit parting direction d
  std::vector<ExpectedFace> faces;  ///< exactly one per face of `shape`
  /// How far a probe must stay from its face's edges and from every other
  /// face, mm; 0: 1 % of the part's diagonal. The local-depth parts set it
  /// below their features' depth (a wall 0.01 mm tall).
  double probe_margin = 0;
};

/// Names of every part, in build order. Needs no OCCT call, so it is safe
/// during static initialization (e.g. to instantiate parameterized tests).
std::vector<std::string> labelled_part_names();

/// Builds one part by name and checks it (see check_labelled_part).
/// Throws std::invalid_argument for an unknown name and std::runtime_error
/// when the part fails its own checks (a bug in its builder).
LabelledPart build_labelled_part(const std::string& name);

/// Builds every part, in the order of labelled_part_names().
std::vector<LabelledPart> build_labelled_parts();

/// The local-depth parts (parts_local_depth.cpp): features shallower than
/// any share of the diagonal (0.01 mm pockets on 300 mm plates), each at
/// two part sizes. A list of their own: the oracle of tests/datasets and
/// the 20-200 mm size rule of labelled_part_names() do not apply to them.
std::vector<std::string> local_depth_part_names();
/// Builds one of them by name and checks it (as build_labelled_part).
LabelledPart build_local_depth_part(const std::string& name);

/// The checks every builder's output must pass, returned as messages (empty
/// when the part is fine): one valid closed solid; every probe within
/// 1e-6 * size of exactly one face, at least the probe margin (1% of the
/// size unless the part sets probe_margin) away from every other face and
/// from the edges of its own face; the face's normal there
/// equal to `normal`; every face labelled exactly once; unique names; the
/// labels consistent with the contract above.
std::vector<std::string> check_labelled_part(const LabelledPart& part);

/// The diagonal of the shape's bounding box, mm: the unit of every relative
/// tolerance here.
double shape_size(const TopoDS_Shape& shape);

/// The id (1-based, TopExp::MapShapes order) of the face of `solid` nearest
/// to `probe`, or 0 when none is within `max_distance` mm: how tests find an
/// expected face in a solid whose ids they do not know.
int face_at_probe(const TopoDS_Shape& solid, const Vec3& probe,
                  double max_distance);

}  // namespace demold::datasets
