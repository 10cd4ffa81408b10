// Curved perpendicular faces (brep/exact_perpendicular.cpp, §3.3): the
// offset mid-surface, cut by the shadow columns both ways.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "brep/prepare.hpp"
#include "demold/brep.hpp"
#include "demold/exact.hpp"
#include "labelled_parts.hpp"
#include "part_builders.hpp"
#include "exact_real_parts.hpp"

namespace demold {
namespace {

// A rod lying along d between two end walls on a plate: its exposed
// lateral face is perpendicular and walled in both ways.
TEST(ExactPerpendicular, RodBetweenWallsIsBlockedBothWays) {
  using datasets::detail::box;
  using datasets::detail::cylinder;
  using datasets::detail::fuse;
  TopoDS_Shape shape = box({-4, 0, 0}, {4, 4, 2});
  shape = fuse(shape, box({-4, 0, 0}, {-3, 4, 5}));
  shape = fuse(shape, box({3, 0, 0}, {4, 4, 5}));
  shape = fuse(shape, cylinder({-3, 2, 2}, {1, 0, 0}, {0, 0, -1}, 1, 6));
  const PartData part = prepare_solid(shape, 1, LoadParams{}, nullptr);
  int rods = 0;
  for (const FaceData& f : part.faces) {
    if (f.surface != SurfaceType::kCylinder) continue;
    ++rods;
    for (const Vec3 d : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}}) {
      const ExactFaceResult r = exact_face_access(part, f.id, d);
      ASSERT_FALSE(r.failed) << r.error;
      ASSERT_FALSE(r.timed_out);
      EXPECT_EQ(r.orientation, Orientation::kPerpendicular);
      EXPECT_EQ(r.access, Access::kFullyInaccessible);
      ASSERT_EQ(r.regions.size(), 1u);
      EXPECT_EQ(r.regions[0].free_plus_fraction, 0);
      EXPECT_EQ(r.regions[0].free_minus_fraction, 0);
    }
    // Along z the walls do not cover it: free upwards.
    const ExactFaceResult up = exact_face_access(part, f.id, {0, 0, 1});
    EXPECT_NE(up.access, Access::kFullyInaccessible);
  }
  EXPECT_EQ(rods, 1);
}

// sparkfun/Power_Jack_PTH.step, face 96: a 141° strip of a rod of radius
// 1 mm along x, between walls at x = -3 (face 113) and x = 3 (face 117).
// Every ray from it, and OCCT's own line intersections, meet a wall both
// ways, but for a sliver at its edge that the walls miss by 0.01 mm. The
// thick solid OCCT builds outward of it is inside-out; cut as a reversed
// solid, it came out 77 % free along +x and wholly free along -x.
TEST(ExactPerpendicular, PowerJackRodStripIsWalledIn) {
  const std::string path = real_part_or_empty("sparkfun/Power_Jack_PTH.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const PartData& part = loaded.solids[0];
  ASSERT_EQ(part.face(96).surface, SurfaceType::kCylinder);
  ExactAnalyzer plus(part, {1, 0, 0}, patient_exact()),
      minus(part, {-1, 0, 0}, patient_exact());
  for (ExactAnalyzer* exact : {&plus, &minus}) {
    const ExactFaceResult r = exact->face(96);
    ASSERT_FALSE(r.failed) << r.error;
    ASSERT_FALSE(r.timed_out);
    EXPECT_EQ(r.orientation, Orientation::kPerpendicular);
    EXPECT_NE(r.access, Access::kFullyAccessible);
    EXPECT_LT(r.accessible_fraction, 0.05);
  }
}

// occt/bug33398.step, solid 3, face 26: half a cylinder of radius 21 mm
// along x, free along -x (every ray from it, and OCCT's line intersections,
// leave the part that way). One cut of its mid-surface by the sweep of a
// 0.004 mm2 piece of face 268, which touches it at one end, leaves nothing
// of it: the exact path must not take that for a shadow (it said 22 %
// accessible, all of it along +x), and leaves the face to the rays.
TEST(ExactPerpendicular, Bug33398HalfCylinderIsNotCutAway) {
  const std::string path = real_part_or_empty("occt/bug33398.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_GE(loaded.solids.size(), 3u);
  const PartData& part = loaded.solids[2];
  ASSERT_EQ(part.face(26).surface, SurfaceType::kCylinder);
  ExactParams params;
  params.face_timeout_s = 120;
  params.part_timeout_s = 120;
  const ExactFaceResult r = exact_face_access(part, 26, {1, 0, 0}, params);
  ASSERT_FALSE(r.timed_out);
  if (!r.failed) {
    EXPECT_EQ(r.access, Access::kFullyAccessible);
    ASSERT_EQ(r.regions.size(), 1u);
    EXPECT_EQ(r.regions[0].free_minus_fraction, 1);
  }
}

// occt/Bottom.brep. Face 313 is a hole of radius 12.8 mm along y; across
// it (d = +x) each half faces the other: fully inaccessible. OCCT's cut
// kept one half whole though the other half's sweep holds it (they touch
// along the silhouette edges), and the sweep of the half bounded by the
// seam edge is an unorientable solid; the face came out fully accessible.
// Face 15, a quarter cylinder along z with nothing under it, is free along
// -z; the unorientable sweep of half of the cone (face 93) emptied it.
TEST(ExactSeamSweeps, BottomHoleAcrossDAndCylinderUnderACone) {
  const std::string path = real_part_or_empty("occt/Bottom.brep");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const PartData& part = loaded.solids[0];
  ExactParams params;
  params.face_timeout_s = 120;
  params.part_timeout_s = 240;
  const ExactFaceResult hole = exact_face_access(part, 313, {1, 0, 0}, params);
  ASSERT_FALSE(hole.failed) << hole.error;
  ASSERT_FALSE(hole.timed_out);
  EXPECT_EQ(hole.orientation, Orientation::kDual);
  EXPECT_EQ(hole.access, Access::kFullyInaccessible);
  // Two halves, no sliver region along the seam.
  EXPECT_EQ(hole.regions.size(), 2u);
  const ExactFaceResult under = exact_face_access(part, 15, {0, 0, 1}, params);
  ASSERT_FALSE(under.failed) << under.error;
  ASSERT_FALSE(under.timed_out);
  EXPECT_EQ(under.orientation, Orientation::kPerpendicular);
  EXPECT_EQ(under.access, Access::kFullyAccessible);
  ASSERT_EQ(under.regions.size(), 1u);
  EXPECT_EQ(under.regions[0].free_minus_fraction, 1);
}

// A fin 100 mm long and 1 mm tall on a base, under a roof over its first
// 5 mm: its sides are perpendicular to z, held along -z by the base, free
// along +z but under the roof: 95 % accessible. The sides are narrow (the
// offset body's thickness x their perimeter is a quarter of their area),
// and a free strip that wide must not make them fully free.
TEST(ExactPerpendicular, NarrowWallMostlyFreeStaysPartial) {
  using datasets::detail::box;
  using datasets::detail::fuse;
  TopoDS_Shape shape = box({0, 0, 0}, {100, 50, 10});
  shape = fuse(shape, box({0, 20, 10}, {100, 22, 11}));
  shape = fuse(shape, box({0, 30, 10}, {5, 50, 20}));
  shape = fuse(shape, box({0, 15, 20}, {5, 50, 21}));
  const PartData part = prepare_solid(shape, 1, LoadParams{}, nullptr);
  for (const Vec3 probe : {Vec3{50, 22, 10.5}, Vec3{50, 20, 10.5}}) {
    const int side = datasets::face_at_probe(shape, probe, 1e-3);
    ASSERT_GT(side, 0);
    const ExactFaceResult r = exact_face_access(part, side, {0, 0, 1});
    ASSERT_FALSE(r.failed || r.timed_out) << r.error;
    EXPECT_EQ(r.orientation, Orientation::kPerpendicular);
    EXPECT_EQ(r.access, Access::kPartiallyAccessible);
    EXPECT_NEAR(r.accessible_fraction, 0.95, 0.01);
    ASSERT_EQ(r.regions.size(), 1u);
    EXPECT_EQ(r.regions[0].free_minus_fraction, 0);
  }
}

// sparkfun/2x20_P2.54mm_Socket_SMD_RA.stp, faces 3 and 35: chamfers of
// 0.74 mm2 along x (n = (0, 0.71, 0.71)), held both ways by the walls at
// their ends; every ray and every OCCT line from them is blocked. The
// offset body came out 3 % free, in a strip along their edges no wider than
// the body is thick.
TEST(ExactPerpendicular, ChamferHeldBothWaysHasNoFreeStrip) {
  const std::string path =
      real_part_or_empty("sparkfun/2x20_P2.54mm_Socket_SMD_RA.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());  // the first of its 21 solids
  ExactAnalyzer analyzer(loaded.solids[0], {1, 0, 0});
  for (FaceId id : {3, 35}) {
    const ExactFaceResult r = analyzer.face(id);
    ASSERT_FALSE(r.failed || r.timed_out) << id << " " << r.error;
    EXPECT_EQ(r.orientation, Orientation::kPerpendicular) << id;
    EXPECT_EQ(r.access, Access::kFullyInaccessible) << id;
    EXPECT_EQ(r.accessible_fraction, 0) << id;
  }
}

// A V-notch along y in the side of a 20 x 10 block: its floor F (z = 5)
// and its ceiling meet at an apex at 12.5°, and blocks at both ends close
// it, so that along ±y every point of F meets one. The offset body's
// mid-surface, half its thickness t out of F, runs into the ceiling's
// material for (t/2)/tan 12.5° = 2.3 t from the apex, where no sweep covers
// it: that strip came out free (0.6 % of F). It lies inside the part.
TEST(ExactPerpendicular, StripOfTheBodyInsideThePartIsNotFree) {
  using datasets::detail::box;
  using datasets::detail::fuse;
  const double h = 12 * std::tan(12.5 * M_PI / 180);
  const datasets::detail::Profile profile = {
      {0, 0}, {20, 0}, {20, 5}, {8, 5}, {20, 5 + h}, {20, 10}, {0, 10}};
  const TopoDS_Shape notched = datasets::detail::prism_xz(profile, 0, 20);
  const TopoDS_Shape shape = fuse(fuse(notched, box({0, -2, 0}, {20, 0, 10})),
                                  box({0, 20, 0}, {20, 22, 10}));
  const PartData part = prepare_solid(shape, 1, LoadParams{}, nullptr);
  const Vec3 on_floor{14, 10, 5};
  const int floor = datasets::face_at_probe(shape, on_floor, 1e-3);
  ASSERT_GT(floor, 0);
  for (const Vec3 d : {Vec3{0, 1, 0}, Vec3{0, -1, 0}}) {
    const ExactFaceResult r = exact_face_access(part, floor, d);
    ASSERT_FALSE(r.failed || r.timed_out) << r.error;
    EXPECT_EQ(r.orientation, Orientation::kPerpendicular);
    EXPECT_EQ(r.access, Access::kFullyInaccessible);
    EXPECT_EQ(r.accessible_fraction, 0);
  }
  // With the notch open at y = 20, F is free that way, all of it.
  const TopoDS_Shape open = fuse(notched, box({0, -2, 0}, {20, 0, 10}));
  const PartData open_part = prepare_solid(open, 1, LoadParams{}, nullptr);
  const int open_floor = datasets::face_at_probe(open, on_floor, 1e-3);
  ASSERT_GT(open_floor, 0);
  const ExactFaceResult r = exact_face_access(open_part, open_floor, {0, 1, 0});
  ASSERT_FALSE(r.failed || r.timed_out) << r.error;
  EXPECT_EQ(r.access, Access::kFullyAccessible);
}

// occt/r0901_ec.stp, face 116: a wall of 2468 mm2 along z, held but for
// pieces 0.5-0.6 mm wide (twice the offset body's thickness): 15 mm2 free
// along +z and 34 mm2 along -z, columns every OCCT line from them confirms.
// A rule by share alone (free parts up to the thickness x the perimeter
// over the area, 3.6 % here, are none) called it fully inaccessible.
TEST(ExactPerpendicular, FreePiecesWiderThanTheBodyCountOnALargeWall) {
  const std::string path = real_part_or_empty("occt/r0901_ec.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const ExactParams params = patient_exact();
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 116, {0, 0, 1}, params);
  ASSERT_FALSE(r.failed || r.timed_out) << r.error;
  EXPECT_EQ(r.orientation, Orientation::kPerpendicular);
  EXPECT_EQ(r.access, Access::kPartiallyAccessible);
  EXPECT_GT(r.accessible_fraction, 0.01);
  EXPECT_LT(r.accessible_fraction, 0.03);
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_GT(r.regions[0].free_plus_fraction, 0.003);
  EXPECT_GT(r.regions[0].free_minus_fraction, 0.01);
}

// occt/Bottom.brep, face 317: a hole of radius 16.8 mm along z, across it
// d = +x, so each half faces the other (every line from it along its
// direction meets the other half: fully inaccessible). One cut of a half by
// the other half's sweep took 0.3 mm2 of its 1359 mm2 and kept the rest,
// a later cut added 312 mm2, and the face came out 22 % free.
TEST(ExactSeamSweeps, BottomHoleWhoseCutKeepsWhatItHolds) {
  const std::string path = real_part_or_empty("occt/Bottom.brep");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  ExactParams params;
  params.face_timeout_s = 120;
  params.part_timeout_s = 240;
  // Type 1 or 2 (a 4 s split of the sweep) is not what this is about.
  params.type_budget_fraction = 1e-6;
  const ExactFaceResult hole =
      exact_face_access(loaded.solids[0], 317, {1, 0, 0}, params);
  ASSERT_FALSE(hole.failed) << hole.error;
  ASSERT_FALSE(hole.timed_out);
  EXPECT_EQ(hole.orientation, Orientation::kDual);
  EXPECT_EQ(hole.access, Access::kFullyInaccessible);
  EXPECT_EQ(hole.accessible_fraction, 0);
}

}  // namespace
}  // namespace demold
