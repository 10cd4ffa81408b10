// Face classification along a parting direction (paper §3): orientation
// (Table 1), accessibility along ±d by ray bundles, and a preliminary mold
// element. Plain C++ on PartData; Embree is reached only through RayScene.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "demold/part.hpp"

namespace demold {

class RayScene;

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

/// Parameters of classify_accessibility. Lengths are relative to the part.
struct AccessParams {
  /// |n·d| <= sin(band) is perpendicular. Degrees. Default 0.5.
  double perpendicular_band_deg = 0.5;
  /// Positive or negative samples with |n·d| below sin(this) make the face
  /// ambiguous ("near_perpendicular"). Degrees. Default 3.
  double near_perpendicular_deg = 3.0;
  /// Ray origins on curved faces start this many tessellation deflections
  /// off the exact surface along its normal. Facets between the origin and
  /// the exact surface (the chordal band) are crossed when met from behind
  /// (max_back_crossings), so the offset only has to clear the face's own
  /// facets seen from the front; every deflection of offset lifts the rays
  /// of a fillet's top over a blocker level with it
  /// (Fast.RaysFromCurvedFacesStartCloseEnoughToSeeBlockersLevelWithThem).
  /// Default 0.5.
  double origin_offset_deflections = 0.5;
  /// Perpendicular faces are probed from points this far outside them (the
  /// ray version of the paper's offset body, §3.3), as a fraction of the
  /// part's diagonal; at least 3 deflections. Default 1e-3. Curved faces
  /// only, and at most a twentieth of the face's width sqrt(area) (but at
  /// least a deflection); planar ones use planar_offset_relative.
  double perpendicular_offset_relative = 1e-3;
  /// Hits closer than this many deflections are within the tessellation
  /// error: where such a hit decides that a sample is blocked, the face is
  /// marked ambiguous ("near_hit"). Default 4.
  double near_hit_deflections = 4.0;
  /// Hits on triangles within this angle of the ray are grazing
  /// ("grazing_hit"). Degrees. Default 2.
  double grazing_deg = 2.0;
  /// A free ray from a curved face is cast again from closer (see
  /// "offset_sensitive"); when the face it meets faces it by more than this
  /// angle (by the exact normal at the hit facet's centroid, not the facet's:
  /// the triangulation tilts the facets of a wall along d by degrees), the hit
  /// is taken and the sample is blocked. Degrees. Default 1 (twice the
  /// perpendicular band).
  double close_hit_deg = 1.0;
  /// A ray whose first hit is a facet's back (more than grazing_deg off its
  /// plane) started inside the meshed solid; when the facet lies within
  /// (origin_offset_deflections + 1) deflections of the origin across its
  /// plane, that is the chordal band of a neighbouring face, and the ray is
  /// traced on past the facet, at most this many times. A sample still blocked
  /// after such a crossing marks its face "inside_hit". Default 4; 0 takes
  /// back-facing hits as blocking.
  int max_back_crossings = 4;
  /// Ray origins are shifted sideways (along the face, in a direction
  /// aligned with no axis) by this x the part's diagonal, so that no ray
  /// runs exactly in the plane of a wall parallel to d. Default 1e-5.
  double sideways_jitter_relative = 1e-5;
  /// Origin offset of rays from planar faces (their mesh is exact), x the
  /// diagonal, for perpendicular ones too. Default 1e-5.
  double planar_offset_relative = 1e-5;
  /// A partial face with fewer samples than this on its minority side is
  /// ambiguous ("few_samples"). Default 3.
  int min_partial_samples = 3;
  /// Of every partially accessible face, up to this many plain interior
  /// samples of each side (free, blocked), spread over the face's samples,
  /// are kept as witnesses for hybrid's exact lines
  /// (DoubtfulSample::witness). Default 6.
  int witnesses_per_side = 6;
};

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

/// The classification of one face.
struct FaceAccess {
  FaceId id = 0;
  SurfaceType surface = SurfaceType::kOther;
  double area = 0;
  Orientation orientation = Orientation::kPositive;
  Access access = Access::kUnknown;
  /// 1 or 2 when fully inaccessible, else 0. Type 1: the sweep of the face
  /// is cut off by the part (Bswept − O has several bodies, Eq. 2).
  int inaccessible_type = 0;
  Boundary boundary = Boundary::kNone;
  double accessible_fraction = 0;  ///< by area, 0..1
  Element element = Element::kSideCore;
  std::string source = "rays";
  bool ambiguous = false;
  std::vector<Reason> ambiguity;  ///< reasons, each once, in order found
  /// Faces first hit by the rays of blocked samples, ascending. A hit on an
  /// edge shared by two faces may carry either id.
  std::vector<FaceId> occluders;
  std::vector<RegionAccess> regions;  ///< one unless dual
  int samples = 0, wire_samples = 0;
  /// Hybrid mode: how many of the face's doubtful samples exact OCCT lines
  /// re-decided, all as the rays did (confirm_by_lines). > 0: the face is not
  /// sent to the sweeps, and its classes stay the rays'.
  int lines_confirmed = 0;
  /// A partially accessible face whose free side is its smaller one (every
  /// free sample is among AccessResult::doubtful_samples): its type (1 or
  /// 2) were it fully inaccessible, by the rays' sweeps, for hybrid's lines
  /// to use when they block every free sample. Else 0.
  int type_if_blocked = 0;
};

/// Whether `why` is among the face's ambiguity reasons.
inline bool has_reason(const FaceAccess& f, Reason why) {
  return std::find(f.ambiguity.begin(), f.ambiguity.end(), why) !=
         f.ambiguity.end();
}

/// Marks the face ambiguous for `why` (each reason once).
inline void add_reason(FaceAccess& f, Reason why) {
  if (!has_reason(f, why)) f.ambiguity.push_back(why);
  f.ambiguous = true;
}

/// A sample for hybrid's exact lines (confirm_by_lines). Doubtful ones rest
/// on a doubtful cast: a hit within the tessellation error (near, grazing,
/// from inside the meshed solid, decided by a cast from closer), a free ray
/// that a closer cast contradicted (offset_sensitive), or one held back
/// because every cast started inside; on a face marked near_perpendicular,
/// its samples within near_perpendicular_deg of perpendicular are doubtful
/// too (their rays run almost along the surface). On a partially accessible
/// face with doubtful samples, the samples of its smaller side (free or
/// blocked) are kept too: its class rests on them
/// (ConfirmByLines.APartialFaceWhoseFreeSamplesLinesBlockIsType1).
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

/// Everything classify_accessibility produces for one solid.
struct AccessResult {
  Vec3 direction;                 ///< unit
  std::vector<FaceAccess> faces;  ///< faces[i].id == i + 1
  size_t ray_count = 0;
  double rays_ms = 0;      ///< tracing
  double classify_ms = 0;  ///< regions, rays set-up, interpretation
  /// The doubtful samples, the smaller side of each partially accessible
  /// face that has doubtful ones, and a few witnesses of each side of every
  /// partially accessible face (FaceAccess::lines_confirmed).
  std::vector<DoubtfulSample> doubtful_samples;
};

/// Splits each face into regions of one orientation (connected triangle sets
/// bounded by the silhouette) using the exact normals at triangle centroids.
/// Returns, per face, its regions with `orientation`, `triangles`, `area`.
std::vector<std::vector<RegionAccess>> split_regions(
    const PartData& part, const Vec3& direction, const AccessParams& params);

/// Classifies every face of `part` along the unit `direction`. `scene` must
/// be built from `part.mesh`. Precondition: direction is unit length.
AccessResult classify_accessibility(const PartData& part, const RayScene& scene,
                                    const Vec3& direction,
                                    const AccessParams& params = {});

}  // namespace demold
