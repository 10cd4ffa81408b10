// The exact path gives every labelled part of datasets/ its expected
// classes, dual faces included, and named faces of real parts theirs.
#include <gtest/gtest.h>

#include <algorithm>

#include "../datasets/expect_classes.hpp"
#include "brep/prepare.hpp"
#include "demold/accessibility.hpp"
#include "demold/exact.hpp"
#include "labelled_parts.hpp"
#include "exact_real_parts.hpp"

namespace demold {
namespace {

class ExactLabelled : public ::testing::TestWithParam<std::string> {};

TEST_P(ExactLabelled, ExactPathGivesTheExpectedClasses) {
  const datasets::LabelledPart part = datasets::build_labelled_part(GetParam());
  const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  ExactAnalyzer exact(data, part.direction);
  for (const datasets::ExpectedFace& want : part.faces) {
    const FaceId id = datasets::face_at_probe(part.shape, want.probe, 1e-3);
    ASSERT_GT(id, 0);
    const ExactFaceResult got = exact.face(id);
    SCOPED_TRACE(GetParam() + " face " + std::to_string(id) + " (" + want.name +
                 ")");
    ASSERT_FALSE(got.timed_out);
    ASSERT_FALSE(got.failed) << got.error;
    // The exact path gives perpendicular faces no type (§3.3 defines none).
    testing::expect_classes(want, got,
                            got.orientation != Orientation::kPerpendicular);
  }
}

// The positive and negative faces of `part` labelled fully inaccessible
// with a type (1 or 2), with their ids.
std::vector<std::pair<FaceId, datasets::ExpectedFace>> typed_inaccessible_faces(
    const datasets::LabelledPart& part) {
  std::vector<std::pair<FaceId, datasets::ExpectedFace>> out;
  for (const datasets::ExpectedFace& want : part.faces) {
    if (want.access != "fully_inaccessible" || !want.inaccessible_type ||
        *want.inaccessible_type == 0 || want.orientation == "perpendicular")
      continue;
    const FaceId id = datasets::face_at_probe(part.shape, want.probe, 1e-3);
    EXPECT_GT(id, 0) << part.name << ": " << want.name;
    if (id > 0) out.emplace_back(id, want);
  }
  return out;
}

// Time enough for every face, none for Eq. 2's split.
ExactParams no_type_budget() {
  ExactParams p;
  p.face_timeout_s = 60;
  p.type_budget_fraction = 1e-12;
  return p;
}

// Eq. 2 with no budget of its own: every positive or negative face labelled
// fully inaccessible keeps its exact class, its type is left to the rays (0,
// flagged); with the default share the type is the expected one.
TEST(ExactTypeBudget, ClassStaysWhenTheTypeTestRunsOut) {
  int checked = 0;
  for (const std::string& name : datasets::labelled_part_names()) {
    const datasets::LabelledPart part = datasets::build_labelled_part(name);
    const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
    ExactParams starved = no_type_budget();
    starved.type_by_covering_sheet = false;  // the split decides every type
    ExactAnalyzer exact(data, part.direction, starved);
    ExactAnalyzer normal(data, part.direction);
    for (const auto& [id, want] : typed_inaccessible_faces(part)) {
      SCOPED_TRACE(name + " face " + std::to_string(id) + " (" + want.name +
                   ")");
      const ExactFaceResult got = exact.face(id);
      ASSERT_FALSE(got.timed_out);
      EXPECT_EQ(got.access, Access::kFullyInaccessible);
      EXPECT_TRUE(got.type_timed_out);
      EXPECT_EQ(got.inaccessible_type, 0);
      const ExactFaceResult full = normal.face(id);
      EXPECT_FALSE(full.type_timed_out);
      EXPECT_EQ(full.inaccessible_type, *want.inaccessible_type);
      ++checked;
    }
  }
  EXPECT_GE(checked, 3);
}

// Under type_from_rays, a face exact finds fully inaccessible keeps the
// rays' type 1 without Eq. 2 (which has no budget here: run, it would run
// out), flagged; where the rays say type 2 or give none, Eq. 2 runs. With
// type_from_rays off, the rays' type is never taken.
TEST(ExactTypeFromRays, RaysType1StandsWithoutEq2) {
  int checked = 0;
  for (const std::string& name : datasets::labelled_part_names()) {
    const datasets::LabelledPart part = datasets::build_labelled_part(name);
    const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
    ExactParams trusting = no_type_budget();
    trusting.type_by_covering_sheet = false;
    trusting.type_from_rays = true;
    ExactParams exact_mode = trusting;
    exact_mode.type_from_rays = false;
    ExactAnalyzer with(data, part.direction, trusting);
    ExactAnalyzer without(data, part.direction, exact_mode);
    for (const auto& [id, want] : typed_inaccessible_faces(part)) {
      SCOPED_TRACE(name + " face " + std::to_string(id) + " (" + want.name +
                   ")");
      const ExactFaceResult one = with.face(id, nullptr, 1);
      ASSERT_FALSE(one.timed_out || one.failed) << one.error;
      EXPECT_EQ(one.access, Access::kFullyInaccessible);
      EXPECT_TRUE(one.type_from_rays);
      EXPECT_FALSE(one.type_timed_out);
      EXPECT_EQ(one.inaccessible_type, 1);
      for (const int rays_type : {0, 2}) {
        const ExactFaceResult other = with.face(id, nullptr, rays_type);
        EXPECT_FALSE(other.type_from_rays) << rays_type;
        EXPECT_TRUE(other.type_timed_out) << rays_type;  // Eq. 2 ran
      }
      const ExactFaceResult never = without.face(id, nullptr, 1);
      EXPECT_FALSE(never.type_from_rays);
      EXPECT_TRUE(never.type_timed_out);
      ++checked;
    }
  }
  EXPECT_GE(checked, 3);
}

// Eq. 2 without the split: a face that one plane, cylinder, cone, sphere or
// torus covers alone is type 1 with no budget for the split at all; the
// floor under two separate overhangs (type 2) still needs the split, and
// runs out. Every type so found is the labelled one.
TEST(ExactTypeBySheet, CoveredFacesNeedNoSplit) {
  int by_sheet = 0, split = 0;
  for (const std::string& name : datasets::labelled_part_names()) {
    const datasets::LabelledPart part = datasets::build_labelled_part(name);
    const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
    ExactParams starved = no_type_budget();
    ExactAnalyzer exact(data, part.direction, starved);
    for (const auto& [id, want] : typed_inaccessible_faces(part)) {
      SCOPED_TRACE(name + " face " + std::to_string(id) + " (" + want.name +
                   ")");
      const ExactFaceResult got = exact.face(id);
      ASSERT_FALSE(got.timed_out);
      EXPECT_EQ(got.access, Access::kFullyInaccessible);
      if (got.type_timed_out) {
        ++split;
      } else {
        EXPECT_EQ(got.inaccessible_type, 1);
        EXPECT_EQ(got.inaccessible_type, *want.inaccessible_type);
        ++by_sheet;
      }
      if (*want.inaccessible_type == 2) {
        EXPECT_TRUE(got.type_timed_out);
      }
    }
  }
  EXPECT_GE(by_sheet, 2);
  EXPECT_GE(split, 1);
}

INSTANTIATE_TEST_SUITE_P(Datasets, ExactLabelled,
                         ::testing::ValuesIn(datasets::labelled_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// occt/r0901_ec.stp, face 118, d = +x: a negative plane of 882 mm2 at
// x = 25.65. Every OCCT line from it along -x is free (a 30 x 30 grid) and
// so is every ray. Faces 133 and 286 span x 18..41, but where they lie over
// face 118, seen along x, they are above it: their sweeps along +x start
// past it. OCCT's cuts by those sweeps still took 15 % of the face (they
// touch its edges). Such sweeps are no longer used.
TEST(ExactDirected, SweepsFromBehindAFaceDoNotCutIt) {
  const std::string path = real_part_or_empty("occt/r0901_ec.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const ExactParams params = patient_exact();
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 118, {1, 0, 0}, params);
  ASSERT_FALSE(r.failed || r.timed_out) << r.error;
  EXPECT_EQ(r.orientation, Orientation::kNegative);
  EXPECT_EQ(r.access, Access::kFullyAccessible);
  EXPECT_EQ(r.accessible_fraction, 1);
}

// occt/r0901_ec.stp along +z, face 3: a bore of radius 23 mm across d,
// through a 2.5 mm plate, that its own far half shadows: each half's sweep
// crosses the hole into the plate. Both regions are fully inaccessible,
// and of type 1 (one sheet, the other half, cuts off each sweep: Eq. 2).
// Eq. 2 split the lower half's sweep by every face in it but the bore
// itself, and found one cell from the bore to the far end: type 2.
TEST(ExactTypes, TheFarHalfOfABoreCutsOffTheNearHalfsSweep) {
  const std::string path = real_part_or_empty("occt/r0901_ec.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const ExactParams params = patient_exact();
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 3, {0, 0, 1}, params);
  ASSERT_FALSE(r.failed || r.timed_out || r.type_timed_out) << r.error;
  EXPECT_EQ(r.orientation, Orientation::kDual);
  EXPECT_EQ(r.access, Access::kFullyInaccessible);
  int directed = 0;
  for (const RegionAccess& region : r.regions)
    if (region.orientation != Orientation::kPerpendicular) {
      ++directed;
      EXPECT_EQ(region.access, Access::kFullyInaccessible);
    }
  EXPECT_EQ(directed, 2);
  EXPECT_EQ(r.inaccessible_type, 1);
}

// A face the exact path resolved: negative, partially accessible, with a
// free fraction in (lo, hi).
void expect_negative_partial(const ExactFaceResult& r, double lo, double hi) {
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.orientation, Orientation::kNegative);
  EXPECT_EQ(r.access, Access::kPartiallyAccessible);
  EXPECT_GT(r.accessible_fraction, lo);
  EXPECT_LT(r.accessible_fraction, hi);
}

// occt/Bottom.brep along +y. Face 16 is a plane across d (n = -y), half of
// it under face 13 (OCCT lines and the rays agree: about 52 % free). The cut
// by the sweep of a 0.003 mm2 piece of face 4 took 58 mm2 of it, and a
// later cut the rest: the face came out fully inaccessible. A sweep along d
// covers at most its piece's area / |n.d| of a plane, so that cut is redone
// as a split whose faces are kept or dropped by a point inside each.
TEST(ExactCuts, APlaneKeepsWhatATinySweepCannotCover) {
  const std::string path = real_part_or_empty("occt/Bottom.brep");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 16, {0, 1, 0}, patient_exact());
  expect_negative_partial(r, 0.45, 0.56);
  // The free half runs along the face's outer edge at z = -45.6.
  EXPECT_EQ(r.boundary, Boundary::kPartialOuterBoundaryAccessible);
}

// occt/bug33398.step, solid 3, along +y: face 177, a torus facing -y, a
// third of it free by the rays (and by OCCT lines from their samples). A
// cut took all that was left of it, far more than the sweep of its tool's
// piece can cover even where the torus turns most from d; exact said fully
// inaccessible. Redone as a split, it is partial.
TEST(ExactCuts, ACurvedFaceKeepsWhatATinySweepCannotCover) {
  const std::string path = real_part_or_empty("occt/bug33398.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_GE(loaded.solids.size(), 3u);
  const PartData& part = loaded.solids[2];
  ASSERT_EQ(part.face(177).surface, SurfaceType::kTorus);
  expect_negative_partial(
      exact_face_access(part, 177, {0, 1, 0}, patient_exact()), 0.25, 0.45);
}

// occt/Bottom.brep along +x: face 262, a B-spline, 11 % of it facing +x
// and blocked, the rest facing -x and 69 % free by OCCT lines from a dense
// grid. Its two silhouette pieces meet along their silhouette, where the
// sweep of the positive piece along +x touches the negative one
// tangentially; OCCT's cut by that sweep took all of the negative piece.
// Where a cut by a sweep of the face's own piece takes more than lines from
// a grid say it may, the face is split by that sweep instead.
TEST(ExactCuts, ASweepOfTheFacesOwnPieceTakesOnlyItsShadow) {
  const std::string path = real_part_or_empty("occt/Bottom.brep");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 262, {1, 0, 0}, patient_exact());
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.orientation, Orientation::kDual);
  EXPECT_EQ(r.access, Access::kPartiallyAccessible);
  ASSERT_EQ(r.regions.size(), 2u);
  for (const RegionAccess& g : r.regions) {
    if (g.orientation == Orientation::kPositive) {
      EXPECT_EQ(g.access, Access::kFullyInaccessible);
    } else {
      ASSERT_EQ(g.orientation, Orientation::kNegative);
      EXPECT_NEAR(g.accessible_fraction, 0.69, 0.03);
    }
  }
}

// occt/trj10_b2-oc-214.stp along +y: face 103, a B-spline whose negative
// piece is 70 % free by OCCT lines; lines from the other 30 % meet its own
// positive piece. OCCT's cut by that piece's sweep took all of it, and so
// did the split (it did not cut along the sweep's edge, and one point of
// the whole piece lies in the sweep). Exact must not call the face fully
// inaccessible: it reports the failure, and hybrid keeps the rays' class.
TEST(ExactCuts, ACutAndSplitThatLinesBelieNeitherStand) {
  const std::string path = real_part_or_empty("occt/trj10_b2-oc-214.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 103, {0, 1, 0}, patient_exact());
  ASSERT_FALSE(r.timed_out);
  EXPECT_NE(r.access, Access::kFullyInaccessible);
  if (!r.failed) {
    EXPECT_EQ(r.access, Access::kPartiallyAccessible);
  }
}

// sparkfun/M.2-E.step along +y: face 984, a 0.047 mm2 plane perpendicular
// to d, that every OCCT line from its offset runs free along -y. The sweep
// of face 1005 touches its mid-surface only along an edge; OCCT's cut by it
// merged the ends of a short edge on that wall into one vertex, dropped the
// edge and took 13 % of the face, where their common is empty. A cut whose
// wire opens is checked against the common.
TEST(ExactCuts, ACutThatOpensAWireTakesNothingOutsideItsTool) {
  const std::string path = real_part_or_empty("sparkfun/M.2-E.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 984, {0, 1, 0}, patient_exact());
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.orientation, Orientation::kPerpendicular);
  EXPECT_EQ(r.access, Access::kFullyAccessible);
}

// occt/r0901_ec.stp along +y: face 31, 68.5 mm2, that lines from an 80 x 80
// grid find blocked everywhere. Late in its cuts, four sweeps each took a
// third of what was left through an opened wire, while OCCT's common of
// each with it came out empty. Lines from the face's points side with the
// cut: the face stays fully inaccessible.
TEST(ExactCuts, LinesDecideBetweenAnOpenCutAndAnEmptyCommon) {
  const std::string path = real_part_or_empty("occt/r0901_ec.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 31, {0, 1, 0}, patient_exact());
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.access, Access::kFullyInaccessible);
}

// sparkfun/Tactal_Switch_THRU_12mmx12mmx8mm_Black.stp along +x: face 86, a
// dual face that OCCT lines from an 80 x 80 grid find blocked everywhere.
// OCCT's cut of what is left of it by one sweep fails to build its faces
// (BOPAlgo_AlertBuilderFailed), and so does the split; lines from a grid
// find that piece wholly in the sweep. The face must come out fully
// inaccessible, not failed.
TEST(ExactCuts, WhereACutAndItsSplitFailLinesDecideWholePieces) {
  const std::string path =
      real_part_or_empty("sparkfun/Tactal_Switch_THRU_12mmx12mmx8mm_Black.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 86, {1, 0, 0}, patient_exact());
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.orientation, Orientation::kDual);
  EXPECT_EQ(r.access, Access::kFullyInaccessible);
}

// occt/r0901_ec.stp along +z: face 220, 90.7 mm2, blocked everywhere by
// OCCT lines from a 100 x 100 grid. One cut by a sweep opened a wire of
// its positive piece and took 18 % of it, the common took 18 % too, and
// lines from a grid find all of it in that sweep: neither may stand (picking
// the nearer made the piece fully accessible). The face fails, and hybrid
// keeps the rays' fully inaccessible.
TEST(ExactCuts, AnOpenCutAndACommonThatLinesBelieBothFail) {
  const std::string path = real_part_or_empty("occt/r0901_ec.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 220, {0, 0, 1}, patient_exact());
  ASSERT_FALSE(r.timed_out);
  EXPECT_TRUE(r.failed || r.access == Access::kFullyInaccessible)
      << "access " << static_cast<int>(r.access) << ", fraction "
      << r.accessible_fraction;
}

// sparkfun/MagJack_PoE_RJ45.step along +x: face 421, a plane of 0.44 mm2
// that OCCT lines from a 100 x 100 grid find blocked everywhere. OCCT
// cannot build the cut by the first sweep (of face 423, which covers a
// strip 0.09 mm wide along its edge), nor the split; a grid of lines that
// finds no point in that sweep proves nothing, and keeping the face whole
// left that strip free at the end. The face fails, or comes out fully
// inaccessible.
TEST(ExactCuts, AFailedCutKeepsNoFaceThatLinesCannotPlace) {
  const std::string path = real_part_or_empty("sparkfun/MagJack_PoE_RJ45.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const ExactFaceResult r =
      exact_face_access(loaded.solids[0], 421, {1, 0, 0}, patient_exact());
  ASSERT_FALSE(r.timed_out);
  EXPECT_TRUE(r.failed || r.access == Access::kFullyInaccessible)
      << "access " << static_cast<int>(r.access) << ", fraction "
      << r.accessible_fraction;
}

// occt/bug33398.step, solid 3, along +x: faces 269 and 273, B-splines of
// 0.5 mm2, 11 % facing +x, the rest -x. OCCT lines from a dense grid find
// every point of both blocked, the negative piece by the face's own
// positive one. The check of what the sweep of that piece took cast lines
// that met it 0.0011 in u off an edge: within the intersector's tolerance,
// which it takes in parameters for a 3D one, hence ON, not IN, and the face
// came out 31 % free. ON hits are now classified again with the tolerance
// in parameters.
TEST(ExactCuts, LinesThatMeetAPieceWellInsideItsEdgeAreInIt) {
  const std::string path = real_part_or_empty("occt/bug33398.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_GE(loaded.solids.size(), 3u);
  const PartData& part = loaded.solids[2];
  for (const FaceId id : {269, 273}) {
    ASSERT_EQ(part.face(id).surface, SurfaceType::kBSpline) << id;
    const ExactFaceResult r =
        exact_face_access(part, id, {1, 0, 0}, patient_exact());
    ASSERT_FALSE(r.failed || r.timed_out) << id << ": " << r.error;
    EXPECT_EQ(r.orientation, Orientation::kDual) << id;
    EXPECT_EQ(r.access, Access::kFullyInaccessible)
        << id << ": fraction " << r.accessible_fraction;
  }
}

}  // namespace
}  // namespace demold
