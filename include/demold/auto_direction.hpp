// `--direction auto`: rank candidate parting directions of a part with the
// fast path and pick the best.
#pragma once

#include <string>
#include <vector>

#include "demold/part.hpp"

namespace demold {

struct AccessParams;
struct SceneParams;
struct FeatureParams;

/// One candidate and its score. ±d is one direction for a two-piece mold
/// (core and cavity swap), so each candidate stands for both signs.
struct DirectionCandidate {
  Vec3 direction;            ///< unit, sign folded (largest component positive)
  std::string source;        ///< "axis", "inertia", "plane", "cylinder", "cone"
  int side_core_groups = 0;  ///< summed over the solids
  double undercut_area_share = 0;  ///< inaccessible area / area, all solids
  /// Side-core features by side action, summed over the solids.
  int sliders = 0, lifters = 0, bump_offs = 0, no_action = 0;
  /// What the mold costs in side actions: mold_cost() of the counts.
  int cost = 0;
  /// How far the direction lies from the nearest coordinate axis, degrees.
  double off_axis_deg = 0;
  /// Every solid's parting line is closed planar loops only.
  bool planar_parting = false;
};

/// Side actions in units of a slider: a bump-off costs nothing, a slider 1,
/// a lifter 2 (it moves with the ejector, across d), an undercut with no
/// straight release 4 (a collapsible core or a change of the part).
int mold_cost(int sliders, int lifters, int bump_offs, int no_action);

struct AutoDirection {
  bool used = false;
  Vec3 best;
  std::vector<DirectionCandidate> ranked;  ///< best first
};

/// Candidate directions of one solid: the coordinate axes, the principal
/// axes of inertia (of the closed mesh), the normals of the largest planar
/// faces and the axes of the largest cylinders and cones; sign-folded and
/// without near-duplicates (within 2 degrees).
std::vector<DirectionCandidate> candidate_directions(const PartData& part);

/// Scores every candidate of every solid with the fast path and feature
/// recognition (one BVH per solid, reused) and ranks them by what the mold
/// costs (mold_cost of the side actions), then by undercut area (shares
/// within 1e-3 tie), then toward the part's axes (within 1 degree ties),
/// then a planar parting line first.
AutoDirection choose_direction(const std::vector<PartData>& solids,
                               const SceneParams& scene,
                               const AccessParams& access,
                               const FeatureParams& features);

}  // namespace demold
