// Feature parts after the paper's remaining figures and case studies
// (Bassi, Reddy & Bedi 2010): Fig. 7's children of a depression (protrusion,
// blind and through child), Fig. 8's simple protrusion and the face groups
// §5.1 rejects, Fig. 11's through-from-one-side and split-core depressions,
// Fig. 12's convex loop across two parent faces, and the parts of case
// studies 1 (Ye et al.'s benchmark), 3 (the throttle knob) and 4 (Type-I,
// bounded and unbounded Type-II in one part). d = +z throughout; every
// expectation is the feature the paper reports for its counterpart.
#include <cmath>

#include "feature_builders.hpp"
#include "part_builders.hpp"

namespace demold::datasets::detail {
namespace {

const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

ExpectedFeature expect(const std::string& type, std::vector<Vec3> probes,
                       const Vec3& release) {
  ExpectedFeature f;
  f.type = type;
  f.probes = std::move(probes);
  f.release = release;
  return f;
}

/// A feature checked for its type and faces only (any release verdict).
ExpectedFeature expect_any(const std::string& type, std::vector<Vec3> probes) {
  ExpectedFeature f;
  f.type = type;
  f.probes = std::move(probes);
  f.has_release = false;
  f.tolerance_deg = -1;
  return f;
}

/// No feature of `type` may hold all these faces.
ExpectedFeature expect_absent(const std::string& type,
                              std::vector<Vec3> probes) {
  ExpectedFeature f = expect_any(type, std::move(probes));
  f.absent = true;
  return f;
}

ExpectedFeature child_of(ExpectedFeature f, const std::string& parent) {
  f.parent_type = parent;
  return f;
}

}  // namespace

// Fig. 7 FT1-FT4: an 80 x 50 x 50 box with a side pocket (x 50..80, y
// 15..35, z 20..40) from the x = 80 wall, the parent (FT1, released +x). In
// it: a boss r 4 on its back wall along +x (FT2, a protrusion child,
// released +x), a blind hole r 3, 8 deep, down from its floor (FT3, a blind
// child behind a convex rim, released +z) and a hole r 3 from its y = 15
// wall out through the y = 0 wall (FT4, a through child: released through
// the depression's own loop at y = 0, along -y).
FeaturePart fig7_children() {
  FeaturePart p;
  p.name = "feat_fig7_children";
  p.description =
      "side pocket with a boss, a blind and a through child: Fig. 7 FT1-FT4";
  TopoDS_Shape s =
      cut(box({0, 0, 0}, {80, 50, 50}), box({50, 15, 20}, {81, 35, 40}));
  s = fuse(s, cylinder({49, 25, 30}, kX, kZ, 4, 11));
  s = cut(s, cylinder({70, 25, 12}, kZ, kX, 3, 9));
  s = cut(s, cylinder({65, -1, 30}, kY, kZ, 3, 17));
  p.shape = s;
  p.direction = kZ;
  const std::string b2 = "bounded_type_ii";
  p.features = {
      expect(b2, {{60, 20, 20}, {70, 25, 40}}, kX),
      child_of(expect(b2, {{70, 26, 12}}, kZ), b2),
      child_of(expect(b2, {{65, 8, 27}}, -kY), b2),
      child_of(expect("simple_protrusion", {{55, 25, 26}, {60, 25, 31}}, kX),
               b2),
  };
  p.side_cores = 4;
  return p;
}

// Fig. 8: an L of a flange (80 x 40 x 10) and an upright block (x 0..50, up
// to z 40) with a lug r 5 standing 15 out of the block's x = 50 wall at z
// 25. The lug is a simple protrusion (its concave edges with the wall f3
// close into one loop; its underside is shadowed by the flange top f2),
// released along its axis +x; the flange top under it is shadowed only by
// the protrusion, an additional face. A truncated pyramid on the flange top
// under the lug is the rejected group f4, f5: its faces grow over convex
// edges and shadow the lug's underside, but are all positive, so no simple
// protrusion.
FeaturePart fig8_lug() {
  FeaturePart p;
  p.name = "feat_fig8_lug";
  p.description = "lug over a flange (simple protrusion), all-positive pyramid";
  TopoDS_Shape s =
      fuse(box({0, 0, 0}, {80, 40, 10}), box({0, 0, 5}, {50, 40, 40}));
  s = fuse(s, cylinder({48, 20, 25}, kX, kZ, 5, 17));
  s = fuse(s, frustum({53, 16, 9}, {63, 24, 14}, 2.5));
  p.shape = s;
  p.direction = kZ;
  // The pyramid's +x face runs from x 63 at z 9 to x 60.5 at z 14.
  const double slope_x = 63 - 2.5 * (12 - 9) / 5;
  p.features = {
      expect("simple_protrusion", {{58, 20, 20}, {65, 20, 27}}, kX),
      expect_any("additional", {{70, 30, 10}}),
      expect_absent("simple_protrusion", {{58, 20, 14}, {slope_x, 20, 12}}),
  };
  p.side_cores = 1;
  return p;
}

// Fig. 8, the loop rule: an 80 x 60 x 40 box with a channel (y 20..40, z
// 15..40) along x and a bridge (x 35..45, z 28..34) across it. The bridge's
// faces grow over convex edges and shadow the channel floor, but their
// concave edges with the two channel walls form two loops, not one: no
// simple protrusion.
FeaturePart fig8_bridge() {
  FeaturePart p;
  p.name = "feat_fig8_bridge";
  p.description = "bridge across a channel: two concave loops, no protrusion";
  p.shape =
      fuse(cut(box({0, 0, 0}, {80, 60, 40}), box({-1, 20, 15}, {81, 40, 41})),
           box({35, 19, 28}, {45, 41, 34}));
  p.direction = kZ;
  p.features = {
      expect_absent("simple_protrusion", {{40, 30, 34}, {40, 30, 28}}),
  };
  return p;
}

// Fig. 11 FT3: a 60 x 40 x 40 box with a tapered through hole along x, r 10
// at the x = 60 wall down to r 5 at x = 0. Along +x (out of the wide end)
// the whole cone is free; along -x every sample faces away: through, and
// accessible from one side only (§6.3 iii), released +x.
FeaturePart fig11_tapered_hole() {
  FeaturePart p;
  p.name = "feat_fig11_tapered_hole";
  p.description = "tapered through hole: through_depression_one_side, +x";
  const double slope = 5.0 / 60;
  p.shape = cut(box({0, 0, 0}, {60, 40, 40}),
                cone({-1, 20, 20}, kX, kZ, 5 - slope, 10 + slope, 62));
  p.direction = kZ;
  p.features = {expect("through_depression_one_side", {{30, 20, 12.5}}, kX)};
  p.side_cores = 1;
  return p;
}

// Fig. 11 FT4: an 80 x 40 x 50 box with a side pocket (x 50..80, y 10..30,
// z 15..30) from the x = 80 wall and a rib (x 62..66, y 11..29, up to z 24)
// on the pocket floor. Along the pocket's release +x the back wall and the
// floor behind the rib are hidden, and only by the rib, a protrusion in the
// undercut: condition v of §6.3, a split core (no straight release).
FeaturePart fig11_split_core() {
  FeaturePart p;
  p.name = "feat_fig11_split_core";
  p.description = "rib inside a side pocket: split_core_depression";
  p.shape =
      fuse(cut(box({0, 0, 0}, {80, 40, 50}), box({50, 10, 15}, {81, 30, 30})),
           box({62, 11, 14}, {66, 29, 24}));
  p.direction = kZ;
  ExpectedFeature split;
  split.type = "split_core_depression";
  split.probes = {{50, 20, 27}, {56, 20, 15}};
  split.has_release = false;  // no straight release
  p.features = {split, child_of(expect_any("simple_protrusion", {{64, 20, 24}}),
                                "split_core_depression")};
  return p;
}

// Fig. 12: an 80 x 40 x 50 box with a side pocket (x 50..80, y 10..30, z
// 15..35) and a hole r 4, 10 deep, drilled into the corner of its floor and
// back wall at 45 degrees, along (-1, 0, -1). The hole's rim, the convex
// loop that separates it from the parent, runs over two parent faces (the
// floor and the back wall). Parent released +x, the blind child along its
// axis (1, 0, 1) / sqrt 2.
FeaturePart fig12_corner_child() {
  FeaturePart p;
  p.name = "feat_fig12_corner_child";
  p.description = "oblique child hole in a pocket's corner: convex edge loop";
  const Vec3 a = normalized(Vec3{1, 0, 1});
  const Vec3 corner{50, 20, 15};
  const Vec3 base = corner - a * 10.0;
  p.shape =
      cut(cut(box({0, 0, 0}, {80, 40, 50}), box({50, 10, 15}, {81, 30, 35})),
          cylinder(base, a, kY, 4, 16));
  p.direction = kZ;
  const std::string b2 = "bounded_type_ii";
  p.features = {
      expect(b2, {{65, 20, 15}, {65, 20, 35}}, kX),
      child_of(expect(b2, {corner - a * 5.0 - kY * 4.0, base + kY * 2.0}, a),
               b2),
  };
  p.side_cores = 2;
  return p;
}

// Case study 1 (Fig. 13, after Ye et al.'s benchmark): a flange 140 x 100 x
// 20 under a block (x 10..130, y 10..90, up to z 50). Six lugs r 4 stand 8
// out of the block's walls at z 35, over the flange (two on x = 130, two on
// x = 10, one each on y = 10 and y = 90): six simple protrusions, each
// released along its axis. Five blind holes r 4, 12 deep, go into the walls
// between them: five depressions, each released out along its axis.
FeaturePart case1_ye_benchmark() {
  FeaturePart p;
  p.name = "feat_case1_ye_benchmark";
  p.description = "five side holes and six lugs: 5 depressions, 6 protrusions";
  TopoDS_Shape s =
      fuse(box({0, 0, 0}, {140, 100, 20}), box({10, 10, 15}, {130, 90, 50}));
  p.direction = kZ;
  struct Axis {
    Vec3 wall, out;  // a point on the wall at z 35, the outward normal
  };
  const Axis lugs[6] = {{{130, 30, 35}, kX}, {{130, 70, 35}, kX},
                        {{10, 30, 35}, -kX}, {{10, 70, 35}, -kX},
                        {{70, 10, 35}, -kY}, {{70, 90, 35}, kY}};
  for (const Axis& l : lugs) {
    s = fuse(s, cylinder(l.wall - l.out * 2.0, l.out, kZ, 4, 10));
    p.features.push_back(expect(
        "simple_protrusion",
        {l.wall + l.out * 4.0 - kZ * 4.0, l.wall + l.out * 8.0 + kZ * 1.0},
        l.out));
  }
  const Axis holes[5] = {{{130, 50, 35}, kX},
                         {{10, 50, 35}, -kX},
                         {{35, 10, 35}, -kY},
                         {{105, 10, 35}, -kY},
                         {{35, 90, 35}, kY}};
  for (const Axis& h : holes) {
    const Vec3 bottom = h.wall - h.out * 12.0;
    s = cut(s, cylinder(bottom, h.out, kZ, 4, 13));
    p.features.push_back(
        expect("blind_depression",
               {bottom + kZ * 1.0, bottom + h.out * 6.0 - kZ * 4.0}, h.out));
  }
  p.shape = s;
  p.type_counts = {{"simple_protrusion", 6}, {"blind_depression", 5}};
  p.side_cores = 11;
  return p;
}

// Case study 3 (Fig. 15, the throttle knob): a knob r 28, 30 high, with a
// through hole r 5 along d and a recess (x 12..28, y -6..6, z 10..20) from
// its side. The recess floor f runs on (x 15..20, y 6..14) into a slot open
// to the top: part of f is free along +z, the rest is under the recess
// ceiling, and f's outer boundary is partly free (partial outer boundary
// accessible). Split, f's inaccessible part joins the recess: one
// depression, released +x (f's free part, walled in at x 20, does not come
// free along +x: without the split there is no release).
FeaturePart case3_knob() {
  FeaturePart p;
  p.name = "feat_case3_knob";
  p.description = "knob with a recess whose floor must be split: +x";
  TopoDS_Shape s = cylinder({0, 0, 0}, kZ, -kX, 28, 30);
  s = cut(s, cylinder({0, 0, -1}, kZ, -kX, 5, 32));
  s = cut(s, box({12, -6, 10}, {30, 6, 20}));
  s = cut(s, box({15, 6, 10}, {20, 14, 31}));
  p.shape = s;
  p.direction = kZ;
  ExpectedFeature dep =
      expect("blind_depression", {{14, 0, 10}, {14, 0, 20}, {12, 0, 15}}, kX);
  dep.split_probes = {{14, 0, 10}};
  p.features = {dep};
  p.type_counts = {{"blind_depression", 1}};
  p.side_cores = 1;
  return p;
}

// Case study 4 (Fig. 16), in a 200 x 100 x 60 block:
//  FT1: a side pocket (x 110..145, y 75..100, z 20..40) from the y = 100
//       wall with a boss r 4 on its back wall (protrusion child), a hole r 3
//       from its x = 145 wall out through the x = 200 wall (through
//       depression) and an opening (x 135..142, y 80..90) from the top into
//       its ceiling, molded by the cavity: the pocket released +y (the
//       parent of the hole, a bounded Type-II through child released +x),
//       its protrusion child released +y, and a Type-I shut-off.
//  FT2: a side pocket (x 60..90, y 0..25, z 20..40) from the y = 0 wall with
//       a blind child hole r 3 down from its floor and an opening (x 80..88,
//       y 5..15) from the top: bounded Type-II parent (-y) and child (+z),
//       and a Type-I shut-off.
//  FT3: a blind hole r 6 into the x = 0 wall: a simple depression, -x.
//  FT4: a blind hole r 6 along y from the y = 100 wall, opened to the top by
//       a vertical hole r 4: released along its axis +y.
//  FT5: two slots (z 15..25) sharing floor and ceiling, from the x = 200
//       wall (y 70..80) and from the y = 0 wall (x 160..170): unbounded
//       Type-II, one side core along +x and one along -y.
FeaturePart case4_intersections() {
  FeaturePart p;
  p.name = "feat_case4_intersections";
  p.description = "case study 4: Type-I, bounded and unbounded Type-II";
  TopoDS_Shape s = box({0, 0, 0}, {200, 100, 60});
  // FT1
  s = cut(s, box({110, 75, 20}, {145, 101, 40}));
  s = fuse(s, cylinder({120, 74, 30}, kY, kZ, 4, 11));
  s = cut(s, box({135, 80, 39}, {142, 90, 61}));
  s = cut(s, cylinder({144, 90, 30}, kX, kZ, 3, 57));
  // FT2
  s = cut(s, box({60, -1, 20}, {90, 25, 40}));
  s = cut(s, cylinder({68, 12, 12}, kZ, kX, 3, 9));
  s = cut(s, box({80, 5, 39}, {88, 15, 61}));
  // FT3
  s = cut(s, cylinder({20, 50, 30}, -kX, kZ, 6, 21));
  // FT4
  s = cut(s, cylinder({40, 70, 35}, kY, kZ, 6, 31));
  s = cut(s, cylinder({40, 85, 35}, kZ, kX, 4, 26));
  // FT5
  s = cut(s, box({160, 70, 15}, {201, 80, 25}));
  s = cut(s, box({160, -1, 15}, {170, 80, 25}));
  p.shape = s;
  p.direction = kZ;
  const std::string b2 = "bounded_type_ii";
  ExpectedFeature ft5;
  ft5.type = "unbounded_type_ii";
  ft5.probes = {{185, 75, 15}, {165, 20, 25}};
  ft5.has_release = false;
  ft5.tolerance_deg = -1;
  ft5.loop_directions = {kX, -kY};
  p.features = {
      // FT1
      expect(b2, {{115, 85, 20}, {125, 75, 25}}, kY),
      child_of(expect(b2, {{170, 90, 27}}, kX), b2),
      child_of(expect("simple_protrusion", {{120, 80, 26}, {120, 85, 31}}, kY),
               b2),
      expect_any("type_i_intersection", {{138.5, 80, 50}}),
      // FT2
      expect(b2, {{75, 20, 20}, {70, 10, 40}}, -kY),
      child_of(expect(b2, {{68, 13, 12}}, kZ), b2),
      expect_any("type_i_intersection", {{84, 5, 50}}),
      // FT3
      expect("blind_depression", {{20, 50, 32}}, -kX),
      // FT4
      expect("blind_depression", {{40, 70, 37}, {40, 80, 29}}, kY),
      expect_any("type_i_intersection", {{40, 81, 50}}),
      // FT5
      ft5,
  };
  p.side_cores = 8;
  return p;
}

}  // namespace demold::datasets::detail
