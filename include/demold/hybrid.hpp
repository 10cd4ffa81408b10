// The analysis modes: rays only (fast), the exact path on every face
// (exact), or on the faces the rays mark ambiguous (hybrid, the default).
#pragma once

#include <string>
#include <vector>

#include "demold/accessibility.hpp"
#include "demold/exact.hpp"
#include "demold/exact_worker.hpp"
#include "demold/mode.hpp"
#include "demold/part.hpp"

namespace demold {

/// What apply_exact did on one solid.
struct ExactStats {
  int sent = 0;                 ///< faces given to the exact path
  int replaced = 0;             ///< faces whose classes now come from it
  int timed_out = 0;            ///< kept the rays' result ("exact_timeout")
  int failed = 0;               ///< kept the rays' result ("exact_failed")
  int killed = 0;               ///< of timed_out: stopped past the hard budget
  int crashed = 0;              ///< of failed: their exact worker process died
  double ms = 0;                ///< wall time of the exact checks
  int lines_confirmed = 0;      ///< faces kept from the sweeps by exact lines
  int witnesses_confirmed = 0;  ///< of those, partial ones by witnesses
  /// Partial faces made fully inaccessible: the lines blocked every free
  /// sample (reason "lines_blocked"); those of type 1 count in
  /// lines_confirmed too, those of type 2 in `sent`.
  int lines_blocked = 0;
  /// Free lines on fully inaccessible faces outvoted by the blocked lines
  /// around them (free_around): samples, not faces.
  int lines_free_alone = 0;
  /// Hybrid: faces whose class the sweeps would have changed against the
  /// rays, kept as the rays had them because exact lines from their own
  /// samples agreed with the rays (sweeps_overruled; reason
  /// "sweep_overruled"). Their lines count in lines_cast.
  int overruled = 0;
  int lines_cast = 0;   ///< lines cast (a face's stop at the first
                        ///< that disagrees with its ray)
  double lines_ms = 0;  ///< wall time of the lines (within `ms`)
};

/// Whether hybrid mode sends face `f` to the exact path: every face the rays
/// mark ambiguous ("thin_occluder" included), except those whose only
/// reason is "small_face" (the exact path does not change their class, and
/// they would be many of the faces sent); nor "inside_hit" on a face the
/// rays find fully accessible (samples held back, every other one free).
/// Pinned by tests/hybrid/test_exact_worker.cpp
/// (HybridSendsAmbiguousFacesButSmallOnes) and tests/hybrid/test_hybrid.cpp
/// (InsideHitAloneSendsOnlyFacesNotFullyAccessible).
/// Nor a face whose doubtful samples exact lines confirmed
/// (lines_confirmed > 0, confirm_by_lines). The reasons stay in the report.
bool hybrid_sends(const FaceAccess& f);

/// Adds the ambiguity reason "thin_occluder" to every positive (negative)
/// face below (above) a face of the opposite orientation whose box, seen
/// along d, overlaps it and is narrower than twice the face's sample spacing
/// sqrt(area / samples), and whose triangles, seen along d, overlap the
/// face's (by more than 1e-7 of the part's size) while lying more than a
/// deflection in front of them, the face's triangles facing the sweep's way
/// and the thin face's back, within ProjectedFaces::kFacingSlack
/// (ProjectedFaces::overlap_in_front): a shadow the rays could miss. Only
/// faces the rays find fully accessible are marked: a missed shadow could
/// not change the class of the others. Where every such thin face overlaps
/// the face's mesh somewhere, the points of overlap
/// (ProjectedFaces::shadow_points, up to 8 a thin face and 32 a face) join
/// AccessResult::doubtful_samples as shadow probes: hybrid's exact lines
/// from them confirm the face (confirm_by_lines) or send it. apply_exact
/// runs it in hybrid and exact modes (not in fast mode, whose output it
/// would change).
void mark_thin_occluders(const PartData& part, AccessResult& access);

/// Adds "edge_partial" to every partially accessible face whose accessible
/// fraction is below 0.05 or above 0.95: the rays' verdict then rests on a
/// few samples at the face's edges, where fast and exact disagree most
/// (scripts/bench-compare.sh). apply_exact runs it in
/// hybrid and exact modes.
void mark_edge_partials(AccessResult& access);

/// Hybrid mode, before the sweeps. A partially accessible face that hybrid
/// would send, for any reason, is first tried by its witnesses
/// (DoubtfulSample::witness): once params.witness_lines lines from free
/// witnesses come out free and as many from blocked ones blocked, it is
/// partial whatever its doubts say, keeps the rays' classes (and their
/// fraction), and counts in stats.witnesses_confirmed. Else, a partial
/// face whose free side is its smaller one (FaceAccess::type_if_blocked,
/// and no "unsampled_piece" or "curved_in_band"): when a line blocks each
/// of its free samples, it is fully inaccessible (every region too), of
/// type type_if_blocked, with the reason "lines_blocked", and counts in
/// stats.lines_blocked. Of type 1 it is not sent (lines_confirmed, as the
/// rays' type 1 stands on any face exact finds fully inaccessible); of type
/// 2 it still is, for exact's Eq. 2, and keeps this class if that check
/// runs out of time. Else: a face that
/// hybrid would send only for
/// doubts about single samples (near_hit, grazing_hit, inside_hit,
/// offset_sensitive, near_perpendicular: its samples within that angle of
/// perpendicular are doubtful; besides small_face; and thin_occluder on a
/// face with shadow probes, which must all come out free) rests on those
/// samples alone: the
/// rest of its samples are as sure as any face's that is not sent. Each of
/// its doubtful samples (AccessResult::doubtful_samples) is re-decided by an
/// exact line (ExactLines); when every line agrees with the rays
/// (a held sample: blocked on a fully inaccessible face, free on a fully
/// accessible one, either on a partial one), the face keeps the rays'
/// classes, lines_confirmed says how many samples the lines checked, and
/// hybrid_sends no longer sends it. Faces with more doubtful samples than
/// params.max_lines_per_face, and all faces once the lines have used
/// params.lines_budget_fraction of the part budget, are left as they were.
/// Adds the faces and lines to `stats`.
void confirm_by_lines(const PartData& part, AccessResult& access,
                      const ExactParams& params, ExactStats& stats);

/// How dear a face's exact check is, by the rays' orientation and the
/// surface, from cheap to dear: 0 perpendicular analytic, 1 directed plane,
/// 2 directed cylinder, cone, sphere or torus, 3 dual analytic, 4 directed
/// free-form, 5 dual free-form: dual faces are split at their silhouettes
/// first, free-form ones numerically (tests/hybrid/test_exact_worker.cpp,
/// CostRankOrdersTheKindsOfFaces).
int exact_cost_rank(const FaceAccess& f);

/// Runs the exact path on the faces of `access` that `mode` selects (none
/// for fast, the ambiguous ones for hybrid, all for exact) and
/// replaces their classes with the exact ones: first the faces the rays
/// find fully accessible (where a wrong ray result is a missed undercut),
/// each group cheapest first by exact_cost_rank, ties in id order. Source
/// becomes "exact",
/// `ambiguity` keeps the reasons the face was sent (exact mode adds none). A
/// face whose check times out or fails keeps the rays' result and gains the
/// reason "exact_timeout" or "exact_failed"; a face whose exact type test
/// ran out of its budget takes the exact class, the rays' type and the
/// reason "exact_type_timeout". Parts without a B-rep solid
/// (procedural test data) are left as they are.
/// The checks run under `worker`'s hard budgets (run_exact_tasks).
ExactStats apply_exact(const PartData& part, AccessResult& access, Mode mode,
                       const ExactParams& params,
                       const WorkerParams& worker = {});

/// One solid for apply_exact on many.
struct ExactSolid {
  const PartData* part = nullptr;
  AccessResult* access = nullptr;
};

/// apply_exact on many solids, with the exact checks of all in one worker
/// process (run_exact_tasks); each solid keeps its own budgets and gets its
/// own stats (its ms: its marks, lines, checks and merge).
std::vector<ExactStats> apply_exact(const std::vector<ExactSolid>& solids,
                                    Mode mode, const ExactParams& params,
                                    const WorkerParams& worker = {});

/// Copies one exact result onto a face (the policy of apply_exact).
void merge_exact(const ExactFaceResult& exact, FaceAccess& face);

/// How the sweeps would change a face's class against the rays: open it
/// (the rays fully inaccessible, the sweeps fully accessible), close it
/// (the rays fully accessible, the sweeps fully inaccessible), or neither.
/// A partial result is never checked, not even with a sliver of 5 % on
/// one side: a strip thinner than the sampling is what the sweeps are for
/// (docs/design/local-offsets.md).
enum class SweepChange { kNone, kOpens, kCloses };
SweepChange sweep_change(const FaceAccess& rays, const ExactFaceResult& exact);

/// Lines that must agree with the rays before they overrule the sweeps.
inline constexpr int kOverruleLines = 3;

/// Hybrid, before a change of class by the sweeps (src/hybrid/sweep_overrule.cpp):
/// exact lines from up to about `max_lines` of the face's interior samples,
/// spread over it (along the side of d each faces, both ways from a
/// perpendicular one, within perpendicular_band_deg of perpendicular; none
/// within 3 degrees of perpendicular but outside the band). True, the sweeps
/// overruled and the rays' class kept, when no line agrees with the sweeps (a
/// free line where they open the face, a blocked one where they close it) and
/// at least kOverruleLines agree with the rays. Lines cast are added to `cast`
/// (optional). Pinned by tests/hybrid/test_sweep_overrule.cpp.
bool sweeps_overruled(const PartData& part, ExactLines& lines,
                      const FaceAccess& rays, SweepChange change,
                      const Vec3& direction, int max_lines, int* cast,
                      double perpendicular_band_deg);

}  // namespace demold
