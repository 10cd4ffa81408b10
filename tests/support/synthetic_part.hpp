// Procedural PartData without OCCT: a simple polygon in the x-z plane
// extruded along +y. Every side segment is one planar face, the two caps are
// faces too. Samples, wire samples and the adjacency graph are made the way
// the brep layer makes them, so classification can be tested on exact,
// hand-checkable geometry.
#pragma once

#include <map>
#include <vector>

#include "demold/part.hpp"

namespace demold::testing {

struct Point2 {
  double x, z;
};

/// `profile` is a simple polygon, counter-clockwise seen from -y (x right,
/// z up), extruded from y = 0 to y = length. Face ids: side faces 1..n in
/// profile order (face k joins profile[k-1] and profile[k]), then the cap at
/// y = 0 (n + 1) and the cap at y = length (n + 2). `grid`: samples per
/// triangle edge.
PartData extruded_part(const std::vector<Point2>& profile, double length,
                       int grid = 6);

/// The same part rigidly rotated about `axis` by `angle_rad` (positions,
/// normals and bounding box).
PartData rotated(const PartData& part, const Vec3& axis, double angle_rad);

}  // namespace demold::testing
