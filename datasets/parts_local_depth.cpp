// Parts whose features are shallower than any share of the part's diagonal
// (docs/design/local-offsets.md): a perpendicular face next to them must be
// probed from closer than their depth, at any part size. Each comes at two
// sizes, the feature the same and only the part around it larger.
#include <cmath>
#include <string>

#include "part_builders.hpp"

namespace demold::datasets::detail {

namespace {

const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

std::string mm_name(double v) {
  // 0.01 -> "0p01", 0.3 -> "0p3".
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  for (char& c : s)
    if (c == '.') c = 'p';
  return s;
}

// The plate of the pocket parts: width x 2/3 width x 3 mm, its top at z = 3.
constexpr double kPlateT = 3.0;

void plate_faces(LabelledPart& part, double w) {
  const double dy = 2.0 * w / 3.0;
  part.faces.push_back(
      accessible("plate_x0", {{0, 0.5 * dy, 1.5}, -kX}, kNegative, kCore));
  part.faces.push_back(
      accessible("plate_xw", {{w, 0.5 * dy, 1.5}, kX}, kPositive, kCavity));
  part.faces.push_back(accessible("plate_y0", {{0.5 * w, 0, 1.5}, -kY},
                                  kPerpendicular, kCoreCavity));
  part.faces.push_back(accessible("plate_yd", {{0.5 * w, dy, 1.5}, kY},
                                  kPerpendicular, kCoreCavity));
  part.faces.push_back(accessible("plate_bottom", {{0.5 * w, 0.5 * dy, 0}, -kZ},
                                  kPerpendicular, kCoreCavity));
  // Nothing stands over the top: free both ways along x.
  part.faces.push_back(accessible("plate_top",
                                  {{0.1 * w, 0.1 * dy, kPlateT}, kZ},
                                  kPerpendicular, kCoreCavity));
}

}  // namespace

// A plate `w` wide (x) and 2/3 w deep (y), 3 mm thick, with a closed
// stadium pocket `depth` deep in its top: 12 mm long along x, 4 wide, ends
// rounded (radius 2), centred on the plate. d = +x lies in the floor's
// plane. The floor and the straight side walls (normals +z, +-y) are
// perpendicular; a point of either, moved off it by less than the depth
// and then along +x or -x, runs into an end wall: fully inaccessible. The
// end walls face each other across the pocket (the one at +x faces -x:
// negative; the other positive): moved along their direction they run into
// the other end, fully inaccessible. The plate's own faces are free: the
// walls x = 0 and x = w face -d and +d, the rest are perpendicular with
// nothing beyond them. Probes on the pocket's walls lie half the depth
// from the floor and the top: the probe margin is a quarter of the depth.
LabelledPart shallow_pocket(double w, double depth) {
  const double dy = 2.0 * w / 3.0;
  const double cx = 0.5 * w, cy = 0.5 * dy;
  const double half = 4.0, r = 2.0;  // straight part +-4, ends radius 2
  const double z0 = kPlateT - depth;
  LabelledPart part;
  part.name = "shallow_pocket_" + mm_name(depth) + "_plate" + mm_name(w);
  part.description = "plate " + mm_name(w) + " mm wide with a " +
                     mm_name(depth) +
                     " mm deep stadium pocket, d in the floor's plane";
  // The tool rises 1 mm above the plate; the end cylinders' seams point
  // into the box (their halves there are fused away).
  const double top = kPlateT + 1;
  TopoDS_Shape tool = box({cx - half, cy - r, z0}, {cx + half, cy + r, top});
  tool = fuse(tool, cylinder({cx + half, cy, z0}, kZ, -kX, r, top - z0));
  tool = fuse(tool, cylinder({cx - half, cy, z0}, kZ, kX, r, top - z0));
  part.shape = cut(box({0, 0, 0}, {w, dy, kPlateT}), tool);
  part.direction = kX;
  part.probe_margin = 0.25 * depth;
  plate_faces(part, w);
  const double zm = kPlateT - 0.5 * depth;
  part.faces.push_back(inaccessible("pocket_floor", {{cx, cy, z0}, kZ},
                                    kPerpendicular, std::nullopt));
  part.faces.push_back(inaccessible("pocket_side_ylo", {{cx, cy - r, zm}, kY},
                                    kPerpendicular, std::nullopt));
  part.faces.push_back(inaccessible("pocket_side_yhi", {{cx, cy + r, zm}, -kY},
                                    kPerpendicular, std::nullopt));
  part.faces.push_back(inaccessible("pocket_end_xhi",
                                    {{cx + half + r, cy, zm}, -kX}, kNegative,
                                    std::nullopt));
  part.faces.push_back(inaccessible("pocket_end_xlo",
                                    {{cx - half - r, cy, zm}, kX}, kPositive,
                                    std::nullopt));
  return part;
}

// A shaft along z = d: a body (radius 6, `body` mm long), a neck (radius 3,
// 4 long) and a collar (radius 5, 2 long) cut by two flats 3.05 mm from the
// axis, 0.05 mm outside the neck. The neck is perpendicular: off it by less
// than 0.05 mm, a point moved along +z meets the collar's underside (also
// under the flats) and along -z the body's shoulder: fully inaccessible.
// The underside (negative) faces the shoulder: fully inaccessible. The
// shoulder (positive) is free outside the collar's outline and under the
// flats' side, shadowed under the collar: partially accessible, its outer
// circle free. The collar's walls and flats are perpendicular, free along
// +z only (the shoulder lies under them): cavity. Collar top: cavity; body
// bottom: core; body wall: free both ways, core_cavity.
LabelledPart neck_under_collar(double body) {
  const double z1 = body, z2 = body + 4, z3 = body + 6;
  const double flat = 3.05;
  LabelledPart part;
  part.name = "neck_under_collar_" + mm_name(body);
  part.description = "shaft " + mm_name(body) +
                     " mm long, a neck under a collar cut by flats 0.05 mm "
                     "outside the neck, d along the axis";
  // Seams point to -y, away from every probe.
  TopoDS_Shape shape = cylinder({0, 0, 0}, kZ, -kY, 6, z1);
  shape = fuse(shape, cylinder({0, 0, z1 - 1}, kZ, -kY, 3, 6));
  shape = fuse(shape, cylinder({0, 0, z2}, kZ, -kY, 5, 2));
  shape = cut(shape, box({flat, -10, z2 - 1}, {10, 10, z3 + 1}));
  shape = cut(shape, box({-10, -10, z2 - 1}, {-flat, 10, z3 + 1}));
  part.shape = shape;
  part.direction = kZ;
  part.probe_margin = 0.2;
  part.faces = {
      accessible("body_bottom", {{0, 0, 0}, -kZ}, kNegative, kCore),
      accessible("body_wall", {{0, 6, 0.5 * z1}, kY}, kPerpendicular,
                 kCoreCavity),
      partial("shoulder", {{0, 5.5, z1}, kZ}, kPositive,
              std::string(kPartialOuterBoundaryAccessible)),
      inaccessible("neck", {{0, 3, z1 + 2}, kY}, kPerpendicular, std::nullopt),
      inaccessible("collar_underside", {{0, 4, z2}, -kZ}, kNegative,
                   std::nullopt),
      accessible("collar_wall_yhi", {{0, 5, z2 + 1}, kY}, kPerpendicular,
                 kCavity),
      accessible("collar_wall_ylo", {{0, -5, z2 + 1}, -kY}, kPerpendicular,
                 kCavity),
      accessible("flat_xhi", {{flat, 0, z2 + 1}, kX}, kPerpendicular, kCavity),
      accessible("flat_xlo", {{-flat, 0, z2 + 1}, -kX}, kPerpendicular,
                 kCavity),
      accessible("collar_top", {{0, 0, z3}, kZ}, kPositive, kCavity),
  };
  return part;
}

// A plate `w` wide with a round pocket (radius 4) whose wall is 0.3 mm deep
// and whose floor is a cone of half-angle 84 degrees dipping to its apex
// 0.42 mm lower at the centre; d = +x in the plate's plane. The floor is
// dual (its normal leans 6 degrees toward the axis); its strips across the
// axis where n.d ~ 0 are perpendicular. Off the floor by less than the
// wall's 0.3 mm, a point moved along x crosses the pocket and meets the far
// side of the floor or the wall: the whole floor is fully inaccessible,
// and so is the wall (dual, facing itself across the pocket).
LabelledPart flat_cone_pocket(double w) {
  const double dy = 2.0 * w / 3.0;
  const double cx = 0.5 * w, cy = 0.5 * dy, r = 4.0, wall = 0.3;
  const double slope = std::tan(6.0 * M_PI / 180.0);
  const double apex = kPlateT - wall - r * slope;
  LabelledPart part;
  part.name = "flat_cone_pocket_plate" + mm_name(w);
  part.description = "plate " + mm_name(w) +
                     " mm wide with a 0.3 mm round pocket, its floor a cone "
                     "of 84 degrees, d in the plate's plane";
  TopoDS_Shape tool = cylinder({cx, cy, kPlateT - wall}, kZ, kY, r, wall + 1);
  tool = fuse(tool, cone({cx, cy, apex}, kZ, kY, 0, r, r * slope));
  part.shape = cut(box({0, 0, 0}, {w, dy, kPlateT}), tool);
  part.direction = kX;
  part.probe_margin = 0.05;
  plate_faces(part, w);
  const double rp = 2.0;  // floor probe radius
  part.faces.push_back(
      dual("cone_floor",
           {{cx - rp, cy, apex + rp * slope}, normalized(Vec3{slope, 0, 1})},
           kFullyInaccessible, kSideCore,
           {{kPositive, kFullyInaccessible}, {kNegative, kFullyInaccessible}},
           std::nullopt, std::nullopt));
  part.faces.push_back(
      dual("pocket_wall", {{cx - r, cy, kPlateT - 0.5 * wall}, kX},
           kFullyInaccessible, kSideCore,
           {{kPositive, kFullyInaccessible}, {kNegative, kFullyInaccessible}},
           std::nullopt, std::nullopt));
  return part;
}

// A block `length` mm long (along y) whose side wall (x = 0, z 8..17) lies
// between an overhang 3 mm deep above it and, below it, a face continuing
// it that leans out by 0.12 degree (within the perpendicular band) down to
// a foot as deep as the overhang; d = +z. The leaning face rises
// e = 5 tan(0.12 deg) = 0.0105 mm above the wall's plane at its far edge:
// a point moved off the wall by less than that meets the overhang along
// +z and the leaning face along -z: the wall is fully inaccessible. So is
// the leaning face (the overhang above, the foot below), the overhang's
// underside (over the foot and the leaning face) and the foot's top (under
// the overhang). The block's other sides are free: the right side, the
// overhang's and the foot's outer sides and the caps both ways
// (core_cavity), the top (cavity) and the bottom (core).
LabelledPart wall_over_leaning_face(double length) {
  const double e = 5 * std::tan(0.12 * M_PI / 180.0);
  const Profile profile = {{10, 0}, {10, 20}, {-3, 20}, {-3, 17}, {0, 17},
                           {0, 8},  {-e, 3},  {-3, 3},  {-3, 0}};
  LabelledPart part;
  part.name = "wall_over_leaning_face_" + mm_name(length);
  part.description = "block " + mm_name(length) +
                     " mm long, a wall between an overhang and a face "
                     "leaning out 0.12 degree below it, d = +z";
  part.shape = prism_xz(profile, 0, length);
  part.direction = kZ;
  part.probe_margin = 0.25 * e;
  const double y = 0.5 * length;
  part.faces = {
      accessible("right_side", edge_probe(profile, 0, y), kPerpendicular,
                 kCoreCavity),
      accessible("top", edge_probe(profile, 1, y), kPositive, kCavity),
      accessible("overhang_side", edge_probe(profile, 2, y), kPerpendicular,
                 kCoreCavity),
      inaccessible("overhang_underside", edge_probe(profile, 3, y), kNegative,
                   std::nullopt),
      inaccessible("wall", edge_probe(profile, 4, y), kPerpendicular,
                   std::nullopt),
      inaccessible("leaning_face", edge_probe(profile, 5, y), kPerpendicular,
                   std::nullopt),
      inaccessible("foot_top", edge_probe(profile, 6, y), kPositive,
                   std::nullopt),
      accessible("foot_side", edge_probe(profile, 7, y), kPerpendicular,
                 kCoreCavity),
      accessible("bottom", edge_probe(profile, 8, y), kNegative, kCore),
      accessible("cap_y0", {{5, 0, 10}, -kY}, kPerpendicular, kCoreCavity),
      accessible("cap_yl", {{5, length, 10}, kY}, kPerpendicular, kCoreCavity),
  };
  return part;
}

LabelledPart shallow_pocket_0p01_plate30() { return shallow_pocket(30, 0.01); }
LabelledPart shallow_pocket_0p05_plate30() { return shallow_pocket(30, 0.05); }
LabelledPart shallow_pocket_0p3_plate30() { return shallow_pocket(30, 0.3); }
LabelledPart shallow_pocket_0p01_plate300() {
  return shallow_pocket(300, 0.01);
}
LabelledPart shallow_pocket_0p05_plate300() {
  return shallow_pocket(300, 0.05);
}
LabelledPart shallow_pocket_0p3_plate300() { return shallow_pocket(300, 0.3); }
LabelledPart neck_under_collar_10() { return neck_under_collar(10); }
LabelledPart neck_under_collar_280() { return neck_under_collar(280); }
LabelledPart flat_cone_pocket_plate30() { return flat_cone_pocket(30); }
LabelledPart flat_cone_pocket_plate300() { return flat_cone_pocket(300); }
LabelledPart wall_over_leaning_face_20() { return wall_over_leaning_face(20); }
LabelledPart wall_over_leaning_face_300() {
  return wall_over_leaning_face(300);
}

}  // namespace demold::datasets::detail
