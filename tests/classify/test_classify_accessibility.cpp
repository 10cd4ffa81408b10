// classify_accessibility on procedural extruded profiles whose classes can
// be checked by hand (see the profile sketches next to each test).
#include <gtest/gtest.h>

#include "demold/accessibility.hpp"
#include "demold/rays.hpp"
#include "synthetic_part.hpp"

namespace demold {
namespace {

using testing::extruded_part;
using testing::Point2;

AccessResult classify(const PartData& part, const Vec3& d,
                      const AccessParams& params = {}) {
  RayScene scene(part.mesh);
  return classify_accessibility(part, scene, d, params);
}

const FaceAccess& face(const AccessResult& r, FaceId id) {
  return r.faces.at(static_cast<size_t>(id - 1));
}

// A "C" profile open towards +x, extruded along y:
//
//   z=10  8 ________
//        |   7|          face 1: x=0 left side     face 5: notch back wall
//   z=7  |    |___6___   face 2: bottom            face 6: notch ceiling
//        |   5         | face 3: lower arm's end   face 7: upper arm's end
//   z=3  |    |___4____| face 4: notch floor       face 8: top
//   z=0  |_______2_____|3   faces 9, 10: the caps at y=0, y=20
//        x=0  x=3     x=10
std::vector<Point2> c_profile(double upper_arm_end = 10) {
  return {{0, 0},
          {10, 0},
          {10, 3},
          {3, 3},
          {3, 7},
          {upper_arm_end, 7},
          {upper_arm_end, 10},
          {0, 10}};
}

TEST(ClassifyAccessibility, SideSlotAlongPlusZ) {
  const PartData part = extruded_part(c_profile(), 20);
  ASSERT_EQ(part.faces.size(), 10u);
  const AccessResult r = classify(part, {0, 0, 1});
  ASSERT_EQ(r.faces.size(), 10u);

  for (FaceId id : {1, 3, 5, 7, 9, 10})
    EXPECT_EQ(face(r, id).orientation, Orientation::kPerpendicular) << id;
  EXPECT_EQ(face(r, 2).orientation, Orientation::kNegative);
  EXPECT_EQ(face(r, 4).orientation, Orientation::kPositive);
  EXPECT_EQ(face(r, 6).orientation, Orientation::kNegative);
  EXPECT_EQ(face(r, 8).orientation, Orientation::kPositive);

  // Outside faces demold with the core or cavity.
  for (FaceId id : {1, 2, 3, 7, 8, 9, 10}) {
    EXPECT_EQ(face(r, id).access, Access::kFullyAccessible) << id;
    EXPECT_DOUBLE_EQ(face(r, id).accessible_fraction, 1.0) << id;
  }
  EXPECT_EQ(face(r, 2).element, Element::kCore);
  EXPECT_EQ(face(r, 8).element, Element::kCavity);
  for (FaceId id : {1, 3, 7, 9, 10})
    EXPECT_EQ(face(r, id).element, Element::kCoreCavity) << id;

  // The slot's faces need a side core; each is cut off by one arm: type 1.
  for (FaceId id : {4, 5, 6}) {
    EXPECT_EQ(face(r, id).access, Access::kFullyInaccessible) << id;
    EXPECT_EQ(face(r, id).inaccessible_type, 1) << id;
    EXPECT_EQ(face(r, id).element, Element::kSideCore) << id;
    EXPECT_DOUBLE_EQ(face(r, id).accessible_fraction, 0.0) << id;
  }
  EXPECT_EQ(face(r, 4).occluders, std::vector<FaceId>{6});
  EXPECT_EQ(face(r, 6).occluders, std::vector<FaceId>{4});
  EXPECT_EQ(face(r, 5).occluders, (std::vector<FaceId>{4, 6}));
}

TEST(ClassifyAccessibility, FlippingDirectionSwapsCoreAndCavity) {
  const PartData part = extruded_part(c_profile(6), 20);
  const AccessResult up = classify(part, {0, 0, 1});
  const AccessResult down = classify(part, {0, 0, -1});
  for (size_t i = 0; i < up.faces.size(); ++i) {
    const FaceAccess &a = up.faces[i], &b = down.faces[i];
    EXPECT_EQ(a.access, b.access) << a.id;
    EXPECT_NEAR(a.accessible_fraction, b.accessible_fraction, 1e-9) << a.id;
    const Element swapped = a.element == Element::kCavity ? Element::kCore
                            : a.element == Element::kCore ? Element::kCavity
                                                          : a.element;
    EXPECT_EQ(b.element, swapped) << a.id;
    const Orientation flipped =
        a.orientation == Orientation::kPositive   ? Orientation::kNegative
        : a.orientation == Orientation::kNegative ? Orientation::kPositive
                                                  : a.orientation;
    EXPECT_EQ(b.orientation, flipped) << a.id;
  }
}

TEST(ClassifyAccessibility, ShortUpperArmLeavesTheFloorPartlyFree) {
  // Upper arm ends at x=6: the floor (x 3..10) is shadowed over 3 of 7 mm.
  const PartData part = extruded_part(c_profile(6), 20);
  const AccessResult r = classify(part, {0, 0, 1});
  const FaceAccess& floor = face(r, 4);
  EXPECT_EQ(floor.access, Access::kPartiallyAccessible);
  EXPECT_NEAR(floor.accessible_fraction, 4.0 / 7.0, 0.05);
  EXPECT_EQ(floor.boundary, Boundary::kPartialOuterBoundaryAccessible);
  EXPECT_EQ(floor.element, Element::kSideCore);
  EXPECT_EQ(face(r, 6).access, Access::kFullyInaccessible);
  EXPECT_EQ(face(r, 6).inaccessible_type, 1);
  // The upper arm's end wall (x=6) looks down onto the floor but is free
  // upwards: the cavity forms it.
  EXPECT_EQ(face(r, 7).access, Access::kFullyAccessible);
  EXPECT_EQ(face(r, 7).element, Element::kCavity);
  // The lower arm's end wall is free both ways.
  EXPECT_EQ(face(r, 3).element, Element::kCoreCavity);
}

// Witnesses (DoubtfulSample::witness) for hybrid's exact lines: only of
// partial faces, plain interior samples as the rays decided them, at most
// witnesses_per_side a side, and some of each side the face has.
TEST(ClassifyAccessibility, WitnessesArePlainSamplesOfBothSidesOfPartialFaces) {
  const PartData part = extruded_part(c_profile(6), 20);
  for (int keep : {1, 6}) {
    SCOPED_TRACE("witnesses_per_side " + std::to_string(keep));
    AccessParams params;
    params.witnesses_per_side = keep;
    const AccessResult r = classify(part, {0, 0, 1}, params);
    std::vector<int> free(r.faces.size(), 0), blocked(free);
    for (const DoubtfulSample& s : r.doubtful_samples) {
      if (!s.witness) continue;
      const FaceAccess& f = face(r, s.face);
      EXPECT_EQ(f.access, Access::kPartiallyAccessible) << "face " << s.face;
      EXPECT_FALSE(s.doubt);
      EXPECT_FALSE(s.held);
      EXPECT_TRUE(s.exact_point);
      ++(s.free ? free : blocked)[static_cast<size_t>(s.face - 1)];
    }
    for (const FaceAccess& f : r.faces) {
      const size_t i = static_cast<size_t>(f.id - 1);
      EXPECT_LE(free[i], keep);
      EXPECT_LE(blocked[i], keep);
    }
    // The floor (face 4) is 4/7 free: witnesses of both sides, as many as
    // asked (it has far more samples of each).
    EXPECT_EQ(free[3], keep);
    EXPECT_EQ(blocked[3], keep);
  }
}

// A floor under a lip that stops 0.01 mm short of the floor's far edge,
// where the part steps down:
//
//   z=9  ________
//   z=8  |   ____| lip, x 2..7.99        face 6: floor, z=1, x 2..8
//        |  |                            face 8: lip's underside
//   z=1  |  |_floor_                     the free strip x 7.99..8 is
//   z=.5 |          |____                narrower than the interior samples'
//   z=0  |_______________|               spacing; the wire samples by x=8
//        x=0 2     8    10               lie in it (inset 2.4e-3 mm)
//
// The interior overrides the free wire samples (wire_only): they are
// doubtful and overridden, for hybrid's lines to re-decide (an exact line
// from there is free: the strip is real, and hybrid sends the floor).
TEST(ClassifyAccessibility, WireSamplesTheInteriorOverridesAreDoubtful) {
  const PartData part = extruded_part({{0, 0},
                                       {10, 0},
                                       {10, 0.5},
                                       {8, 0.5},
                                       {8, 1},
                                       {2, 1},
                                       {2, 8},
                                       {7.99, 8},
                                       {7.99, 9},
                                       {0, 9}},
                                      20);
  const AccessResult r = classify(part, {0, 0, 1});
  constexpr FaceId kFloorUnderLip = 6;
  const FaceAccess& floor = face(r, kFloorUnderLip);
  EXPECT_EQ(floor.access, Access::kFullyInaccessible);
  EXPECT_TRUE(has_reason(floor, Reason::kWireOnly));
  EXPECT_FALSE(has_reason(floor, Reason::kWireStrip));
  int on_floor = 0;
  for (const DoubtfulSample& s : r.doubtful_samples) {
    if (!s.overridden) continue;
    const FaceAccess& f = face(r, s.face);
    SCOPED_TRACE("face " + std::to_string(s.face));
    // An overridden sample is a doubt the face's class contradicts.
    EXPECT_TRUE(s.doubt);
    EXPECT_FALSE(s.held);
    EXPECT_TRUE(has_reason(f, Reason::kWireOnly));
    if (f.access == Access::kFullyInaccessible) {
      EXPECT_TRUE(s.free);
    }
    if (f.access == Access::kFullyAccessible) {
      EXPECT_FALSE(s.free);
    }
    if (s.face != kFloorUnderLip) continue;
    ++on_floor;
    EXPECT_GT(s.point.x, 7.99);
  }
  EXPECT_GT(on_floor, 0);
  // Every free wire sample of the floor is overridden.
  for (const DoubtfulSample& s : r.doubtful_samples) {
    if (s.face == kFloorUnderLip && s.free) {
      EXPECT_TRUE(s.overridden);
    }
  }
}

// Two lips over a channel, overlapping in plan (paper Fig. 2 S3, Fig. 4b):
//
//   z=10 ___          ___
//   z=9     |_ A _   |        lip A: from the left wall, z 8..9, x 2..6
//   z=8     |_____|  |        lip B: from the right wall, z 6..7, x 4..8
//   z=7     |    __B_|        floor: z=1, x 2..8
//   z=6     |   |____|
//   z=1     |_floor__|
//   z=0 |________________|    x = 0 .. 10
std::vector<Point2> two_lips() {
  return {{0, 0}, {10, 0}, {10, 10}, {8, 10}, {8, 7}, {4, 7}, {4, 6},  {8, 6},
          {8, 1}, {2, 1},  {2, 8},   {6, 8},  {6, 9}, {2, 9}, {2, 10}, {0, 10}};
}
constexpr FaceId kLipBTop = 6, kLipBUnder = 8, kFloor = 10, kLipAUnder = 12;

TEST(ClassifyAccessibility, FloorUnderTwoSeparateLipsIsType2) {
  const PartData part = extruded_part(two_lips(), 20);
  const AccessResult r = classify(part, {0, 0, 1});
  const FaceAccess& floor = face(r, kFloor);
  EXPECT_EQ(floor.orientation, Orientation::kPositive);
  EXPECT_EQ(floor.access, Access::kFullyInaccessible);
  // Neither lip covers the floor alone: the swept floor stays one body.
  EXPECT_EQ(floor.inaccessible_type, 2);
  EXPECT_EQ(floor.occluders, (std::vector<FaceId>{kLipBUnder, kLipAUnder}));

  // Lip B's top is half under lip A; its free half reaches its outer wire.
  const FaceAccess& b_top = face(r, kLipBTop);
  EXPECT_EQ(b_top.access, Access::kPartiallyAccessible);
  EXPECT_NEAR(b_top.accessible_fraction, 0.5, 0.05);
  EXPECT_EQ(b_top.boundary, Boundary::kPartialOuterBoundaryAccessible);

  // Swept down, both undersides are cut off by the base: type 1 (Eq. 2),
  // though lip A's underside first meets two faces that do not touch.
  EXPECT_EQ(face(r, kLipBUnder).access, Access::kFullyInaccessible);
  EXPECT_EQ(face(r, kLipBUnder).inaccessible_type, 1);
  const FaceAccess& a_under = face(r, kLipAUnder);
  EXPECT_EQ(a_under.access, Access::kFullyInaccessible);
  EXPECT_EQ(a_under.inaccessible_type, 1);
  EXPECT_EQ(a_under.occluders, (std::vector<FaceId>{kLipBTop, kFloor}));
}

TEST(ClassifyAccessibility, RotatingPartAndDirectionKeepsEveryClass) {
  const PartData part = extruded_part(two_lips(), 20);
  const AccessResult ref = classify(part, {0, 0, 1});
  const Vec3 axis = normalized(Vec3{1, 2, 3});
  const double angle = 0.7;
  const PartData turned = testing::rotated(part, axis, angle);
  auto rot = [&](const Vec3& v) {
    return v * std::cos(angle) + cross(axis, v) * std::sin(angle) +
           axis * (dot(axis, v) * (1 - std::cos(angle)));
  };
  const AccessResult r = classify(turned, rot({0, 0, 1}));
  ASSERT_EQ(r.faces.size(), ref.faces.size());
  for (size_t i = 0; i < r.faces.size(); ++i) {
    EXPECT_EQ(r.faces[i].orientation, ref.faces[i].orientation) << i + 1;
    EXPECT_EQ(r.faces[i].access, ref.faces[i].access) << i + 1;
    EXPECT_EQ(r.faces[i].inaccessible_type, ref.faces[i].inaccessible_type)
        << i + 1;
    EXPECT_EQ(r.faces[i].boundary, ref.faces[i].boundary) << i + 1;
    EXPECT_EQ(r.faces[i].element, ref.faces[i].element) << i + 1;
    EXPECT_NEAR(r.faces[i].accessible_fraction,
                ref.faces[i].accessible_fraction, 0.02)
        << i + 1;
  }
}

TEST(ClassifyAccessibility, PerpendicularBandIsExplicit) {
  // A wedge whose right side leans 0.3 degrees off vertical: inside the
  // default 0.5 degree band it is perpendicular, with a 0.2 degree band it
  // is negative (it overhangs). It is a plane, whose normal is exact, so
  // its orientation is not in doubt: it is not flagged near_perpendicular.
  const double lean = 10 * std::tan(0.3 * M_PI / 180);
  const PartData part =
      extruded_part({{0, 0}, {10, 0}, {10 + lean, 10}, {0, 10}}, 10);
  const AccessResult wide = classify(part, {0, 0, 1});
  EXPECT_EQ(face(wide, 3).orientation, Orientation::kPerpendicular);
  EXPECT_EQ(face(wide, 3).access, Access::kFullyAccessible);
  AccessParams narrow;
  narrow.perpendicular_band_deg = 0.2;
  const AccessResult r = classify(part, {0, 0, 1}, narrow);
  EXPECT_EQ(face(r, 3).orientation, Orientation::kNegative);
  EXPECT_EQ(face(r, 3).access, Access::kFullyAccessible);
  EXPECT_FALSE(has_reason(face(r, 3), Reason::kNearPerpendicular));
}

TEST(ClassifyAccessibility, SampleCountsAndFractionsAreConsistent) {
  const PartData part = extruded_part(c_profile(6), 20);
  const AccessResult r = classify(part, {0, 0, 1});
  size_t rays = 0;
  for (const FaceAccess& f : r.faces) {
    EXPECT_GE(f.accessible_fraction, 0.0);
    EXPECT_LE(f.accessible_fraction, 1.0);
    EXPECT_GT(f.samples, 0);
    EXPECT_GT(f.wire_samples, 0);
    if (f.access == Access::kFullyAccessible) {
      EXPECT_DOUBLE_EQ(f.accessible_fraction, 1.0);
    }
    if (f.access == Access::kFullyInaccessible) {
      EXPECT_DOUBLE_EQ(f.accessible_fraction, 0.0);
    }
    EXPECT_EQ(f.inaccessible_type != 0, f.access == Access::kFullyInaccessible);
    rays += static_cast<size_t>(f.samples + f.wire_samples) *
            (f.orientation == Orientation::kPerpendicular ? 2 : 1);
  }
  EXPECT_EQ(rays, r.ray_count);
}

// A notch open towards +x whose floor slopes down to the opening, under a
// ceiling that ends right above the floor's edge (x = 10), as in mfcad
// parts:
//
//   z=10  8 __________
//        |   7|          face 4: the sloped floor, fully under the ceiling
//   z=7  |    |___6___   face 6: the ceiling (x 3..10)
//   z=4  |    |4
//   z=3  |    ```---___|3
//   z=0  |_______2_____|
//        x=0  x=3     x=10
//
// Every point of the floor is shadowed. A ray origin pushed along the
// floor's normal (which leans towards +x) would pass beside the ceiling's
// edge, and samples just inside the floor's wire see past it: neither may
// make the floor partially accessible.
TEST(ClassifyAccessibility, SlopedFloorUnderACeilingEndingAboveItsEdge) {
  const PartData part = extruded_part(
      {{0, 0}, {10, 0}, {10, 3}, {3, 4}, {3, 7}, {10, 7}, {10, 10}, {0, 10}},
      20, 12);
  const AccessResult r = classify(part, {0, 0, 1});
  EXPECT_EQ(face(r, 4).orientation, Orientation::kPositive);
  EXPECT_EQ(face(r, 4).access, Access::kFullyInaccessible);
  EXPECT_EQ(face(r, 4).accessible_fraction, 0.0);
  // The ceiling looks down onto the floor: fully inaccessible too.
  EXPECT_EQ(face(r, 6).orientation, Orientation::kNegative);
  EXPECT_EQ(face(r, 6).access, Access::kFullyInaccessible);
  EXPECT_EQ(face(r, 8).access, Access::kFullyAccessible);
}

}  // namespace
}  // namespace demold
