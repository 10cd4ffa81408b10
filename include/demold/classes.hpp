// The classes a face gets (paper Table 1 and §3), shared by the rays'
// classification (accessibility.hpp) and the exact path (exact.hpp), and the
// samples the rays leave in doubt, which the exact lines re-decide. Their
// names are strings only at the JSON edge (src/common/names.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "demold/geometry.hpp"
#include "demold/part.hpp"

namespace demold {

/// Table 1 of the paper.
enum class Orientation {
  kPositive,
  kNegative,
  kPerpendicular,
  kDual,
  kUnknown  ///< the face could not be sampled (no triangles): null
};
/// §3: what translating the face to infinity along its direction meets.
enum class Access {
  kFullyAccessible,
  kFullyInaccessible,
  kPartiallyAccessible,
  kUnknown  ///< the face could not be sampled (no triangles): null
};
/// §3.2.4, for partially accessible positive and negative faces.
enum class Boundary {
  kNone,
  kOuterBoundaryInaccessible,
  kPartialOuterBoundaryAccessible
};
/// Which mold element forms the face (preliminary: features refine it).
enum class Element {
  kCavity,
  kCore,
  kCoreCavity,
  kSideCore,
  kAdditional,
  kUnknown  ///< the face could not be sampled: null
};

/// Why the rays alone do not settle a face (FaceAccess::ambiguity); each
/// one's JSON name is reason_name's (README, "Classes").
enum class Reason : uint8_t {
  // The rays' (src/classify/):
  kNearHit,               ///< "near_hit": a blocking hit within the error
  kGrazingHit,            ///< "grazing_hit"
  kInsideHit,             ///< "inside_hit": a ray started inside the mesh
  kOffsetSensitive,       ///< "offset_sensitive": a closer cast disagrees
  kNearPerpendicular,     ///< "near_perpendicular"
  kFewSamples,            ///< "few_samples"
  kNoSamples,             ///< "no_samples": a region or face without any
  kNoWireSamples,         ///< "no_wire_samples"
  kWireOnly,              ///< "wire_only": the interior overrode the wire
  kWireStrip,             ///< "wire_strip": the shadow reaches the twins
  kSmallFace,             ///< "small_face"
  kCurvedInBand,          ///< "curved_in_band"
  kUnsampledPiece,        ///< "unsampled_piece"
  kBesideUnsampledPiece,  ///< "beside_unsampled_piece"
  // Hybrid's (src/hybrid/):
  kThinOccluder,       ///< "thin_occluder"
  kEdgePartial,        ///< "edge_partial"
  kLinesBlocked,       ///< "lines_blocked"
  kSweepOverruled,     ///< "sweep_overruled"
  kExactTimeout,       ///< "exact_timeout"
  kExactFailed,        ///< "exact_failed"
  kExactTypeTimeout,   ///< "exact_type_timeout"
  kExactTypeFailed,    ///< "exact_type_failed"
  kExactTypeFromRays,  ///< "exact_type_from_rays"
};

const char* orientation_name(Orientation o);
const char* access_name(Access a);
const char* boundary_name(Boundary b);  ///< "" for kNone
const char* element_name(Element e);
const char* reason_name(Reason r);

/// One single-orientation region of a face (a dual face has several).
struct RegionAccess {
  Orientation orientation = Orientation::kPositive;
  double area = 0;  ///< mm^2
  std::vector<uint32_t> triangles;
  Access access = Access::kUnknown;
  Boundary boundary = Boundary::kNone;
  double accessible_fraction = 0;  ///< by area, 0..1
  /// Perpendicular regions: fraction of area free along +d and along -d.
  double free_plus_fraction = 0, free_minus_fraction = 0;
  Element element = Element::kSideCore;
  int samples = 0, wire_samples = 0;
};

/// The mold element that molds a region (the rule of both the rays and the
/// exact path): a region not fully accessible needs a side core; a positive
/// one is molded by the cavity, a negative one by the core; a perpendicular
/// one by the half it is free towards (`free_plus`: free all along +d,
/// `free_minus`: all along -d), or by both when free both ways or split
/// between the halves.
inline Element region_element(const RegionAccess& r, bool free_plus,
                              bool free_minus) {
  if (r.access != Access::kFullyAccessible) return Element::kSideCore;
  if (r.orientation == Orientation::kPositive) return Element::kCavity;
  if (r.orientation == Orientation::kNegative) return Element::kCore;
  if (free_plus && !free_minus) return Element::kCavity;
  if (free_minus && !free_plus) return Element::kCore;
  return Element::kCoreCavity;
}

/// A sample for hybrid's exact lines (confirm_by_lines). Doubtful ones rest
/// on a doubtful cast: a hit within the tessellation error (near, grazing,
/// from inside the meshed solid, decided by a cast from closer), a free ray
/// that a closer cast contradicted (offset_sensitive), or one held back
/// because every cast started inside; on a face marked near_perpendicular,
/// its samples within near_perpendicular_deg of perpendicular are doubtful
/// too (their rays run almost along the surface). On a partially accessible
/// face with doubtful samples, the samples of its smaller side (free or
/// blocked) are kept too: its class rests on them, and a few rays of a side
/// can all be wrong (tests/hybrid/test_exact_lines.cpp).
struct DoubtfulSample {
  FaceId face = 0;
  /// The sample's point on the exact surface, shifted sideways by the rays'
  /// jitter (across the normal): where a line starts, or for a perpendicular
  /// face, the foot of its start (ExactLines offsets it).
  Vec3 point;
  Vec3 normal;             ///< unit outward normal of the exact surface
  Vec3 direction;          ///< unit: the region's +d or -d (perpendicular: +d)
  bool both_ways = false;  ///< perpendicular: free if free along +d or -d
  /// With both_ways: decide it instead along +d or -d by the side of the
  /// exact surface's normal at the point (n.d > 0: +d), from the face
  /// itself, as on a directed face; both ways where n.d is 0. Set by
  /// hybrid's lines for the strips of dual faces that the exact path splits
  /// into directed pieces only (ExactLines::verdict). Without both_ways, on
  /// a mesh point (exact_point false) of such a face: where the exact
  /// normal at its foot faces against `direction`, the foot lies on the
  /// piece the exact path sweeps the other way, and is decided along
  /// -direction.
  bool by_normal = false;
  /// False where `point` is a mesh point off a curved surface (the
  /// centroid that stands in for an unsampled region): ExactLines starts
  /// its line from the point's foot on the exact surface.
  bool exact_point = true;
  bool doubt = true;  ///< false: a plain sample (side or witness)
  /// Plain, of the smaller side (free or blocked) of a partial face that has
  /// doubtful samples: re-decided with the doubts.
  bool side = false;
  bool free = false;  ///< the rays' verdict (for a held sample: none)
  bool held = false;  ///< every cast started inside the part: not counted
  /// A plain interior sample of a partially accessible face (doubt false),
  /// kept so that exact lines can prove the face partial: lines that agree
  /// with the rays on a free and on a blocked point of it settle its class,
  /// whatever its doubtful samples say (confirm_by_lines). Only samples of
  /// directed regions whose normal is off perpendicular by at least
  /// near_perpendicular_deg, or of faces perpendicular as a whole.
  bool witness = false;
  /// A wire sample whose verdict its region's class overrides (reason
  /// wire_only: every interior sample of the region says the opposite).
  /// The class rests on its verdict being wrong: a line confirms it when it
  /// says the opposite of `free`. Always doubt too.
  bool overridden = false;
  /// Placed by mark_thin_occluders where a thin face of the part overlaps
  /// this face's mesh, seen along d (ProjectedFaces::shadow_points): a
  /// mesh point (exact_point false) that the rays call free; a line that
  /// confirms it free there shows the thin face's shadow is not real. Always
  /// doubt too.
  bool shadow_probe = false;
  /// A second start for a mesh point (exact_point false), deeper inside the
  /// face's mesh: tried where `point`'s foot on the exact surface falls
  /// outside the face (a shadow probe by the face's outline, where the
  /// mesh's chords stand off the exact edges). Used only with has_fallback.
  Vec3 fallback;
  bool has_fallback = false;
  /// The faces the rays met first along `direction` and its opposite (0:
  /// none): an exact line is tried against these first.
  FaceId hit[2] = {0, 0};
};

}  // namespace demold
