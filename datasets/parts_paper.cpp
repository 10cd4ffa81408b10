// The surfaces of the paper's Fig. 2 (S2..S5; S1 is plain_box's top) and
// Fig. 4 (type 1 and type 2 inaccessible faces), one part each.
//
// All are prisms of an (x, z) profile, 40 deep in y, with d = +z, except
// roof_hole_cavity. The y = 0 and y = 40 caps of a prism are perpendicular
// and nothing lies beyond them in y, so they are always free both ways ->
// core_cavity.
//
// Reasoning used below, with d = +z:
//  - a positive face is blocked at a point if the ray up from it enters the
//    material; a negative face likewise downward;
//  - a perpendicular face is offset slightly outward and rays go both up
//    and down; a point is free if either ray is.
//  - inaccessible_type: the obstructing faces are the faces where the rays
//    first enter the material. It is only given when the paper's own test
//    (Eq. 2: Bswept1 - Boriginal splits into several bodies -> type 1)
//    agrees with that first-hit reading; and never for perpendicular faces,
//    which the paper does not type.

#include "part_builders.hpp"

namespace demold::datasets::detail {

namespace {
const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

ExpectedFace cap_y0(const Vec3& p) {
  return accessible("cap_y0", {p, -kY}, kPerpendicular, kCoreCavity);
}
ExpectedFace cap_y40(const Vec3& p) {
  return accessible("cap_y40", {p, kY}, kPerpendicular, kCoreCavity);
}
}  // namespace

// Fig. 2 S2 / Fig. 4a: a slot (x 0..60, z 20..40) open to -x under one
// overhanging plate (x -10..80, z 40..50) that sticks out 10 mm past the
// base's left wall.
//  - slot_floor (z 20, x 0..60): every point is under the plate ->
//    fully inaccessible; the rays all first enter through the plate's
//    underside, one face -> type 1 (and Eq. 2 splits the sweep into the
//    slot and the space above the plate -> type 1 too).
//  - plate_underside (z 40, x -10..60), negative: down from x < 0 there is
//    no material (the base starts at x = 0); from x > 0 the floor blocks ->
//    partially accessible, and the free strip reaches the outer wire (the
//    x = -10 edge) -> partial_outer_boundary_accessible.
//  - slot_back_wall (x 60, z 20..40): plate above, floor below ->
//    fully inaccessible.
//  - base_left_wall (x 0, z 0..20): the plate is above it, nothing below ->
//    free along -d only -> core.
//  - plate_tip (x -10): nothing above or below -> core_cavity.
LabelledPart overhang_slot_type1() {
  const Profile p = {{0, 0},    {80, 0},  {80, 50}, {-10, 50},
                     {-10, 40}, {60, 40}, {60, 20}, {0, 20}};
  LabelledPart part;
  part.name = "overhang_slot_type1";
  part.description =
      "slot under one overhanging plate: floor fully inaccessible type 1 "
      "(Fig. 2 S2, Fig. 4a)";
  part.shape = prism_xz(p, 0, 40);
  part.direction = kZ;
  auto at = [&](size_t i) { return edge_probe(p, i, 20); };
  part.faces = {
      accessible("bottom", at(0), kNegative, kCore),
      accessible("right_wall", at(1), kPerpendicular, kCoreCavity),
      accessible("top", at(2), kPositive, kCavity),
      accessible("plate_tip", at(3), kPerpendicular, kCoreCavity),
      partial("plate_underside", at(4), kNegative,
              kPartialOuterBoundaryAccessible),
      inaccessible("slot_back_wall", at(5), kPerpendicular, std::nullopt),
      inaccessible("slot_floor", at(6), kPositive, 1),
      accessible("base_left_wall", at(7), kPerpendicular, kCore),
      cap_y0({70, 0, 10}),
      cap_y40({70, 40, 10}),
  };
  return part;
}

// Fig. 2 S3 / Fig. 4b,c: a floor (z 20, x 10..90) between two columns,
// shadowed by two stepped overhangs that do not touch: the left one
// (x 0..60, z 40..50) and the right one (x 50..100, z 60..70), which overlap
// in plan over x 50..60.
//  - floor: rays from x < 60 first enter the left underside, from x > 60
//    the right underside; the two faces are not adjacent -> fully
//    inaccessible type 2. (Eq. 2: the sweep minus the part stays one body,
//    connected through the gap between the overhangs -> not type 1.)
//  - left_underside (z 40, x 10..60): the floor below -> fully inaccessible
//    type 1 (one obstructing face; Eq. 2 splits off the space under the
//    base).
//  - right_underside (z 60, x 50..90): blocked by the left overhang's top
//    over x 50..60 and by the floor elsewhere -> fully inaccessible. Its
//    type is borderline: the first-hit faces (left top, floor) are not
//    adjacent (type 2), but the base alone blocks every ray eventually, and
//    the paper's Eq. 2 sees a split sweep (type 1). Left unchecked.
//  - left_top (z 50, x 0..60): free for x < 50, under the right overhang
//    for x 50..60 -> partially accessible, the free part reaches the outer
//    wire -> partial_outer_boundary_accessible.
//  - right_tip (x 50, z 60..70): free above; below it lies the left
//    overhang's top -> free along +d only -> cavity.
//  - left_tip (x 60, z 40..50): the right overhang above, the floor below
//    -> fully inaccessible. So are both inner column walls.
LabelledPart stepped_overhangs_type2() {
  const Profile p = {{0, 0},   {100, 0}, {100, 70}, {50, 70},
                     {50, 60}, {90, 60}, {90, 20},  {10, 20},
                     {10, 40}, {60, 40}, {60, 50},  {0, 50}};
  LabelledPart part;
  part.name = "stepped_overhangs_type2";
  part.description =
      "floor shadowed by two disjoint stepped overhangs: fully inaccessible "
      "type 2 (Fig. 2 S3, Fig. 4b,c)";
  part.shape = prism_xz(p, 0, 40);
  part.direction = kZ;
  auto at = [&](size_t i) { return edge_probe(p, i, 20); };
  part.faces = {
      accessible("bottom", at(0), kNegative, kCore),
      accessible("right_outer_wall", at(1), kPerpendicular, kCoreCavity),
      accessible("right_top", at(2), kPositive, kCavity),
      accessible("right_tip", at(3), kPerpendicular, kCavity),
      inaccessible("right_underside", at(4), kNegative, std::nullopt),
      inaccessible("right_column_inner_wall", at(5), kPerpendicular,
                   std::nullopt),
      inaccessible("floor", at(6), kPositive, 2),
      inaccessible("left_column_inner_wall", at(7), kPerpendicular,
                   std::nullopt),
      inaccessible("left_underside", at(8), kNegative, 1),
      inaccessible("left_tip", at(9), kPerpendicular, std::nullopt),
      partial("left_top", at(10), kPositive, kPartialOuterBoundaryAccessible),
      accessible("left_outer_wall", at(11), kPerpendicular, kCoreCavity),
      cap_y0({50, 0, 10}),
      cap_y40({50, 40, 10}),
  };
  return part;
}

// Fig. 2 S4: an 80 x 60 x 50 box with a closed inner chamber
// (x 10..70, y 10..50, z 20..40) whose only opening is a vertical hole
// (r 8 at x 40, y 30) through the 10 mm roof.
//  - chamber_floor: the roof covers all of it but the disc under the hole:
//    partially accessible, and its whole outer wire is under the roof (the
//    roof extends 10 mm past it on every side) ->
//    outer_boundary_inaccessible.
//  - chamber_ceiling (negative, the roof's underside): the floor below ->
//    fully inaccessible type 1 (one obstructing face; Eq. 2 splits off the
//    space under the part).
//  - chamber walls: the roof above, the floor below -> fully inaccessible.
//  - hole_wall: perpendicular; offset into the hole it is free upward and
//    blocked downward by the chamber floor -> free along +d only -> cavity.
//  - top (with the hole) -> cavity; bottom -> core; outer walls ->
//    core_cavity.
LabelledPart roof_hole_cavity() {
  LabelledPart part;
  part.name = "roof_hole_cavity";
  part.description =
      "inner chamber reached through a hole in its roof: floor "
      "outer_boundary_inaccessible (Fig. 2 S4)";
  const TopoDS_Shape chamber =
      cut(box({0, 0, 0}, {80, 60, 50}), box({10, 10, 20}, {70, 50, 40}));
  // The hole's tool starts in the chamber void; its seam faces +x, away
  // from the probe at -x.
  part.shape = cut(chamber, cylinder({40, 30, 30}, kZ, kX, 8, 30));
  part.direction = kZ;
  part.faces = {
      accessible("top", {{20, 20, 50}, kZ}, kPositive, kCavity),
      accessible("bottom", {{40, 30, 0}, -kZ}, kNegative, kCore),
      accessible("wall_x0", {{0, 30, 25}, -kX}, kPerpendicular, kCoreCavity),
      accessible("wall_x80", {{80, 30, 25}, kX}, kPerpendicular, kCoreCavity),
      accessible("wall_y0", {{40, 0, 25}, -kY}, kPerpendicular, kCoreCavity),
      accessible("wall_y60", {{40, 60, 25}, kY}, kPerpendicular, kCoreCavity),
      partial("chamber_floor", {{25, 20, 20}, kZ}, kPositive,
              kOuterBoundaryInaccessible),
      inaccessible("chamber_ceiling", {{20, 20, 40}, -kZ}, kNegative, 1),
      inaccessible("chamber_wall_x10", {{10, 30, 30}, kX}, kPerpendicular,
                   std::nullopt),
      inaccessible("chamber_wall_x70", {{70, 30, 30}, -kX}, kPerpendicular,
                   std::nullopt),
      inaccessible("chamber_wall_y10", {{40, 10, 30}, kY}, kPerpendicular,
                   std::nullopt),
      inaccessible("chamber_wall_y50", {{40, 50, 30}, -kY}, kPerpendicular,
                   std::nullopt),
      accessible("hole_wall", {{32, 30, 45}, kX}, kPerpendicular, kCavity),
  };
  return part;
}

// Fig. 2 S5: a step whose floor (z 20, x 0..60) is covered by an overhang
// (x 20..80, z 40..50) over x 20..60 only.
//  - floor: free for x < 20, blocked under the overhang -> partially
//    accessible; the free part includes the x = 0 edge and pieces of the
//    y edges -> partial_outer_boundary_accessible.
//  - overhang_underside (z 40, x 20..60): the floor below -> fully
//    inaccessible type 1.
//  - overhang_tip (x 20, z 40..50): free above, the floor below -> free
//    along +d only -> cavity.
//  - back_wall (x 60, z 20..40): overhang above, base below -> fully
//    inaccessible.
//  - left_wall (x 0, z 0..20): nothing above or below -> core_cavity.
LabelledPart overhang_step_partial() {
  const Profile p = {{0, 0},   {80, 0},  {80, 50}, {20, 50},
                     {20, 40}, {60, 40}, {60, 20}, {0, 20}};
  LabelledPart part;
  part.name = "overhang_step_partial";
  part.description =
      "step floor half under an overhang: partially accessible, "
      "partial_outer_boundary_accessible (Fig. 2 S5)";
  part.shape = prism_xz(p, 0, 40);
  part.direction = kZ;
  auto at = [&](size_t i) { return edge_probe(p, i, 20); };
  part.faces = {
      accessible("bottom", at(0), kNegative, kCore),
      accessible("right_wall", at(1), kPerpendicular, kCoreCavity),
      accessible("top", at(2), kPositive, kCavity),
      accessible("overhang_tip", at(3), kPerpendicular, kCavity),
      inaccessible("overhang_underside", at(4), kNegative, 1),
      inaccessible("back_wall", at(5), kPerpendicular, std::nullopt),
      partial("floor", at(6), kPositive, kPartialOuterBoundaryAccessible),
      accessible("left_wall", at(7), kPerpendicular, kCoreCavity),
      cap_y0({70, 0, 10}),
      cap_y40({70, 40, 10}),
  };
  return part;
}

}  // namespace demold::datasets::detail
