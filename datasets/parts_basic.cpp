// Parts without undercuts (plus the two oblique copies): every face is
// fully accessible, so these pin down orientation and the element rules.
//
// Throughout, d = +z unless a builder says otherwise, and "free along +d"
// for a point means the ray from it along +d never enters the material.

#include <gp_Ax1.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>

#include "part_builders.hpp"

namespace demold::datasets::detail {

namespace {
const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};
}  // namespace

// A 60 x 40 x 30 box. Fig. 2 S1: the top moves up without meeting anything.
// Top: positive, free along +d -> cavity. Bottom: negative, free along -d
// -> core. The four walls are perpendicular; offset outward, nothing lies
// above or below them, so they are free along both +d and -d -> core_cavity.
LabelledPart plain_box() {
  LabelledPart part;
  part.name = "plain_box";
  part.description =
      "60x40x30 box: top cavity, bottom core, walls core_cavity (Fig. 2 S1)";
  part.shape = box({0, 0, 0}, {60, 40, 30});
  part.direction = kZ;
  part.faces = {
      accessible("top", {{30, 20, 30}, kZ}, kPositive, kCavity),
      accessible("bottom", {{30, 20, 0}, -kZ}, kNegative, kCore),
      accessible("wall_x0", {{0, 20, 15}, -kX}, kPerpendicular, kCoreCavity),
      accessible("wall_x60", {{60, 20, 15}, kX}, kPerpendicular, kCoreCavity),
      accessible("wall_y0", {{30, 0, 15}, -kY}, kPerpendicular, kCoreCavity),
      accessible("wall_y40", {{30, 40, 15}, kY}, kPerpendicular, kCoreCavity),
  };
  return part;
}

// A convex prism (profile in XZ, 40 deep in y) with chamfers, a drafted
// wall and an almost vertical wall. A ray leaving a convex solid through a
// face never re-enters it, so every positive face is cavity and every
// negative face core.
//  - right wall: leans in by 2 mm over 40 mm, tilt 2.86 deg > 0.5 deg, so
//    positive (a drafted wall) -> cavity.
//  - left wall: leans by 0.2 mm over 50 mm, facing 0.23 deg downward:
//    inside the 0.5 deg band, so perpendicular. It is free along -d for
//    sure (the wall recedes below every point). Along +d the wall comes back
//    by up to 0.2 mm over its height, so whether an outward offset point is
//    free depends on the offset (the paper's 0.5 mm: free; 0.1 mm: not):
//    element (core vs core_cavity) is left unchecked.
//  - the y caps are perpendicular and free both ways -> core_cavity.
LabelledPart chamfered_drafted_block() {
  const Profile p = {{10, 0},  {70, 0}, {80, 10}, {78, 50},
                     {68, 60}, {0, 60}, {0.2, 10}};
  LabelledPart part;
  part.name = "chamfered_drafted_block";
  part.description =
      "convex block: 45 deg chamfers, 2.9 deg drafted wall, 0.23 deg "
      "near-vertical wall";
  part.shape = prism_xz(p, 0, 40);
  part.direction = kZ;
  auto at = [&](size_t i) { return edge_probe(p, i, 20); };
  ExpectedFace left =
      accessible("left_wall_near_vertical", at(5), kPerpendicular, kCoreCavity);
  left.element.clear();
  part.faces = {
      accessible("bottom", at(0), kNegative, kCore),
      accessible("lower_right_chamfer", at(1), kNegative, kCore),
      accessible("right_wall_drafted", at(2), kPositive, kCavity),
      accessible("upper_right_chamfer", at(3), kPositive, kCavity),
      accessible("top", at(4), kPositive, kCavity),
      left,
      accessible("lower_left_chamfer", at(6), kNegative, kCore),
      accessible("cap_y0", {{40, 0, 30}, -kY}, kPerpendicular, kCoreCavity),
      accessible("cap_y40", {{40, 40, 30}, kY}, kPerpendicular, kCoreCavity),
  };
  return part;
}

// An 80 x 60 x 40 box with a 40 x 30 pocket, 15 deep, cut into the top.
// The pocket floor is positive and nothing is above it -> cavity. The four
// pocket walls are perpendicular; offset into the pocket they are free
// along +d (open top) but blocked along -d by the floor: free along +d only
// -> cavity. The top (with its rectangular hole) is free -> cavity; the
// bottom -> core; the outer walls -> core_cavity.
LabelledPart box_top_pocket() {
  LabelledPart part;
  part.name = "box_top_pocket";
  part.description =
      "80x60x40 box with a 40x30x15 top pocket: floor and walls cavity";
  part.shape =
      cut(box({0, 0, 0}, {80, 60, 40}), box({20, 15, 25}, {60, 45, 50}));
  part.direction = kZ;
  part.faces = {
      accessible("top", {{10, 10, 40}, kZ}, kPositive, kCavity),
      accessible("bottom", {{40, 30, 0}, -kZ}, kNegative, kCore),
      accessible("wall_x0", {{0, 30, 20}, -kX}, kPerpendicular, kCoreCavity),
      accessible("wall_x80", {{80, 30, 20}, kX}, kPerpendicular, kCoreCavity),
      accessible("wall_y0", {{40, 0, 20}, -kY}, kPerpendicular, kCoreCavity),
      accessible("wall_y60", {{40, 60, 20}, kY}, kPerpendicular, kCoreCavity),
      accessible("pocket_floor", {{40, 30, 25}, kZ}, kPositive, kCavity),
      accessible("pocket_wall_x20", {{20, 30, 32.5}, kX}, kPerpendicular,
                 kCavity),
      accessible("pocket_wall_x60", {{60, 30, 32.5}, -kX}, kPerpendicular,
                 kCavity),
      accessible("pocket_wall_y15", {{40, 15, 32.5}, kY}, kPerpendicular,
                 kCavity),
      accessible("pocket_wall_y45", {{40, 45, 32.5}, -kY}, kPerpendicular,
                 kCavity),
  };
  return part;
}

// An 80 x 60 x 30 box with a cylindrical boss (r 12, up to z = 55) fused on
// its top. The boss wall is perpendicular: offset outward it is free along
// +d, but along -d it runs into the box top -> free along +d only -> cavity
// (not core_cavity). The boss top and the box top (which has the boss
// footprint as a hole; nothing overhangs it) are positive and free ->
// cavity. Bottom -> core; outer walls -> core_cavity.
LabelledPart box_top_boss() {
  LabelledPart part;
  part.name = "box_top_boss";
  part.description =
      "80x60x30 box with a r12 cylindrical boss on top: boss wall cavity";
  // The boss starts inside the box so that the fuse meets no coplanar
  // touching faces; its seam faces +x, away from the probe at -x.
  part.shape = fuse(box({0, 0, 0}, {80, 60, 30}),
                    cylinder({40, 30, 20}, kZ, kX, 12, 35));
  part.direction = kZ;
  part.faces = {
      accessible("top", {{10, 10, 30}, kZ}, kPositive, kCavity),
      accessible("bottom", {{40, 30, 0}, -kZ}, kNegative, kCore),
      accessible("wall_x0", {{0, 30, 15}, -kX}, kPerpendicular, kCoreCavity),
      accessible("wall_x80", {{80, 30, 15}, kX}, kPerpendicular, kCoreCavity),
      accessible("wall_y0", {{40, 0, 15}, -kY}, kPerpendicular, kCoreCavity),
      accessible("wall_y60", {{40, 60, 15}, kY}, kPerpendicular, kCoreCavity),
      accessible("boss_top", {{40, 30, 55}, kZ}, kPositive, kCavity),
      accessible("boss_wall", {{28, 30, 42.5}, -kX}, kPerpendicular, kCavity),
  };
  return part;
}

// A free rod: a cylinder r 15, 80 long, axis along x (perpendicular to d).
// Its lateral face is dual: the upper half (n.d > 0) moves up freely, the
// lower half moves down freely, so the face is fully accessible and splits
// between cavity and core -> core_cavity. The end caps are perpendicular
// and free both ways -> core_cavity.
LabelledPart free_rod() {
  LabelledPart part;
  part.name = "free_rod";
  part.description =
      "cylinder r15 x 80 lying along x: dual lateral face core_cavity";
  // Seam at the bottom (-z), away from the probe at the top.
  part.shape = cylinder({0, 0, 0}, kX, -kZ, 15, 80);
  part.direction = kZ;
  part.faces = {
      dual("lateral", {{40, 0, 15}, kZ}, kFullyAccessible, kCoreCavity,
           {{kPositive, kFullyAccessible}, {kNegative, kFullyAccessible}},
           /*type=*/0, /*boundary=*/""),
      accessible("cap_x0", {{0, 5, 5}, -kX}, kPerpendicular, kCoreCavity),
      accessible("cap_x80", {{80, 5, 5}, kX}, kPerpendicular, kCoreCavity),
  };
  return part;
}

// box_top_pocket turned by 35 deg about the axis (1, 2, 0.5) through
// (10, -5, 3), with d turned the same way: a rigid motion of both part and
// direction changes no class, and nothing is axis-aligned any more.
LabelledPart box_top_pocket_oblique() {
  gp_Trsf trsf;
  trsf.SetRotation(gp_Ax1(gp_Pnt(10, -5, 3), gp_Dir(1, 2, 0.5)),
                   35.0 * M_PI / 180.0);
  return transformed(box_top_pocket(), trsf, "box_top_pocket_oblique",
                     "box_top_pocket rotated 35 deg about (1,2,0.5), d "
                     "rotated with it");
}

// t_slot turned by 50 deg about (-1, 1, 0.3) through the origin, with d
// turned the same way (see box_top_pocket_oblique).
LabelledPart t_slot_oblique() {
  gp_Trsf trsf;
  trsf.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(-1, 1, 0.3)),
                   50.0 * M_PI / 180.0);
  return transformed(t_slot(), trsf, "t_slot_oblique",
                     "t_slot rotated 50 deg about (-1,1,0.3), d rotated with "
                     "it");
}

}  // namespace demold::datasets::detail
