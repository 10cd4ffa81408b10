// Parts with undercuts that need side cores: a T-slot, a side groove, a
// ledge over half a wall, side holes and a cylinder lying on a box.
// d = +z throughout; see parts_paper.cpp for the reasoning rules.

#include "part_builders.hpp"

namespace demold::datasets::detail {

namespace {
const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};
}  // namespace

// An 80 x 40 x 40 block with a T-slot running through it along y: neck
// x 30..50 above z 30, wide slot x 20..60, z 15..30.
//  - slot_floor (z 15, x 20..60): free through the neck (x 30..50), under
//    the shoulders elsewhere -> partially accessible; the free strip runs
//    out through the y = 0 and y = 40 edges of its outer wire ->
//    partial_outer_boundary_accessible.
//  - shoulder undersides (z 30): the floor below -> fully inaccessible
//    type 1 (one obstructing face).
//  - slot side walls (x 20, x 60): shoulder above, floor below -> fully
//    inaccessible.
//  - neck walls (x 30, x 50): free above, the floor below (through the
//    slot) -> free along +d only -> cavity.
LabelledPart t_slot() {
  const Profile p = {{0, 0},   {80, 0},  {80, 40}, {50, 40}, {50, 30}, {60, 30},
                     {60, 15}, {20, 15}, {20, 30}, {30, 30}, {30, 40}, {0, 40}};
  LabelledPart part;
  part.name = "t_slot";
  part.description =
      "block with a through T-slot: floor partial_outer_boundary_accessible, "
      "shoulders type 1";
  part.shape = prism_xz(p, 0, 40);
  part.direction = kZ;
  auto at = [&](size_t i) { return edge_probe(p, i, 20); };
  part.faces = {
      accessible("bottom", at(0), kNegative, kCore),
      accessible("wall_x80", at(1), kPerpendicular, kCoreCavity),
      accessible("top_right", at(2), kPositive, kCavity),
      accessible("neck_wall_x50", at(3), kPerpendicular, kCavity),
      inaccessible("shoulder_underside_right", at(4), kNegative, 1),
      inaccessible("slot_wall_x60", at(5), kPerpendicular, std::nullopt),
      partial("slot_floor", at(6), kPositive, kPartialOuterBoundaryAccessible),
      inaccessible("slot_wall_x20", at(7), kPerpendicular, std::nullopt),
      inaccessible("shoulder_underside_left", at(8), kNegative, 1),
      accessible("neck_wall_x30", at(9), kPerpendicular, kCavity),
      accessible("top_left", at(10), kPositive, kCavity),
      accessible("wall_x0", at(11), kPerpendicular, kCoreCavity),
      accessible("cap_y0", {{40, 0, 7}, -kY}, kPerpendicular, kCoreCavity),
      accessible("cap_y40", {{40, 40, 7}, kY}, kPerpendicular, kCoreCavity),
  };
  return part;
}

// An 80 x 40 x 50 block with a groove 15 deep, 10 high (z 20..30) cut into
// its x = 80 wall along y: a classic external undercut.
//  - groove_floor (positive): the groove ceiling's block above -> fully
//    inaccessible, one obstructing face -> type 1.
//  - groove_ceiling (negative): the lower block -> fully inaccessible
//    type 1.
//  - groove_back (x 65): blocked up and down -> fully inaccessible.
//  - the two x = 80 wall pieces: offset outward they lie outside
//    everything -> core_cavity.
LabelledPart side_groove() {
  const Profile p = {{0, 0},   {80, 0},  {80, 20}, {65, 20},
                     {65, 30}, {80, 30}, {80, 50}, {0, 50}};
  LabelledPart part;
  part.name = "side_groove";
  part.description =
      "block with a horizontal groove in one wall: groove faces side_core";
  part.shape = prism_xz(p, 0, 40);
  part.direction = kZ;
  auto at = [&](size_t i) { return edge_probe(p, i, 20); };
  part.faces = {
      accessible("bottom", at(0), kNegative, kCore),
      accessible("wall_x80_lower", at(1), kPerpendicular, kCoreCavity),
      inaccessible("groove_floor", at(2), kPositive, 1),
      inaccessible("groove_back", at(3), kPerpendicular, std::nullopt),
      inaccessible("groove_ceiling", at(4), kNegative, 1),
      accessible("wall_x80_upper", at(5), kPerpendicular, kCoreCavity),
      accessible("top", at(6), kPositive, kCavity),
      accessible("wall_x0", at(7), kPerpendicular, kCoreCavity),
      accessible("cap_y0", {{40, 0, 25}, -kY}, kPerpendicular, kCoreCavity),
      accessible("cap_y40", {{40, 40, 25}, kY}, kPerpendicular, kCoreCavity),
  };
  return part;
}

// A base (x 0..80, z 0..20) with a column (x 60..80, up to z 60) and a
// ledge (x 40..60, z 50..60) that overhangs only half the column's inner
// wall (y 0..20 of 0..40).
//  - column_inner_wall (x 60, L-shaped): offset toward -x, points with
//    y < 20 below the ledge have the ledge above and the base below
//    (blocked both ways); points with y > 20 are free upward -> partially
//    accessible. A perpendicular face gets no boundary class -> null.
//  - base_top (z 20, x 0..60): blocked under the ledge (x 40..60, y < 20),
//    free elsewhere, including its x = 0 edge ->
//    partial_outer_boundary_accessible.
//  - ledge_underside: the base top below -> fully inaccessible type 1.
//  - ledge_tip (x 40) and ledge_side (y 20): free above, the base top below
//    -> free along +d only -> cavity.
//  - top (z 60, column and ledge merged into one L-shaped face) -> cavity.
LabelledPart half_ledge_wall() {
  const Profile p = {{0, 0}, {80, 0}, {80, 60}, {60, 60}, {60, 20}, {0, 20}};
  LabelledPart part;
  part.name = "half_ledge_wall";
  part.description =
      "ledge over half of a wall: perpendicular wall partially accessible";
  // The ledge box reaches 2 mm into the column so that the fuse is a real
  // overlap; its y = 0 and z = 60 faces merge with the column's.
  part.shape = fuse(prism_xz(p, 0, 40), box({40, 0, 50}, {62, 20, 60}));
  part.direction = kZ;
  part.faces = {
      accessible("bottom", {{40, 20, 0}, -kZ}, kNegative, kCore),
      accessible("wall_x80", {{80, 20, 30}, kX}, kPerpendicular, kCoreCavity),
      accessible("top", {{70, 20, 60}, kZ}, kPositive, kCavity),
      partial("column_inner_wall", {{60, 30, 35}, -kX}, kPerpendicular, ""),
      partial("base_top", {{20, 20, 20}, kZ}, kPositive,
              kPartialOuterBoundaryAccessible),
      accessible("wall_x0", {{0, 20, 10}, -kX}, kPerpendicular, kCoreCavity),
      inaccessible("ledge_underside", {{50, 10, 50}, -kZ}, kNegative, 1),
      accessible("ledge_tip", {{40, 10, 55}, -kX}, kPerpendicular, kCavity),
      accessible("ledge_side", {{50, 20, 55}, kY}, kPerpendicular, kCavity),
      accessible("front_y0", {{40, 0, 10}, -kY}, kPerpendicular, kCoreCavity),
      accessible("back_y40", {{40, 40, 10}, kY}, kPerpendicular, kCoreCavity),
  };
  return part;
}

// A 60 x 40 x 40 box with a through hole r 8 along y at (x 30, z 20).
// The hole wall is dual (its axis is perpendicular to d). Its upper half
// faces down (n points to the axis): going down it crosses the hole and
// enters the material under it. Its lower half faces up and runs into the
// material above. Every point is blocked -> fully inaccessible, side_core;
// both regions fully inaccessible. Type 1: split at the silhouettes (as
// the paper types regions), each half is shadowed by the other alone, one
// connected sheet, and its sweep minus the part falls into two bodies, the
// hole's air and the space above the box (Eq. 2). The y faces (with the
// hole's circle) are free both ways -> core_cavity.
LabelledPart box_through_side_hole() {
  LabelledPart part;
  part.name = "box_through_side_hole";
  part.description =
      "box with a through hole perpendicular to d: dual hole wall side_core";
  // Seam at +x (the silhouette at z 20), far from the probe at the bottom.
  part.shape =
      cut(box({0, 0, 0}, {60, 40, 40}), cylinder({30, -10, 20}, kY, kX, 8, 60));
  part.direction = kZ;
  part.faces = {
      accessible("top", {{30, 20, 40}, kZ}, kPositive, kCavity),
      accessible("bottom", {{30, 20, 0}, -kZ}, kNegative, kCore),
      accessible("wall_x0", {{0, 20, 20}, -kX}, kPerpendicular, kCoreCavity),
      accessible("wall_x60", {{60, 20, 20}, kX}, kPerpendicular, kCoreCavity),
      accessible("wall_y0", {{10, 0, 10}, -kY}, kPerpendicular, kCoreCavity),
      accessible("wall_y40", {{10, 40, 10}, kY}, kPerpendicular, kCoreCavity),
      dual("hole_wall", {{30, 20, 12}, kZ}, kFullyInaccessible, kSideCore,
           {{kPositive, kFullyInaccessible}, {kNegative, kFullyInaccessible}},
           /*type=*/1, /*boundary=*/""),
  };
  return part;
}

// The same box with a blind hole r 8 from y = 0 to y = 25. The hole wall is
// dual and fully inaccessible, type 1, as in box_through_side_hole. The
// flat hole bottom (y 25, normal -y) is perpendicular; offset into the
// hole, up and down both hit the hole wall -> fully inaccessible.
LabelledPart box_blind_side_hole() {
  LabelledPart part;
  part.name = "box_blind_side_hole";
  part.description =
      "box with a blind side hole: dual hole wall and flat bottom side_core";
  part.shape =
      cut(box({0, 0, 0}, {60, 40, 40}), cylinder({30, -10, 20}, kY, kX, 8, 35));
  part.direction = kZ;
  part.faces = {
      accessible("top", {{30, 20, 40}, kZ}, kPositive, kCavity),
      accessible("bottom", {{30, 20, 0}, -kZ}, kNegative, kCore),
      accessible("wall_x0", {{0, 20, 20}, -kX}, kPerpendicular, kCoreCavity),
      accessible("wall_x60", {{60, 20, 20}, kX}, kPerpendicular, kCoreCavity),
      accessible("wall_y0", {{10, 0, 10}, -kY}, kPerpendicular, kCoreCavity),
      accessible("wall_y40", {{30, 40, 20}, kY}, kPerpendicular, kCoreCavity),
      dual("hole_wall", {{30, 12, 12}, kZ}, kFullyInaccessible, kSideCore,
           {{kPositive, kFullyInaccessible}, {kNegative, kFullyInaccessible}},
           /*type=*/1, /*boundary=*/""),
      inaccessible("hole_bottom", {{30, 25, 20}, -kY}, kPerpendicular,
                   std::nullopt),
  };
  return part;
}

// A 100 x 60 x 30 box with a cylinder r 12, 60 long (x 20..80), lying along
// x on its top and sunk 6 mm into it (axis at z 36), fused.
//  - cylinder (dual, the part above z 30): the upper half faces up and is
//    free -> positive region fully accessible. The exposed lower strips
//    (z 30..36, facing down) have the box top right below them -> negative
//    region fully inaccessible. So the face is partially accessible ->
//    side_core. Its boundary class is left unchecked (the paper only
//    classifies the boundary of positive/negative faces).
//  - box_top (z 30, with the cylinder's footprint as a hole): the two strips
//    1.6 mm wide beside the footprint are under the cylinder's lower
//    flanks, the rest is free, including the whole outer wire ->
//    partial_outer_boundary_accessible (the paper's "full or partial
//    overlapping" of the outer boundary).
//  - end caps (x 20, x 80): perpendicular; free upward, the box top below
//    -> free along +d only -> cavity.
LabelledPart box_horizontal_cylinder() {
  LabelledPart part;
  part.name = "box_horizontal_cylinder";
  part.description =
      "cylinder lying along x sunk into a box top: dual face with an "
      "undercut lower half";
  // Seam at -z, inside the box, so the exposed face has no seam edge.
  part.shape = fuse(box({0, 0, 0}, {100, 60, 30}),
                    cylinder({20, 30, 36}, kX, -kZ, 12, 60));
  part.direction = kZ;
  part.faces = {
      dual("cylinder", {{50, 30, 48}, kZ}, kPartiallyAccessible, kSideCore,
           {{kPositive, kFullyAccessible}, {kNegative, kFullyInaccessible}},
           /*type=*/0, /*boundary=*/std::nullopt),
      accessible("cap_x20", {{20, 30, 38}, -kX}, kPerpendicular, kCavity),
      accessible("cap_x80", {{80, 30, 38}, kX}, kPerpendicular, kCavity),
      partial("box_top", {{10, 10, 30}, kZ}, kPositive,
              kPartialOuterBoundaryAccessible),
      accessible("bottom", {{50, 30, 0}, -kZ}, kNegative, kCore),
      accessible("wall_x0", {{0, 30, 15}, -kX}, kPerpendicular, kCoreCavity),
      accessible("wall_x100", {{100, 30, 15}, kX}, kPerpendicular, kCoreCavity),
      accessible("wall_y0", {{50, 0, 15}, -kY}, kPerpendicular, kCoreCavity),
      accessible("wall_y60", {{50, 60, 15}, kY}, kPerpendicular, kCoreCavity),
  };
  return part;
}

}  // namespace demold::datasets::detail
