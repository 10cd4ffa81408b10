// The independent reference (issue 31): each face judged by exact OCCT lines
// cast from dense, area-stratified points of its B-rep, kept off its
// boundary. It shares no code with the rays (rays/, src/classify*) nor with
// the exact path (brep/exact_*.cpp, src/common/projected_faces.cpp), so that every
// mode can be scored against it (docs/design/reference.md).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "demold/accessibility.hpp"
#include "demold/geometry.hpp"
#include "demold/part.hpp"

namespace demold {

/// How the reference samples a face and casts its lines.
struct ReferenceParams {
  /// Points aimed at on a face (kept points; a face whose boundary margin
  /// leaves less room gets fewer): the larger of samples_per_face and the
  /// face's share of samples_per_solid by area, at most
  /// max_samples_per_face. Defaults 32, 10000 and 2000: a blocked strip of
  /// 2 % of a large face is still seen.
  int samples_per_face = 32;
  int samples_per_solid = 10000;
  int max_samples_per_face = 2000;
  /// Grid refinements tried when a face keeps under a quarter of its aim
  /// (trimmed faces filling little of their UV box). Default 4.
  int max_refinements = 4;
  /// Half-width of the perpendicular band, degrees: |n.d| <= sin(band) is a
  /// perpendicular point, free when either way along d is free. The
  /// reference's own (`demold reference --band`), shares nothing with the
  /// analysis's band; its default 0.5 is the same as
  /// AccessParams::perpendicular_band_deg's, so that by default both judge
  /// the same points perpendicular.
  double perpendicular_band_deg = 0.5;
  /// A point is kept only this far (3D, mm) from every edge of its face:
  /// max(margin_tolerances x the largest tolerance of the edges of the face
  /// and its neighbours, margin_relative x the face's own size (the square
  /// root of its area)), and margin_tolerances x a vertex's tolerance from
  /// each vertex. A face too narrow for any point gets a second try with
  /// the tolerance term alone. Defaults 4 and 1e-3.
  double margin_tolerances = 4.0;
  double margin_relative = 1e-3;
  /// Each line starts off the face along its outward normal by
  /// max(start_tolerances x that largest tolerance, start_relative x the
  /// face's size), at most half the boundary margin, and ignores
  /// intersections closer to the face than that offset. Defaults 2 and 1e-5
  /// (0.1 um on a 10 mm face: below any pocket worth the name).
  double start_tolerances = 2.0;
  double start_relative = 1e-5;
  /// Tolerance handed to OCCT's line/face intersector, mm. Default 1e-7.
  double intersection_tolerance = 1e-7;
  /// A release is free when every face of its feature is free along it on
  /// at least this area-weighted share of its points. Default 0.99.
  double release_free_share = 0.99;
  /// Release lines: |n.r| <= sin(band) counts as perpendicular to the
  /// release r (cast along +r only, as the side core slides). Degrees.
  /// Default 1 (FeatureParams::release_band_deg).
  double release_band_deg = 1.0;
  /// Trace every line of this face (id, of solid trace_solid) into
  /// ReferenceResult::trace, to check a disagreement by hand. 0: none.
  FaceId trace_face = 0;
  int trace_solid = 1;
};

/// One traced line: from a point of the face (start = point + offset x
/// normal) along `direction`; the nearest hit beyond the offset, if any.
struct TracedLine {
  Vec3 point, normal, direction;
  double offset = 0;
  bool blocked = false;
  FaceId hit_face = 0;      ///< 0 when free
  double hit_distance = 0;  ///< from the start, mm
};

/// A release to check: a feature of a solid, its faces and its direction.
struct ReleaseQuery {
  std::string label;  ///< who claimed it (e.g. the mode), copied through
  int solid_index = 0;
  int feature_id = 0;
  Vec3 direction;
  std::vector<FaceId> faces;
  /// Faces the mode split: the feature holds only their part blocked
  /// along ±d, and only those points are checked.
  std::vector<FaceId> split_faces;
};

/// One face along one direction, by its points' lines.
struct ReferenceFace {
  FaceId id = 0;
  double area = 0;  ///< exact, mm^2
  /// Points kept, and how they faced d: n.d > sin(band), < -sin(band), or
  /// in between.
  int samples = 0, positive = 0, negative = 0, perpendicular = 0;
  int blocked = 0;  ///< points whose line(s) hit the solid
  /// Area-weighted share of free points; 0 without points.
  double accessible_fraction = 0;
  /// By counts: no point blocked, some, all; kUnknown without points.
  Access access = Access::kUnknown;
  double margin = 0;        ///< boundary margin used, mm
  double start_offset = 0;  ///< line start offset used, mm
};

/// The answer to one ReleaseQuery.
struct ReleaseCheck {
  ReleaseQuery query;
  /// Per face of query.faces (same order): points, blocked points and the
  /// area-weighted free share along the release.
  std::vector<int> samples, blocked;
  std::vector<double> free_fraction;
  bool free = false;    ///< every face free on >= release_free_share
  std::string problem;  ///< why it could not be checked ("" when checked)
};

struct ReferenceSolid {
  int solid_index = 0;               ///< 1-based, as in the analysis report
  std::vector<ReferenceFace> faces;  ///< index FaceId - 1
  long lines = 0;                    ///< lines cast
  double ms = 0;                     ///< wall-clock time of this solid
};

struct ReferenceResult {
  std::string input;
  Vec3 direction;  ///< unit
  ReferenceParams params;
  std::vector<ReferenceSolid> solids;
  std::vector<ReleaseCheck> releases;
  std::vector<TracedLine> trace;      ///< ReferenceParams::trace_face's lines
  std::vector<std::string> warnings;  ///< loading and rejected solids
  double ms = 0;
};

/// Reads `path` as analyze does (same healing, same face ids), judges every
/// face of every valid solid along the unit direction `d`, and checks each
/// release of `releases` on its solid.
/// @param path STEP, IGES or BREP file
/// @param d parting direction (normalised here; must not be zero)
/// @param releases features' release directions to check (may be empty)
/// @param params sampling and line parameters
/// Throws demold::Error as load_part does.
ReferenceResult reference_file(const std::string& path, const Vec3& d,
                               const std::vector<ReleaseQuery>& releases,
                               const ReferenceParams& params = {});

/// The reference as JSON (schema "demold.reference/1"): solids[].faces[]
/// shaped like the analysis report's faces (id, area, access,
/// accessible_fraction) with their sample counts, and releases[].
std::string reference_json(const ReferenceResult& r, int indent = 2);

/// A short table for people: per solid the class counts and the faces that
/// are not fully accessible, then the releases.
void print_reference_table(std::ostream& out, const ReferenceResult& r);

/// The releases an analysis report marks verified: every feature of every
/// solid with a release_direction and "verified": true, labelled with the
/// report's mode. Throws Error(kBadOption) when `report_json_text` is not a
/// demold report.
std::vector<ReleaseQuery> verified_releases(
    const std::string& report_json_text);

}  // namespace demold
