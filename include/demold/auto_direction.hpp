// `--direction auto`: rank candidate parting directions of a part with the
// fast path and pick the best.
#pragma once

#include <string>
#include <vector>

#include "demold/part.hpp"

namespace demold {

struct AccessParams;
struct SceneParams;

/// One candidate and its score. ±d is one direction for a two-piece mold
/// (core and cavity swap), so each candidate stands for both signs.
struct DirectionCandidate {
  Vec3 direction;            ///< unit, sign folded (largest component positive)
  std::string source;        ///< "axis", "inertia", "plane", "cylinder", "cone"
  int side_core_groups = 0;  ///< summed over the solids
  double undercut_area_share = 0;  ///< inaccessible area / area, all solids
};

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

/// Scores every candidate of every solid with the fast path (one BVH per
/// solid, reused) and ranks them by side-core count, then undercut area.
AutoDirection choose_direction(const std::vector<PartData>& solids,
                               const SceneParams& scene,
                               const AccessParams& access);

}  // namespace demold
