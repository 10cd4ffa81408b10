// Face classification along a parting direction (paper §3): orientation
// (Table 1), accessibility along ±d by ray bundles, and a preliminary mold
// element. Plain C++ on PartData; Embree is reached only through RayScene.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "demold/classes.hpp"
#include "demold/part.hpp"

namespace demold {

class RayScene;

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

/// Everything classify_accessibility produces for one solid.
struct AccessResult {
  Vec3 direction;                 ///< unit
  /// The parameters it was classified with. The exact path (apply_exact),
  /// the features and the release checks take the band and the ray origins
  /// (include/demold/ray_origin.hpp) from here, so that one parameter set
  /// reaches every stage (tests/hybrid/test_one_band.cpp).
  AccessParams params;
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
