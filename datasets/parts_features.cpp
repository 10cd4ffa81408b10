// Parts for mold feature recognition, after the paper's figures: blind and
// through side holes (Fig. 11 FT1, FT2), a boss with an undercut (simple
// protrusion, Fig. 8), an undercut slot opening into a top pocket (Type-I,
// Fig. 9–10), three oblique holes (case study 2, Fig. 14), a side pocket with
// a child hole (bounded Type-II, Fig. 7 FT1/FT3), two crossing slots
// (unbounded Type-II, Fig. 7 FT8) and an internal groove around a core pin
// (no straight release). d = +z throughout.
#include <cmath>
#include <stdexcept>

#include "feature_builders.hpp"
#include "feature_parts.hpp"
#include "part_builders.hpp"

namespace demold::datasets {
namespace {

using detail::box;
using detail::cut;
using detail::cylinder;
using detail::fuse;

const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

ExpectedFeature expect(const std::string& type, std::vector<Vec3> probes,
                       const Vec3& release, bool either_sign = false) {
  ExpectedFeature f;
  f.type = type;
  f.probes = std::move(probes);
  f.release = release;
  f.either_sign = either_sign;
  return f;
}

// A 60 x 40 x 40 box with a blind hole r 8, 20 deep, along -x from the
// x = 60 wall at (y 20, z 20): a blind depression released along +x.
FeaturePart blind_side_hole() {
  FeaturePart p;
  p.name = "feat_blind_side_hole";
  p.description = "blind side hole: blind_depression, release +x";
  p.shape =
      cut(box({0, 0, 0}, {60, 40, 40}), cylinder({40, 20, 20}, kX, kZ, 8, 30));
  p.direction = kZ;
  p.features = {expect("blind_depression", {{50, 20, 12}, {40, 20, 20}}, kX)};
  p.side_cores = 1;
  return p;
}

// The same box with a through hole along y: through, free from both sides.
FeaturePart through_side_hole() {
  FeaturePart p;
  p.name = "feat_through_side_hole";
  p.description = "through side hole: through_depression, release +-y";
  p.shape =
      cut(box({0, 0, 0}, {60, 40, 40}), cylinder({30, -10, 20}, kY, kX, 8, 60));
  p.direction = kZ;
  p.features = {expect("through_depression", {{30, 20, 12}}, kY, true)};
  p.side_cores = 1;
  return p;
}

// A cylinder r 8 lying along x on an 80 x 60 x 20 box, sunk 2 mm into it:
// its lower half overhangs the box top. A simple protrusion (its concave
// edges with the top close into one loop).
FeaturePart boss_undercut() {
  FeaturePart p;
  p.name = "feat_boss_undercut";
  p.description = "horizontal cylinder on a box: simple_protrusion";
  p.shape =
      fuse(box({0, 0, 0}, {80, 60, 20}), cylinder({20, 30, 26}, kX, kZ, 8, 40));
  p.direction = kZ;
  ExpectedFeature f;
  f.type = "simple_protrusion";
  f.probes = {{40, 30, 34}};
  f.has_release = false;  // any verdict on the release; type and faces only
  f.tolerance_deg = -1;
  p.features = {f};
  return p;
}

// A 60 x 40 x 40 box with a top pocket (x 15..35, y 10..30, 25 deep) and a
// slot (y 15..25, z 20..28) from the x = 60 wall into the pocket. The slot
// is an undercut released along +x; where it opens into the pocket (molded
// by the cavity) its side core must shut off: a Type-I intersection.
FeaturePart type_i_slot() {
  FeaturePart p;
  p.name = "feat_type_i_slot";
  p.description = "side slot opening into a top pocket: Type-I shut-off";
  p.shape =
      cut(cut(box({0, 0, 0}, {60, 40, 40}), box({15, 10, 15}, {35, 30, 41})),
          box({30, 15, 20}, {61, 25, 28}));
  p.direction = kZ;
  ExpectedFeature t;
  t.type = "type_i_intersection";
  t.has_release = false;
  t.tolerance_deg = -1;
  p.features = {expect("blind_depression", {{48, 20, 20}, {48, 20, 28}}, kX),
                t};
  p.side_cores = 1;
  return p;
}

// Case study 2 (Fig. 14): a 120 x 60 x 30 block with three blind holes r 5,
// 20 deep along their axes, drilled into the top at 35 degrees from d,
// leaning toward +x, +y and -x. Each is a depression released along its
// own axis.
FeaturePart oblique_holes() {
  FeaturePart p;
  p.name = "feat_oblique_holes";
  p.description = "three oblique blind holes: release along each axis";
  const double a = 35 * M_PI / 180;
  const Vec3 axes[3] = {{std::sin(a), 0, std::cos(a)},
                        {0, std::sin(a), std::cos(a)},
                        {-std::sin(a), 0, std::cos(a)}};
  const Vec3 entries[3] = {{25, 30, 30}, {60, 30, 30}, {95, 30, 30}};
  TopoDS_Shape s = box({0, 0, 0}, {120, 60, 30});
  p.direction = kZ;
  for (int i = 0; i < 3; ++i) {
    const Vec3 base = entries[i] - axes[i] * 20.0;
    const Vec3 seam = normalized(cross(axes[i], cross(kZ, axes[i])));
    s = cut(s, cylinder(base, axes[i], seam, 5, 30));
    // The hole's bottom disk: 20 along the axis below the entry.
    p.features.push_back(
        expect("blind_depression", {base + seam * 2.0}, axes[i]));
  }
  p.shape = s;
  p.side_cores = 3;
  return p;
}

// An 80 x 40 x 50 box with a side pocket (x 55..80, y 10..30, z 15..30)
// from the x = 80 wall, and a blind child hole r 4 down from the pocket
// floor at (67, 20), 10 deep. The pocket releases along +x; the child,
// hidden from +x, is bounded by its convex rim and releases along +z.
FeaturePart bounded_type_ii() {
  FeaturePart p;
  p.name = "feat_bounded_type_ii";
  p.description = "side pocket with a child hole: bounded Type-II";
  p.shape =
      cut(cut(box({0, 0, 0}, {80, 40, 50}), box({55, 10, 15}, {81, 30, 30})),
          cylinder({67, 20, 5}, kZ, kX, 4, 11));
  p.direction = kZ;
  p.features = {expect("bounded_type_ii", {{70, 25, 15}, {70, 20, 30}}, kX),
                expect("bounded_type_ii", {{67, 20, 5}}, kZ)};
  p.side_cores = 2;
  return p;
}

// A 60 x 60 x 40 box with an L of two blind slots (z 15..25) sharing one
// floor and one ceiling: slot A (y 40..50) from the x = 60 wall, slot B
// (x 20..30) from the y = 0 wall. No convex loop separates them: an
// unbounded Type-II, with a side core along +x and one along -y.
FeaturePart unbounded_type_ii() {
  FeaturePart p;
  p.name = "feat_unbounded_type_ii";
  p.description = "two crossing slots sharing floor and ceiling: unbounded";
  p.shape =
      cut(cut(box({0, 0, 0}, {60, 60, 40}), box({20, 40, 15}, {61, 50, 25})),
          box({20, -1, 15}, {30, 50, 25}));
  p.direction = kZ;
  ExpectedFeature f;
  f.type = "unbounded_type_ii";
  f.probes = {{45, 45, 15}, {25, 10, 25}};
  f.has_release = false;
  f.tolerance_deg = -1;
  f.loop_directions = {kX, -kY};
  p.features = {f};
  return p;
}

// A 60 x 60 x 40 box with a vertical blind hole r 8 from the top (molded by
// a core pin of the cavity) and an internal groove r 12, z 20..25, around
// it: no straight direction frees the groove.
FeaturePart internal_groove() {
  FeaturePart p;
  p.name = "feat_internal_groove";
  p.description = "internal groove around a core pin: no straight release";
  p.shape = cut(
      cut(box({0, 0, 0}, {60, 60, 40}), cylinder({30, 30, 10}, kZ, kX, 8, 31)),
      cylinder({30, 30, 20}, kZ, kX, 12, 5));
  p.direction = kZ;
  ExpectedFeature f;
  f.type = "blind_depression";
  f.probes = {{30, 42, 22.5}};
  f.has_release = false;
  p.features = {f};
  return p;
}

struct Entry {
  const char* name;
  FeaturePart (*build)();
};
constexpr Entry kParts[] = {
    {"feat_blind_side_hole", blind_side_hole},
    {"feat_through_side_hole", through_side_hole},
    {"feat_boss_undercut", boss_undercut},
    {"feat_type_i_slot", type_i_slot},
    {"feat_oblique_holes", oblique_holes},
    {"feat_bounded_type_ii", bounded_type_ii},
    {"feat_unbounded_type_ii", unbounded_type_ii},
    {"feat_internal_groove", internal_groove},
    // parts_features_paper.cpp
    {"feat_fig7_children", detail::fig7_children},
    {"feat_fig8_lug", detail::fig8_lug},
    {"feat_fig8_bridge", detail::fig8_bridge},
    {"feat_fig11_tapered_hole", detail::fig11_tapered_hole},
    {"feat_fig11_split_core", detail::fig11_split_core},
    {"feat_fig12_corner_child", detail::fig12_corner_child},
    {"feat_case1_ye_benchmark", detail::case1_ye_benchmark},
    {"feat_case3_knob", detail::case3_knob},
    {"feat_case4_intersections", detail::case4_intersections},
};

}  // namespace

std::vector<std::string> feature_part_names() {
  std::vector<std::string> out;
  for (const Entry& e : kParts) out.emplace_back(e.name);
  return out;
}

FeaturePart build_feature_part(const std::string& name) {
  for (const Entry& e : kParts)
    if (name == e.name) return e.build();
  throw std::invalid_argument("no feature part named " + name);
}

}  // namespace demold::datasets
