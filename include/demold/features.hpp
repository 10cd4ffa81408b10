// Mold feature recognition (Bassi, Reddy & Bedi 2010, §4–§6, Appendices A
// and B): simple protrusions, depressions with their bounding edge loops,
// Type-I and Type-II intersections, a verified release direction per
// undercut, and the core / cavity / core-cavity / additional groups of the
// remaining faces. Plain C++ on the face graph and the accessibility
// classes; release directions are checked with the rays (RayScene).
#pragma once

#include <string>
#include <vector>

#include "demold/accessibility.hpp"
#include "demold/part.hpp"

namespace demold {

class RayScene;

enum class FeatureType {
  kSimpleProtrusion,          ///< §5.1
  kBlindDepression,           ///< §6.3 i
  kThroughDepression,         ///< §6.3 ii: through, free from both sides
  kThroughDepressionOneSide,  ///< §6.3 iii: through, free from one side
  kTypeIIntersection,         ///< §6.2: shut-off loop with a core/cavity
  kBoundedTypeII,             ///< §6.4: parent or child of a convex loop
  kUnboundedTypeII,           ///< §6.4: no convex loop separates the two
  kSplitCoreDepression,       ///< §6.3 v
  kCore,                      ///< remaining faces, grouped
  kCavity,
  kCoreCavity,
  kAdditional  ///< shadowed only by protrusions, or left over side-core faces
};
/// "simple_protrusion", "blind_depression", ... as written in reports.
const char* feature_type_name(FeatureType t);

/// How a side-core feature is released (docs/design/side-actions.md).
enum class SideAction {
  kNone,     ///< no straight release and no lifter: the undercut stays
  kSlider,   ///< a verified straight release out of the part
  kLifter,   ///< core side: a short pull across d while the part ejects
  kBumpOff,  ///< a stroke of at most FeatureParams::bump_off_mm: stripped
};
/// "none", "slider", "lifter", "bump_off" as written in reports.
const char* side_action_name(SideAction a);

struct FeatureParams {
  /// Band of perpendicular faces along a release direction r (|n.r| <=
  /// sin(band) is perpendicular: rays from an offset point). Degrees.
  /// Default 1 (looser than the parting band: release directions come
  /// from measured normals).
  double release_band_deg = 1.0;
  /// Samples per face used to verify a release direction (evenly strided
  /// over the face's interior samples). Default 100000: all of them, so
  /// that every verified direction holds for every sample (a stride lets a
  /// verified direction fail the check with all samples). Rays are cheap; the search pre-filters each candidate
  /// direction on 12 samples a face.
  int verify_samples_per_face = 100000;
  /// A face counts as free along r when at least this share of its probed
  /// samples is free (1 = every sample). Default 1.
  double verify_free_share = 1.0;
  /// Nearby search when the Appendix B direction fails: cones of these
  /// half-angles (degrees) around it, `search_azimuths` directions each.
  std::vector<double> search_angles_deg = {3, 6, 10, 15, 20, 30, 45};
  int search_azimuths = 12;
  /// Then the part's axes and the diagonals between them (26 directions)
  /// within 90 degrees of the first direction, nearest first. Default true.
  bool search_axes = true;
  /// Appendix A: a part point more than this far (relative to the part's
  /// diagonal, at least 2 deflections) outside a face's tangent plane
  /// keeps it off the convex hull. Default 1e-4.
  double hull_tolerance_relative = 1e-4;
  /// Split partial-outer-boundary-accessible faces into their accessible
  /// and inaccessible samples (beyond the paper, Fig. 15c). Default true.
  bool split_poba_faces = true;
  /// `--bump-off`: an undercut whose side core would travel at most this
  /// far (mm, absolute: what the part's material strips off) is bump_off.
  /// Default 0.05.
  double bump_off_mm = 0.05;
  /// A lifter's or bump-off's bounded check runs this much past its stroke:
  /// the larger of this share of the stroke and 2 deflections. Default 0.1.
  double stroke_clearance_share = 0.1;
};

struct Feature {
  int id = 0;  ///< 1-based within the solid
  FeatureType type = FeatureType::kCore;
  std::vector<FaceId> faces;  ///< ascending
  /// Edge loops, each ordered by connectivity: bounding loops of
  /// depressions, the concave loop of a protrusion, the shut-off loop of a
  /// Type-I intersection, the convex loop of a bounded Type-II child.
  std::vector<std::vector<EdgeId>> loops;
  /// Unit release direction of a side core; meaningful when has_release.
  bool has_release = false;
  Vec3 release_direction;
  /// An undercut for which no direction frees every face ("no straight
  /// release": an internal groove, say).
  bool no_straight_release = false;
  bool verified = false;  ///< the release check passed along it
  /// Unbounded Type-II: the release direction of each loop (both features
  /// involved); otherwise the Appendix B direction of each loop.
  std::vector<Vec3> loop_directions;
  int parent = 0;               ///< feature id, 0 = none
  std::vector<int> children;    ///< feature ids
  std::vector<int> intersects;  ///< feature ids (Type-I partners, ...)
  /// Side-core travel along the release direction to pull its molding
  /// surface out through the opening (mm: from the deepest point of the
  /// faces to the outermost point of the loops); projected area (mm^2):
  /// the largest loop projected on the plane normal to the release
  /// direction (the side core's cross-section), or the projected area of
  /// the faces facing it if larger; depth: the extent of the faces along
  /// it (mm). 0 without a release direction.
  double stroke = 0, projected_area = 0, depth = 0;
  /// Bounded Type-II children: "blind" or "through"; "" otherwise.
  std::string child_kind;
  /// Faces split by the POBA step (beyond the paper) within this feature.
  std::vector<FaceId> split_faces;
  /// Side-core features: how the undercut is released, the unit pull of
  /// that action (the slider's release direction, the lifter's travel
  /// across d, the bump-off's) and its travel, mm (0 for none).
  SideAction side_action = SideAction::kNone;
  Vec3 action_pull;
  double action_stroke = 0;
  /// True for the undercuts that need a side core (every type but the
  /// groups and Type-I shut-offs).
  bool side_core() const;
};

struct FeatureResult {
  std::vector<Feature> features;  ///< features[i].id == i + 1
  /// Feature id of every face (index FaceId - 1), 0 if none.
  std::vector<int> face_feature;
  std::vector<FaceId> convex_hull_faces;  ///< Appendix A, ascending
  /// Partial-outer-boundary-accessible faces split into accessible and
  /// inaccessible samples, with the inaccessible share of each.
  std::vector<FaceId> split_faces;
  int side_cores = 0;  ///< features with side_core()
  /// Side-core features by side action.
  int sliders = 0, lifters = 0, bump_offs = 0, no_action = 0;
  double ms = 0;
};

/// Recognizes the mold features of `part` from its face classes `access`
/// (along access.direction). `scene` must be built from part.mesh.
FeatureResult recognize_features(const PartData& part,
                                 const AccessResult& access,
                                 const RayScene& scene,
                                 const FeatureParams& params = {});

}  // namespace demold
