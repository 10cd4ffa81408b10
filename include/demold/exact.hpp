// The exact path: accessibility of one face by OCCT sweeps and regularized
// booleans (paper §3.2, §3.3), implemented in brep/ behind this plain API.
//
// Positive and negative faces (brep/exact_sweep.cpp). Let v be the face's
// direction (+d positive, -d negative) and L = sweep_length_factor x the
// part's diagonal. A point p of the face F is accessible iff the segment
// p + t v, t in (0, L], misses the interior of the part O. Leaving F along v
// that segment can only enter O through a face G of O that faces against v
// (n.v < 0). So the shadow of O on F is exactly
//     F ∩ ∪_G prism(G, -v L)            over the single-orientation pieces
// G of O's faces with n.v < 0 whose boxes meet F's sweep, and the accessible
// part is F − that union (BRepAlgoAPI_Cut, one sweep at a time: a cut by
// all of them at once would intersect the sweeps with each other, whose
// walls coincide where faces are neighbours). This is the
// paper's Eqs. 1-3 computed per point instead of per body: Eq. 1 (volume of
// O ∩ Bswept1 is zero) ⇔ the shadow has zero area; Eq. 3 (the iterative
// sweeps of Bresult1's faces that face F, subtracted until the remaining body
// is the free columns of height h) ⇔ the free part of F is not empty. Fully
// inaccessible faces are then split into type 1 and 2 by Eq. 2:
// Bresult1 = prism(F, v L) − O; type 1 iff no solid of Bresult1 touches both
// F and the far end of the sweep (the paper's "several solids", made robust
// against slivers cut off a corner of the prism). Bresult1 is not computed
// by a boolean against the whole solid: the prism is split by the faces of
// O whose boxes meet it (BRepAlgoAPI_Splitter); each cell is wholly inside
// or outside O, the cells holding a piece of the prism's base or of its far
// cap are outside, so type 2 iff one cell holds pieces of both. §3.2.4: a
// partially accessible face is partial_outer_boundary_accessible iff a part of
// its outer wire of non-zero length lies outside the shadow, else
// outer_boundary_inaccessible. accessible_fraction = free area / face area.
//
// Occluders are not computed (it would take one boolean per candidate).
//
// Perpendicular faces (brep/exact_perpendicular.cpp, §3.3): the offset body
// Boffset = the face thickened outward by offset_relative x diagonal. Its
// sweeps along ±d united with it (Eq. 4) meet O exactly where Boffset lies
// in the shadow columns ∪_G prism(G, ∓d L) (G facing against ±d), so
// free_plus = Boffset − ∪ prism(G, −d L), likewise free_minus, and the
// fractions are volume ratios (Eqs. 1 and 2 on Bcombined). Since Boffset is
// its mid-surface swept across the thickness and the columns run along d,
// the ratios are taken as area ratios of the mid-surface (the face offset
// outward by half the thickness, or for curved faces offset by it): face
// cuts, not solid cuts. Only where OCCT cannot offset a curved face is the
// body itself cut (OCCT's thick solid comes out inside-out on some
// cylinders, and cuts of the reversed solid are wrong). Material of O
// inside Boffset itself (a gap narrower than the thickness) is ignored.
// inaccessible_type is left 0 for perpendicular faces (not computed; the
// hybrid mode keeps the rays' type).
//
// Dual faces (brep/silhouette_split.cpp) are split at their silhouettes
// first (Fig. 3): exactly by a plane for cylinders, cones, spheres and tori
// whose axis is parallel to d. Every other surface is first cut along
// iso-parametric lines, kept where a few cuts do (a silhouette along or near
// iso-lines); else it is cut once along its silhouette curves, found by
// marching squares on n.d in its UV box and interpolated on the surface; a
// piece that still straddles, or a face where that split fails, falls back
// to a recursive subdivision along iso-lines, whose pieces straddling the
// silhouette are at most a small fraction of the face wide. The positive
// pieces are classified together (one boolean per sweep for all of them),
// and so are the negative ones; each orientation, and each perpendicular
// piece, is a region of the original face id.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "demold/classes.hpp"
#include "demold/part.hpp"

namespace demold {

/// Parameters of the exact path. Lengths are relative to the part's
/// bounding-box diagonal; times in seconds.
struct ExactParams {
  /// Sweep length L = this x diagonal (the paper: "twice the maximum
  /// dimension"). Default 2.
  double sweep_length_factor = 2.0;
  /// Thickness of the perpendicular offset body (§3.3, the paper's 0.5 mm),
  /// relative to the diagonal. Default 1e-3.
  double offset_relative = 1e-3;
  /// Fuzzy value of the booleans, relative to the diagonal. Default 0: a
  /// fuzzy value slows every boolean down, and the labelled parts
  /// (tests/brep/test_exact.cpp) pass either way.
  double fuzzy_relative = 0;
  /// A shadow smaller than this fraction of the face's area (or volume, for
  /// perpendicular faces) counts as none, and a free part that small as
  /// none. Default 1e-5.
  double volume_relative_tolerance = 1e-5;
  /// A shadow (or a free part) narrower than this x diagonal counts as none:
  /// its area is compared with width x the outer wire's length. Such strips
  /// are what booleans leave where two faces share an edge, and no mold can
  /// tell them. Default 1e-5 (0.17 um on a 17 mm part; the 0.01 mm bridge
  /// of the hybrid tests on a 100 mm part still casts its shadow).
  double sliver_width_relative = 1e-5;
  /// |n.d| <= sin(band) is perpendicular. Degrees. Default 0.5. apply_exact
  /// sets it to the band of the classification it refines
  /// (AccessResult::perpendicular_band_deg), so that --band reaches the rays
  /// and the exact path alike (tests/hybrid/test_one_band.cpp).
  double perpendicular_band_deg = 0.5;
  /// Time budget of one face's check and of all exact checks of one part,
  /// seconds (<= 0: none). Defaults 1 and 3: hybrid stays interactive and a
  /// face that runs out keeps its ray result ("exact_timeout"); raise them
  /// (--exact-timeout, --exact-part-timeout) for a reference run.
  double face_timeout_s = 1.0;
  double part_timeout_s = 3.0;
  /// Eq. 2 (type 1 or 2 of a fully inaccessible piece) may use at most this
  /// fraction of face_timeout_s; past it the type is left to the rays
  /// (ExactFaceResult::type_timed_out) and the face keeps its exact class.
  /// Default 0.25.
  double type_budget_fraction = 0.25;
  /// A face given with the rays' type 1 (ExactAnalyzer::face's rays_type:
  /// hybrid gives it, exact mode never) that the exact path finds fully
  /// inaccessible too keeps type 1 without Eq. 2's split
  /// (ExactFaceResult::type_from_rays), the dearest step: where both paths
  /// find a face fully inaccessible, the rays' type 1 is almost always
  /// exact's (docs/design/evidence.md), and hybrid keeps the reason
  /// "exact_type_from_rays". Pinned by tests/brep/test_exact.cpp
  /// (ExactTypeFromRays) and tests/hybrid/test_hybrid.cpp
  /// (ConfirmedType1OfTheRaysSkipsEq2). Off: Eq. 2 runs on every face.
  /// Default true.
  bool type_from_rays = true;
  /// Type 1 without Eq. 2's split when the sweep of a single piece of a
  /// plane, cylinder, cone, sphere or torus alone cuts away a fully
  /// inaccessible face: that piece is a sheet of the part across the face's
  /// whole sweep (exact_sweep.cpp, covered_by_one_sheet). Off: the split
  /// decides every type (tests compare the two). Default true.
  bool type_by_covering_sheet = true;
  /// A face gives up (timed out: it keeps the rays' result) once the cuts
  /// left in one of its booleans' runs, at the mean time of its cuts so
  /// far (two at least), would take more than this many times the time
  /// left before its deadline: a face of many pieces whose cuts are dear
  /// would only run to its timeout. 0: never. Default 2.
  double give_up_factor = 2.0;
  /// Benchmark baseline only: per face, the prism of the face against the
  /// whole solid (Eqs. 1 and 2, no pruning, no reuse, no fraction).
  bool naive = false;
  /// Before any boolean, drop the sweeps of faces whose meshes, projected
  /// along d, do not overlap the face's (positive and negative faces), and
  /// the same faces from the split of Eq. 2: by more than a sliver when both
  /// are planes bounded by lines (meshed exactly), by a gap of two
  /// deflections otherwise. Default true.
  bool prune_by_projection = true;
  /// Hybrid mode: a face sent only for doubts about single samples is first
  /// re-decided by exact lines from those samples (confirm_by_lines), and
  /// kept from the sweeps when every line agrees with its rays. Default on.
  bool confirm_by_lines = true;
  /// Hybrid mode: a partially accessible face is kept from the sweeps, with
  /// the rays' classes, once this many exact lines from its free witnesses
  /// come out free and as many from its blocked ones blocked
  /// (DoubtfulSample::witness; AccessParams::witnesses_per_side are tried
  /// of each side). One line a side proves the class: a line that crosses
  /// a face of the part transversally stays blocked nearby, and one that
  /// misses the part from a point facing d stays free nearby, so each side
  /// has area (tests/hybrid/test_exact_lines.cpp,
  /// APartialFaceIsKeptByWitnessesOfBothSides). 0: no witnesses. Default 1.
  int witness_lines = 1;
  /// A face with more doubtful samples than this goes to the sweeps
  /// unchecked (the lines budget below bounds them all). A line costs far
  /// less than a sweep, so the cap is high: a face with hundreds of doubtful
  /// samples that all agree with the rays is kept from the sweeps. Default
  /// 2000.
  int max_lines_per_face = 2000;
  /// All of a solid's lines stop once they have taken this share of
  /// part_timeout_s; the faces left go to the sweeps, which cost far more
  /// than their lines, so the lines may take half the part's budget.
  /// Default 0.5.
  double lines_budget_fraction = 0.5;
  /// On a face the rays find fully inaccessible, a line that comes out free
  /// sends the face only if lines from points this far away on the face,
  /// x the diagonal, are free too (confirm_by_lines, free_around). 0: any
  /// free line sends it. Default 1e-4 (ten times sliver_width_relative).
  double free_line_spread_relative = 1e-4;
  // The worker's hard budgets are WorkerParams (exact_worker.hpp).
};

/// The exact classification of one face. Regions are its silhouette pieces
/// (triangles empty; samples 0), one for a face of a single orientation.
struct ExactFaceResult {
  FaceId id = 0;
  Orientation orientation = Orientation::kUnknown;
  Access access = Access::kUnknown;
  int inaccessible_type = 0;
  Boundary boundary = Boundary::kNone;
  double accessible_fraction = 0;  ///< by area, 0..1
  Element element = Element::kUnknown;
  std::vector<RegionAccess> regions;
  bool timed_out = false;
  /// Fully inaccessible, but Eq. 2 ran out of its budget:
  /// inaccessible_type is 0 (unknown).
  bool type_timed_out = false;
  /// Fully inaccessible, but an OCCT operation of Eq. 2 failed:
  /// inaccessible_type is 0 (unknown).
  bool type_failed = false;
  /// Fully inaccessible, type 1 taken from the rays
  /// (ExactParams::type_from_rays): Eq. 2 was not run.
  bool type_from_rays = false;
  bool failed = false;  ///< an OCCT operation failed; `error` says which
  std::string error;
  double ms = 0;
};

/// Exact checks of many faces of one part along one direction, reusing the
/// silhouette pieces, their sweeps and the face boxes across faces. Single
/// threaded (OCCT booleans run with SetRunParallel(false)); not thread-safe.
/// Throws std::invalid_argument when the part has no B-rep solid.
class ExactAnalyzer {
 public:
  ExactAnalyzer(const PartData& part, const Vec3& direction,
                const ExactParams& params = {});
  ~ExactAnalyzer();
  ExactAnalyzer(const ExactAnalyzer&) = delete;
  ExactAnalyzer& operator=(const ExactAnalyzer&) = delete;

  /// Classifies face `id`. `occluder_hint` (the rays' first-hit faces) is
  /// not used: the exact result never depends on the ray sampling (cutting
  /// by the occluders' sweeps first, tried as a speed-up, saved no time and
  /// met an OCCT cut that never returns). Never throws for
  /// geometry: failures and timeouts are flagged in the result.
  /// `rays_type`: the rays' type of a face they found fully inaccessible
  /// (0: none; see ExactParams::type_from_rays).
  ExactFaceResult face(FaceId id,
                       const std::vector<FaceId>* occluder_hint = nullptr,
                       int rays_type = 0);
  /// True once the part's budget is spent: later faces time out at once.
  bool part_budget_spent() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What an exact line from a doubtful sample says (ExactLines).
enum class LineVerdict { kFree, kBlocked, kUnsure };

/// Parameters of ExactLines.
struct LineParams {
  /// Lines start this far from their origin, x the diagonal, so that the
  /// face they start on does not stop them (its points lie within OCCT's
  /// tolerance, 1e-7 mm, of the line's start). Default 1e-6.
  double start_relative = 1e-6;
  /// Lines of a perpendicular face start this far out along its normal, x
  /// the diagonal: on the mid-surface of the exact path's offset body (half
  /// ExactParams::offset_relative), so that they see what its cuts see.
  /// Default 5e-4.
  double perpendicular_offset_relative = 5e-4;
  /// A sample that is a mesh point (DoubtfulSample::exact_point false) is
  /// moved to its foot on the face's exact surface, if within this
  /// distance, x the diagonal (twice the default tessellation deflection);
  /// farther, or off the face, its verdict is kUnsure. Default 2e-3.
  double max_projection_relative = 2e-3;
};

/// Re-decides samples with exact lines: point (+ the perpendicular offset
/// along the normal for a both_ways sample) + t direction, t > start,
/// against every face of the B-rep solid (IntCurvesFace, on the exact
/// surfaces, so none of the tessellation's error). kBlocked: the line
/// crosses a face at a point inside it, not tangentially (a line that meets
/// the part is blocked wherever it meets it, so the rays' first-hit face is
/// tried first); kFree: it meets no face at all; kUnsure: it only touches
/// (tangent, or on an edge), a mesh point's foot on the exact surface lies
/// off the face, too far, or faces away from the line, or OCCT failed. A
/// both_ways sample is free if either direction is, blocked if both are,
/// and its lines ignore its own face (the exact path takes a perpendicular
/// face as ruled along d). Each face's box (and a plane's equation) is
/// computed on construction, its OCCT intersector on first need; a line is
/// tried only against the faces it can meet. Single threaded; `part` must
/// outlive it.
/// Throws std::invalid_argument when the part has no B-rep solid.
class ExactLines {
 public:
  explicit ExactLines(const PartData& part, const LineParams& params = {});
  ~ExactLines();
  ExactLines(const ExactLines&) = delete;
  ExactLines& operator=(const ExactLines&) = delete;
  LineVerdict verdict(const DoubtfulSample& sample);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-off convenience: a fresh ExactAnalyzer for one face.
ExactFaceResult exact_face_access(
    const PartData& part, FaceId id, const Vec3& direction,
    const ExactParams& params = {},
    const std::vector<FaceId>* occluder_hint = nullptr);

}  // namespace demold
