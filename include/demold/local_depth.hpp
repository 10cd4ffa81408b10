// How deep the features next to a face are: the bound of every offset that
// probes a perpendicular face from outside it (the exact path's offset
// body, the lines of hybrid, the rays). A share of the part's diagonal
// loses every feature shallower than it (docs/design/local-offsets.md).
#pragma once

#include <limits>

#include "demold/part.hpp"

namespace demold {

/// The least height above face `id` of what its neighbours raise beside
/// it: over each face G sharing an edge with it, the points of G's other
/// edges that touch it nowhere (no common vertex), each measured along the
/// outward normal of the face's nearest sample (exact on planes; on curved
/// faces off by the curvature between sample and point). Only heights
/// above the face count (a wall that falls away from a top face raises
/// nothing over it): the depth of a pocket for its floor, the overhang of a
/// collar for the neck under it. +infinity when nothing rises beside the
/// face, when it has no samples, or no face graph.
/// Pinned by tests/hybrid/test_local_depth.cpp (LocalDepthOf.*).
double local_depth(const PartData& part, FaceId id);

/// Of a face's local depth, the share an offset off it may take: a probe
/// point a quarter of the depth out stays well inside the feature.
inline constexpr double kDepthShare = 0.25;

/// `offset` (mm), bounded by kDepthShare x `depth` (mm).
inline double offset_within_depth(double offset, double depth) {
  const double bound = kDepthShare * depth;
  return bound < offset ? bound : offset;
}

}  // namespace demold
