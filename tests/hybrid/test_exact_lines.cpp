// Exact lines from samples (brep/exact_lines.cpp) and hybrid's use of them
// (src/hybrid/hybrid.cpp, confirm_by_lines): a face sent only for doubts about
// single samples is kept from the sweeps when every line agrees with its
// rays, and sent when one does not.
#include <gtest/gtest.h>

#include <IntCurvesFace_ShapeIntersector.hxx>
#include <algorithm>
#include <cmath>
#include <gp_Lin.hxx>
#include <string>

#include "brep/prepare.hpp"
#include "demold/accessibility.hpp"
#include "demold/analyze.hpp"
#include "demold/brep.hpp"
#include "demold/exact.hpp"
#include "demold/hybrid.hpp"
#include "demold/rays.hpp"
#include "exact_real_parts.hpp"
#include "labelled_parts.hpp"
#include "part_builders.hpp"

namespace demold {
namespace {

using datasets::detail::box;
using datasets::detail::cut;
using datasets::detail::fuse;

// A 20 x 20 x 5 block with a lid over x 2..10 at z 8..9, on a pillar
// (x 0..2) along the block's whole depth.
struct LidBlock {
  TopoDS_Shape shape;
  PartData part;
  FaceId top = 0, pillar_inner = 0, side = 0, lid_under = 0;
};

LidBlock lid_block() {
  LidBlock b;
  b.shape = box({0, 0, 0}, {20, 20, 5});
  b.shape = fuse(b.shape, box({0, 0, 5}, {2, 20, 9}));
  b.shape = fuse(b.shape, box({0, 0, 8}, {10, 20, 9}));
  b.part = prepare_solid(b.shape, 1, LoadParams{}, nullptr);
  b.top = datasets::face_at_probe(b.shape, {15, 10, 5}, 1e-6);
  b.pillar_inner = datasets::face_at_probe(b.shape, {2, 10, 6.5}, 1e-6);
  b.side = datasets::face_at_probe(b.shape, {20, 10, 2.5}, 1e-6);
  b.lid_under = datasets::face_at_probe(b.shape, {6, 10, 8}, 1e-6);
  return b;
}

DoubtfulSample sample(FaceId face, Vec3 point, Vec3 normal, Vec3 direction,
                      bool free) {
  DoubtfulSample s;
  s.face = face;
  s.point = point;
  s.normal = normal;
  s.direction = direction;
  s.free = free;
  return s;
}

TEST(ExactLines, BlockedUnderTheLidFreeInTheOpen) {
  const LidBlock b = lid_block();
  ASSERT_GT(b.top, 0);
  ASSERT_GT(b.pillar_inner, 0);
  ASSERT_GT(b.side, 0);
  ASSERT_GT(b.lid_under, 0);
  const Vec3 up{0, 0, 1}, down{0, 0, -1};
  std::vector<DoubtfulSample> s = {
      sample(b.top, {6, 10, 5}, up, up, false),
      sample(b.top, {15, 10, 5}, up, up, true),
      sample(b.lid_under, {6, 10, 8}, down, down, false),
      // Hit faces are only tried first: a wrong one changes nothing.
      sample(b.top, {6, 10, 5}, up, up, false),
      // Perpendicular: the side wall is free both ways, the pillar's inner
      // wall held by the lid above and the top below.
      sample(b.side, {20, 10, 2.5}, {1, 0, 0}, up, true),
      sample(b.pillar_inner, {2, 10, 6.5}, {1, 0, 0}, up, false),
      // A mesh point starts its line from its foot on the face, if that is
      // near and inside the face: here it is,
      sample(b.top, {15, 10, 5.01}, up, up, true),
      // too far from it (the diagonal is 29.7 mm),
      sample(b.top, {15, 10, 5.5}, up, up, true),
      // and under the pillar, off the face.
      sample(b.top, {1, 10, 5.01}, up, up, false),
  };
  s[3].hit[0] = b.side;
  s[4].both_ways = s[5].both_ways = true;
  s[6].exact_point = s[7].exact_point = s[8].exact_point = false;
  ExactLines lines(b.part);
  std::vector<LineVerdict> v;
  for (const DoubtfulSample& one : s) v.push_back(lines.verdict(one));
  EXPECT_EQ(v[0], LineVerdict::kBlocked);
  EXPECT_EQ(v[1], LineVerdict::kFree);
  EXPECT_EQ(v[2], LineVerdict::kBlocked);
  EXPECT_EQ(v[3], LineVerdict::kBlocked);
  EXPECT_EQ(v[4], LineVerdict::kFree);
  EXPECT_EQ(v[5], LineVerdict::kBlocked);
  EXPECT_EQ(v[6], LineVerdict::kFree);
  EXPECT_EQ(v[7], LineVerdict::kUnsure);
  EXPECT_EQ(v[8], LineVerdict::kUnsure);
}

// ExactLines tries each line only against the faces it can meet (by their
// boxes, and for planes by their equations). Its verdicts are those of
// OCCT's intersector of the whole solid on occt/ec_soapbox-A.stp along +y,
// face 12 included: a line from it crosses torus face 16 4e-6 mm outside
// that face's geometric box, and was free while the boxes left it out.
TEST(ExactLines, VerdictsAreThoseOfTheWholeSolidsIntersector) {
  const std::string path = real_part_or_empty("occt/ec_soapbox-A.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const PartData& part = loaded.solids[0];
  const RayScene scene(part.mesh);
  const AccessResult rays = classify_accessibility(part, scene, {0, 1, 0});
  ExactLines lines(part);
  IntCurvesFace_ShapeIntersector whole;
  whole.Load(brep_shape(part), 1e-7);
  const double start = LineParams{}.start_relative * part.size();
  int compared = 0, blocked_on_12 = 0, free = 0;
  for (size_t i = 0; i < rays.doubtful_samples.size(); ++i) {
    const DoubtfulSample& s = rays.doubtful_samples[i];
    if (s.both_ways || !s.exact_point || (s.face != 12 && i % 5 != 0)) continue;
    const gp_Lin line(gp_Pnt(s.point.x, s.point.y, s.point.z),
                      gp_Dir(s.direction.x, s.direction.y, s.direction.z));
    whole.Perform(line, start, 10 * part.size());
    ASSERT_TRUE(whole.IsDone());
    LineVerdict expected = LineVerdict::kFree;
    for (int k = 1; k <= whole.NbPnt(); ++k) {
      if (whole.State(k) == TopAbs_IN &&
          whole.Transition(k) != IntCurveSurface_Tangent) {
        expected = LineVerdict::kBlocked;
        break;
      }
      expected = LineVerdict::kUnsure;
    }
    const LineVerdict v = lines.verdict(s);
    EXPECT_EQ(v, expected) << "sample " << i << " of face " << s.face;
    ++compared;
    blocked_on_12 += s.face == 12 && v == LineVerdict::kBlocked;
    free += v == LineVerdict::kFree;
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(blocked_on_12, 0);
  EXPECT_GT(free, 0);
}

// A rod of radius 3 along x sunk 1 mm into a 20 x 20 x 5 block, under a lid
// at z 12..13 over x 0..10. Mesh points on chords of the rod (radius 2.99)
// start their lines from the exact surface: blocked under the lid, free
// beyond it, and undecided where the foot's normal faces away from the line
// (the rod's lower half, seen along +z).
TEST(ExactLines, AMeshPointOffACurvedFaceStartsOnItsFoot) {
  TopoDS_Shape shape = box({0, 0, 0}, {20, 20, 5});
  shape = fuse(shape, datasets::detail::cylinder({0, 10, 7}, {1, 0, 0},
                                                 {0, 0, -1}, 3, 20));
  shape = fuse(shape, box({0, 18, 0}, {10, 20, 13}));
  shape = fuse(shape, box({0, 0, 12}, {10, 20, 13}));
  const PartData part = prepare_solid(shape, 1, LoadParams{}, nullptr);
  const double a = std::acos(-1.0) / 3;  // 60 degrees from the top
  const FaceId rod = datasets::face_at_probe(
      shape, {15, 10 + 3 * std::sin(a), 7 + 3 * std::cos(a)}, 1e-6);
  ASSERT_GT(rod, 0);
  const Vec3 up{0, 0, 1};
  auto chord = [&](double x, double angle, bool free) {
    const Vec3 n{0, std::sin(angle), std::cos(angle)};
    DoubtfulSample s = sample(rod, Vec3{x, 10, 7} + n * 2.99, n, up, free);
    s.exact_point = false;
    return s;
  };
  ExactLines lines(part);
  EXPECT_EQ(lines.verdict(chord(5, a, true)), LineVerdict::kBlocked);
  EXPECT_EQ(lines.verdict(chord(15, a, false)), LineVerdict::kFree);
  EXPECT_EQ(lines.verdict(chord(15, 5 * a / 3, true)), LineVerdict::kUnsure);
  // The same points on the surface itself, as exact samples, agree.
  DoubtfulSample on = chord(5, a, true);
  on.point = Vec3{5, 10, 7} + on.normal * 3.0;
  on.exact_point = true;
  EXPECT_EQ(lines.verdict(on), LineVerdict::kBlocked);
}

// A rod along x (radius 3, axis at z 7) on a 20 x 20 x 5 block, overhanging
// it by 10 mm: its one face is dual along z. A shadow probe is a mesh point
// that the rays found free along +z. On the rod's lower half past the block
// its exact normal faces -z: there the exact path sweeps the lower piece
// along -z, and the line goes that way (by_normal), where nothing lies. A
// probe past the rod's end has no foot inside the face; its fallback, by
// the polygon's centroid, decides it instead.
TEST(ExactLines, AShadowProbeIsDecidedAsTheExactPathSeesIt) {
  TopoDS_Shape shape = box({0, 0, 0}, {20, 20, 5});
  shape = fuse(shape, datasets::detail::cylinder({0, 10, 7}, {1, 0, 0},
                                                 {0, 0, -1}, 3, 30));
  const PartData part = prepare_solid(shape, 1, LoadParams{}, nullptr);
  const FaceId rod = datasets::face_at_probe(shape, {25, 10, 10}, 1e-6);
  ASSERT_GT(rod, 0);
  const Vec3 up{0, 0, 1};
  auto probe = [&](double x, double angle) {
    const Vec3 n{0, std::sin(angle), std::cos(angle)};
    DoubtfulSample s = sample(rod, Vec3{x, 10, 7} + n * 2.99, n, up, true);
    s.exact_point = false;
    s.shadow_probe = true;
    return s;
  };
  const double below = 2.0;  // radians from the top: n.z = cos 2 < 0
  ExactLines lines(part);
  DoubtfulSample low = probe(25, below);
  EXPECT_EQ(lines.verdict(low), LineVerdict::kUnsure);
  low.by_normal = true;
  EXPECT_EQ(lines.verdict(low), LineVerdict::kFree);
  // Over the block, the lower piece's way down meets the block's top.
  DoubtfulSample over = probe(15, below);
  over.by_normal = true;
  EXPECT_EQ(lines.verdict(over), LineVerdict::kBlocked);
  // On the upper half by_normal changes nothing: free along +z.
  DoubtfulSample high = probe(25, 0.5);
  high.by_normal = true;
  EXPECT_EQ(lines.verdict(high), LineVerdict::kFree);
  // Past the rod's end (x 30): no foot inside the face.
  DoubtfulSample past = probe(31, 0.5);
  EXPECT_EQ(lines.verdict(past), LineVerdict::kUnsure);
  past.fallback =
      Vec3{25, 10, 7} + Vec3{0, std::sin(0.5), std::cos(0.5)} * 2.99;
  past.has_fallback = true;
  EXPECT_EQ(lines.verdict(past), LineVerdict::kFree);
}

// A hole across d (along x, radius 2, at z 5) through a 20 x 20 x 10 block:
// one dual cylinder face, which the exact path splits at its silhouette (z
// = 5) into a lower and an upper half, both fully inaccessible along d = z.
// A sample of the rays' perpendicular strip there, taken as perpendicular,
// ignores the hole's own wall, is not followed past it, and comes out free;
// decided by its normal's side (by_normal), as on the half it lies on, it
// meets the hole's wall: blocked.
TEST(ExactLines, AStripSampleOfADualCylinderIsDecidedAsItsPiece) {
  const TopoDS_Shape shape =
      cut(box({0, 0, 0}, {20, 20, 10}),
          datasets::detail::cylinder({-1, 10, 5}, {1, 0, 0}, {0, 0, 1}, 2, 22));
  const PartData part = prepare_solid(shape, 1, LoadParams{}, nullptr);
  const FaceId hole = datasets::face_at_probe(shape, {10, 12, 5}, 1e-6);
  ASSERT_GT(hole, 0);
  const Vec3 up{0, 0, 1};
  ExactLines lines(part);
  for (const double tilt : {-0.001, 0.001}) {
    // On the wall at y = 8 (normal towards the axis, +y), tilted off
    // perpendicular by `tilt` radians.
    const Vec3 normal{0, std::cos(tilt), -std::sin(tilt)};
    DoubtfulSample s =
        sample(hole, Vec3{10, 10, 5} - normal * 2.0, normal, up, false);
    s.both_ways = true;
    EXPECT_EQ(lines.verdict(s), LineVerdict::kFree) << tilt;
    s.by_normal = true;
    EXPECT_EQ(lines.verdict(s), LineVerdict::kBlocked) << tilt;
  }
}

// An AccessResult for the lid block where face `id` has the given class,
// reasons and doubtful samples, and every other face is sure.
AccessResult one_doubtful_face(const PartData& part, FaceId id, Access access,
                               std::vector<Reason> reasons,
                               std::vector<DoubtfulSample> samples) {
  AccessResult r;
  r.direction = {0, 0, 1};
  r.faces.resize(part.faces.size());
  for (size_t i = 0; i < r.faces.size(); ++i) {
    r.faces[i].id = static_cast<FaceId>(i + 1);
    r.faces[i].access = Access::kFullyAccessible;
  }
  FaceAccess& f = r.faces[static_cast<size_t>(id - 1)];
  f.access = access;
  f.orientation = Orientation::kPositive;
  f.ambiguous = true;
  f.ambiguity = std::move(reasons);
  r.doubtful_samples = std::move(samples);
  return r;
}

TEST(ConfirmByLines, KeepsAFaceFromTheSweepsOnlyWhenEveryLineAgrees) {
  const LidBlock b = lid_block();
  const Vec3 up{0, 0, 1};
  const ExactParams params;
  const std::vector<DoubtfulSample> under = {
      sample(b.top, {4, 5, 5}, up, up, false),
      sample(b.top, {8, 15, 5}, up, up, false)};
  struct Case {
    const char* what;
    Access access;
    std::vector<Reason> reasons;
    std::vector<DoubtfulSample> samples;
    bool confirmed;
  };
  std::vector<DoubtfulSample> one_open = under;
  one_open.push_back(sample(b.top, {15, 10, 5}, up, up, false));
  std::vector<DoubtfulSample> held_open = under;
  held_open.push_back(sample(b.top, {15, 10, 5}, up, up, false));
  held_open.back().held = true;
  // A free wire sample the blocked interior overrode (wire_only): its line
  // must be blocked, under the lid, not free in the open.
  std::vector<DoubtfulSample> wire_under = under;
  wire_under.push_back(sample(b.top, {9.99, 10, 5}, up, up, true));
  wire_under.back().overridden = true;
  std::vector<DoubtfulSample> wire_open = under;
  wire_open.push_back(sample(b.top, {15, 10, 5}, up, up, true));
  wire_open.back().overridden = true;
  std::vector<DoubtfulSample> held_under = under;
  held_under.push_back(sample(b.top, {5, 10, 5}, up, up, false));
  held_under.back().held = true;
  const std::vector<Case> cases = {
      {"blocked as the rays say",
       Access::kFullyInaccessible,
       {Reason::kNearHit, Reason::kInsideHit},
       under,
       true},
      {"a sample the rays block is free",
       Access::kFullyInaccessible,
       {Reason::kNearHit},
       one_open,
       false},
      {"a held sample of a blocked face is free",
       Access::kFullyInaccessible,
       {Reason::kInsideHit},
       held_open,
       false},
      {"a held sample of a blocked face is blocked",
       Access::kFullyInaccessible,
       {Reason::kInsideHit},
       held_under,
       true},
      {"near perpendicular: its samples in the band are blocked",
       Access::kFullyInaccessible,
       {Reason::kNearPerpendicular},
       under,
       true},
      {"wire only: the overridden free wire sample is blocked",
       Access::kFullyInaccessible,
       {Reason::kWireOnly},
       wire_under,
       true},
      {"wire only: the overridden free wire sample is free",
       Access::kFullyInaccessible,
       {Reason::kWireOnly, Reason::kNearHit},
       wire_open,
       false},
      {"wire only on a partial face: no line settles it",
       Access::kPartiallyAccessible,
       {Reason::kWireOnly},
       wire_under,
       false},
      {"wire strip: no line settles it",
       Access::kFullyInaccessible,
       {Reason::kWireOnly, Reason::kWireStrip},
       wire_under,
       false},
      {"few samples: the free samples taken as none are blocked",
       Access::kFullyInaccessible,
       {Reason::kNearHit, Reason::kFewSamples},
       wire_under,
       true},
      {"few samples: a free sample taken as none is free",
       Access::kFullyInaccessible,
       {Reason::kFewSamples},
       wire_open,
       false},
      {"few samples on a partial face: no line settles it",
       Access::kPartiallyAccessible,
       {Reason::kNearHit, Reason::kFewSamples},
       under,
       false},
      {"a reason no line can settle",
       Access::kFullyInaccessible,
       {Reason::kNearHit, Reason::kBesideUnsampledPiece},
       under,
       false},
      {"no doubtful sample recorded",
       Access::kFullyInaccessible,
       {Reason::kNearHit},
       {},
       false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    AccessResult r =
        one_doubtful_face(b.part, b.top, c.access, c.reasons, c.samples);
    const FaceAccess& f = r.faces[static_cast<size_t>(b.top - 1)];
    ASSERT_TRUE(hybrid_sends(f));
    ExactStats stats;
    confirm_by_lines(b.part, r, params, stats);
    EXPECT_EQ(f.lines_confirmed > 0, c.confirmed);
    EXPECT_EQ(hybrid_sends(f), !c.confirmed);
    EXPECT_EQ(stats.lines_confirmed, c.confirmed ? 1 : 0);
    if (c.confirmed) {
      EXPECT_EQ(f.lines_confirmed, static_cast<int>(c.samples.size()));
    }
    // The classes stay the rays'.
    EXPECT_EQ(f.access, c.access);
  }
  // Off, nothing is confirmed.
  ExactParams off;
  off.confirm_by_lines = false;
  AccessResult r = one_doubtful_face(b.part, b.top, Access::kFullyInaccessible,
                                     {Reason::kNearHit}, under);
  ExactStats stats;
  confirm_by_lines(b.part, r, off, stats);
  EXPECT_EQ(r.faces[static_cast<size_t>(b.top - 1)].lines_confirmed, 0);
}

// A free line on a face the rays find fully inaccessible sends the face
// only where a line beside it (free_line_spread_relative x the diagonal
// away, on the face) is free too. On the lid block's top, just past the
// lid's end (x = 10), the line is free and so is the one 3 um farther out:
// the top is partial, and goes to the sweeps. (Where every line around is
// blocked, or leaves the face, the free one stands alone: real parts below.)
TEST(ConfirmByLines, AFreeLineBesideFreeOnesSendsTheFace) {
  const LidBlock b = lid_block();
  const Vec3 up{0, 0, 1};
  const double x = 10 + 1e-6 * b.part.size();
  ExactLines lines(b.part);
  DoubtfulSample inside = sample(b.top, {x, 10, 5}, up, up, false);
  ASSERT_EQ(lines.verdict(inside), LineVerdict::kFree);
  inside.point.x -= 1e-4 * b.part.size();
  ASSERT_EQ(lines.verdict(inside), LineVerdict::kBlocked);
  for (const double spread : {1e-4, 0.0}) {
    SCOPED_TRACE("spread " + std::to_string(spread));
    AccessResult r = one_doubtful_face(
        b.part, b.top, Access::kFullyInaccessible, {Reason::kNearHit},
        {sample(b.top, {x, 10, 5}, up, up, false)});
    ExactParams params;
    params.free_line_spread_relative = spread;
    ExactStats stats;
    confirm_by_lines(b.part, r, params, stats);
    const FaceAccess& f = r.faces[static_cast<size_t>(b.top - 1)];
    EXPECT_EQ(f.lines_confirmed, 0);
    EXPECT_TRUE(hybrid_sends(f));
    EXPECT_EQ(stats.lines_free_alone, 0);
  }
}

// MagJack along +x, faces 346 and 354: walls of a slot whose edge lies on
// the part's side plane (face 189, y = 17.3). A wire sample's ray once ran
// free along face 189 (wire_only), and only the free line beside it kept the
// faces from the sweeps. From the one ray-origin rule's starts (the jitter
// at most a quarter of a sample's distance to the face's boundary) every ray
// is blocked: the faces are fully inaccessible with no doubt to send, as
// exact finds them.
TEST(ConfirmByLines, WireSamplesAlongASidePlaneAreBlockedLikeTheirFace) {
  const std::string path = real_part_or_empty("sparkfun/MagJack_PoE_RJ45.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const PartData& part = loaded.solids[0];
  const Vec3 d{1, 0, 0};
  const RayScene scene(part.mesh);
  const AccessResult access = classify_accessibility(part, scene, d);
  for (const FaceId id : {346, 354}) {
    SCOPED_TRACE("face " + std::to_string(id));
    const FaceAccess& f = access.faces[id - 1];
    EXPECT_EQ(f.access, Access::kFullyInaccessible);
    EXPECT_FALSE(has_reason(f, Reason::kWireOnly));
    EXPECT_FALSE(hybrid_sends(f));
    const ExactFaceResult e = exact_face_access(part, id, d, patient_exact());
    ASSERT_FALSE(e.failed || e.timed_out);
    EXPECT_EQ(e.access, Access::kFullyInaccessible);
  }
}

// On the 2x20 socket along +y, face 27 of the second solid (a pin's
// underside by its shoulder): some of its rays once ran free past the
// shoulder (few_samples, settled by lines). From the one ray-origin rule's
// starts every ray is blocked: fully inaccessible, as exact finds it, with
// no few_samples doubt.
TEST(ConfirmByLines, APinUndersideByItsShoulderIsBlockedByEveryRay) {
  const std::string path =
      real_part_or_empty("sparkfun/2x20_P2.54mm_Socket_SMD_RA.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_GE(loaded.solids.size(), 2u);
  const PartData& part = loaded.solids[1];
  ASSERT_EQ(part.solid_index, 2);
  const Vec3 d{0, 1, 0};
  const FaceId id = 27;
  const RayScene scene(part.mesh);
  const AccessResult access = classify_accessibility(part, scene, d);
  const FaceAccess& f = access.faces[id - 1];
  EXPECT_EQ(f.access, Access::kFullyInaccessible);
  EXPECT_FALSE(has_reason(f, Reason::kFewSamples));
  const ExactFaceResult e = exact_face_access(part, id, d, patient_exact());
  ASSERT_FALSE(e.failed || e.timed_out);
  EXPECT_EQ(e.access, Access::kFullyInaccessible);
}

// A partial face is partial whatever its doubts say once lines find two
// free and two blocked points on it: its witnesses settle it, also for a
// reason no line could settle (few_samples), and only when both sides hold.
TEST(ConfirmByLines, APartialFaceIsKeptByWitnessesOfBothSides) {
  const LidBlock b = lid_block();
  const Vec3 up{0, 0, 1};
  auto witness = [&](Vec3 p, bool free) {
    DoubtfulSample s = sample(b.top, p, up, up, free);
    s.doubt = false;
    s.witness = true;
    return s;
  };
  // Under the lid (x 2..10) and in the open.
  const std::vector<DoubtfulSample> both = {
      witness({4, 5, 5}, false), witness({15, 5, 5}, true),
      witness({8, 15, 5}, false), witness({18, 15, 5}, true)};
  std::vector<DoubtfulSample> one_free_wrong = both;
  one_free_wrong[3] = witness({6, 15, 5}, true);  // under the lid
  struct Case {
    const char* what;
    Access access;
    std::vector<DoubtfulSample> samples;
    int witness_lines;
    bool confirmed;
  };
  const std::vector<Case> cases = {
      {"two lines agree on each side", Access::kPartiallyAccessible, both, 2,
       true},
      {"a free witness is blocked", Access::kPartiallyAccessible,
       one_free_wrong, 2, false},
      {"one line a side asked", Access::kPartiallyAccessible, one_free_wrong, 1,
       true},
      {"no witnesses asked", Access::kPartiallyAccessible, both, 0, false},
      {"not a partial face", Access::kFullyInaccessible, both, 2, false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    AccessResult r =
        one_doubtful_face(b.part, b.top, c.access,
                          {Reason::kNearHit, Reason::kFewSamples}, c.samples);
    const FaceAccess& f = r.faces[static_cast<size_t>(b.top - 1)];
    ASSERT_TRUE(hybrid_sends(f));
    ExactParams params;
    params.witness_lines = c.witness_lines;
    ExactStats stats;
    confirm_by_lines(b.part, r, params, stats);
    EXPECT_EQ(f.lines_confirmed > 0, c.confirmed);
    EXPECT_EQ(hybrid_sends(f), !c.confirmed);
    EXPECT_EQ(stats.witnesses_confirmed, c.confirmed ? 1 : 0);
    EXPECT_EQ(f.access, c.access);
  }
}

// sparkfun/Screw_Terminal_3.5mm_2P_Black.step along +x: of the 22 faces
// the rays leave ambiguous, 16 are so only for doubts about single samples
// that exact lines confirm, and hybrid keeps them from the sweeps. Exact
// gives each of them the rays' class.
TEST(ConfirmByLines, ConfirmedFacesOfARealPartHaveExactsClass) {
  const std::string path =
      real_part_or_empty("sparkfun/Screw_Terminal_3.5mm_2P_Black.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const PartData& part = loaded.solids[0];
  const Vec3 d{1, 0, 0};
  AnalyzeParams p;
  p.recognize_features = false;
  p.mode = Mode::kHybrid;
  p.exact = patient_exact();
  const SolidReport hybrid = analyze_solid(part, d, p);
  int confirmed = 0, resolved = 0;
  ExactAnalyzer exact(part, d, patient_exact());
  for (const FaceAccess& f : hybrid.access.faces) {
    if (f.lines_confirmed == 0) continue;
    ++confirmed;
    SCOPED_TRACE("face " + std::to_string(f.id));
    EXPECT_EQ(f.source, "rays");
    // (Face 51, a plane of 0.05 mm2, has no point OCCT classifies inside.)
    const ExactFaceResult e = exact.face(f.id);
    if (e.failed || e.timed_out) continue;
    ++resolved;
    EXPECT_EQ(e.access, f.access);
  }
  EXPECT_GE(resolved, 10);
  EXPECT_EQ(hybrid.exact.lines_confirmed, confirmed);
}

// Two kinds of doubtful sample lines now settle, on real parts, each on a
// face the rays find fully inaccessible and exact agrees with:
// - sparkfun/Tactal_Switch_THRU along +x, face 88 (a dual B-spline,
//   near_hit and near_perpendicular): its doubtful samples include mesh
//   points of a region no sample reached, whose lines start on their feet on
//   the exact surface (before, such lines were unsure and the face was
//   sent);
// - occt/Bottom.brep along +y, face 289 (a cylinder of 62 mm2,
//   offset_sensitive and wire_only): the free wire samples its blocked
//   interior overrode, whose lines are blocked. (Face 160, a small B-spline
//   that was the case here, has its wire samples blocked by the rays since
//   they are also cast from the samples' own points.)
TEST(ConfirmByLines, MeshPointsAndOverriddenWireSamplesSettleRealFaces) {
  struct Case {
    const char* part;
    Vec3 d;
    FaceId face;
    Reason reason;
  };
  for (const Case& c :
       {Case{"sparkfun/Tactal_Switch_THRU_12mmx12mmx8mm_Black.stp",
             {1, 0, 0},
             88,
             Reason::kNearPerpendicular},
        Case{"occt/Bottom.brep", {0, 1, 0}, 289, Reason::kWireOnly}}) {
    SCOPED_TRACE(std::string(c.part) + " face " + std::to_string(c.face));
    const std::string path = real_part_or_empty(c.part);
    if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
    const LoadResult loaded = load_part(path);
    ASSERT_FALSE(loaded.solids.empty());
    const PartData& part = loaded.solids[0];
    const RayScene scene(part.mesh);
    AccessResult rays = classify_accessibility(part, scene, c.d);
    const FaceAccess& f = rays.faces.at(static_cast<size_t>(c.face - 1));
    ASSERT_EQ(f.access, Access::kFullyInaccessible);
    EXPECT_TRUE(has_reason(f, c.reason));
    int mesh_points = 0, overridden = 0;
    for (const DoubtfulSample& s : rays.doubtful_samples) {
      if (s.face != c.face) continue;
      mesh_points += !s.exact_point;
      overridden += s.overridden;
    }
    EXPECT_GT(c.reason == Reason::kWireOnly ? overridden : mesh_points, 0);
    ASSERT_TRUE(hybrid_sends(f));
    ExactStats stats;
    confirm_by_lines(part, rays, patient_exact(), stats);
    EXPECT_GT(f.lines_confirmed, 0);
    EXPECT_FALSE(hybrid_sends(f));
    const ExactFaceResult e =
        exact_face_access(part, c.face, c.d, patient_exact());
    ASSERT_FALSE(e.failed || e.timed_out);
    EXPECT_EQ(e.access, Access::kFullyInaccessible);
  }
}

// occt/r103ec.stp along +x, faces 47, 55, 56, 61 and 66 (tori in holes'
// rims): the rays find each partial, its free side the smaller, of samples
// near the part's top. Every line from the free samples is blocked, so each
// is fully inaccessible by the lines (lines_blocked), of the type its
// sweeps give were those samples blocked (type_if_blocked). Those sweeps'
// columns are the face's; the silhouette strip's few ones, all free, run
// straight out and tell no type, and the face is type 1: kept from the
// sweeps. Exact finds each fully inaccessible, of type 1. (The strip's
// sweep gave type 2 before, and all five went to the sweeps for Eq. 2.)
TEST(ConfirmByLines, APartialFaceWhoseFreeSamplesLinesBlockIsType1) {
  const std::string path = real_part_or_empty("occt/r103ec.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const PartData& part = loaded.solids[0];
  const Vec3 d{1, 0, 0};
  AnalyzeParams p;
  p.recognize_features = false;
  p.mode = Mode::kFast;
  const SolidReport fast = analyze_solid(part, d, p);
  p.mode = Mode::kHybrid;
  p.exact = patient_exact();
  const SolidReport hybrid = analyze_solid(part, d, p);
  for (const FaceId id : {47, 55, 56, 61, 66}) {
    SCOPED_TRACE("face " + std::to_string(id));
    const FaceAccess& rays = fast.access.faces[id - 1];
    ASSERT_EQ(rays.access, Access::kPartiallyAccessible);
    EXPECT_EQ(rays.type_if_blocked, 1);
    const FaceAccess& h = hybrid.access.faces[id - 1];
    EXPECT_TRUE(has_reason(h, Reason::kLinesBlocked));
    EXPECT_GT(h.lines_confirmed, 0);
    EXPECT_EQ(h.source, "rays");
    EXPECT_EQ(h.access, Access::kFullyInaccessible);
    EXPECT_EQ(h.inaccessible_type, 1);
    const ExactFaceResult e = exact_face_access(part, id, d, patient_exact());
    ASSERT_FALSE(e.failed || e.timed_out);
    EXPECT_EQ(e.access, Access::kFullyInaccessible);
    EXPECT_EQ(e.inaccessible_type, 1);
  }
}

// On occt/r0901_ec.stp along +y, eight dual cylinders and spheres are fully
// inaccessible by the rays, with doubts about samples of their
// perpendicular strips. Lines from those, decided as the halves they lie on
// (DoubtfulSample::by_normal), agree with the rays and keep the faces from
// the sweeps; exact finds them fully inaccessible. As perpendicular
// samples, their lines came out free and all eight were sent.
TEST(ConfirmByLines, StripSamplesOfDualCylindersAndSpheresConfirmThem) {
  const std::string path = real_part_or_empty("occt/r0901_ec.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const PartData& part = loaded.solids[0];
  const Vec3 d{0, 1, 0};
  AnalyzeParams p;
  p.recognize_features = false;
  p.mode = Mode::kFast;
  SolidReport fast = analyze_solid(part, d, p);
  ExactStats stats;
  confirm_by_lines(part, fast.access, patient_exact(), stats);
  for (const FaceId id : {145, 150, 157, 186, 197, 267, 322, 368}) {
    SCOPED_TRACE("face " + std::to_string(id));
    const FaceAccess& f = fast.access.faces[static_cast<size_t>(id - 1)];
    EXPECT_EQ(f.orientation, Orientation::kDual);
    EXPECT_EQ(f.access, Access::kFullyInaccessible);
    EXPECT_GT(f.lines_confirmed, 0);
    EXPECT_FALSE(hybrid_sends(f));
  }
  // Exact agrees, on the smallest three (a few tenths of a second each).
  ExactAnalyzer exact(part, d, patient_exact());
  for (const FaceId id : {157, 186, 322}) {
    const ExactFaceResult e = exact.face(id);
    ASSERT_FALSE(e.failed || e.timed_out) << id;
    EXPECT_EQ(e.access, Access::kFullyInaccessible) << id;
  }
}

// The same for dual B-spline faces, which the exact path splits
// numerically into directed pieces. On occt/Bottom.brep along +x, four small
// fillet patches are partial by the rays only through their perpendicular
// strips, whose samples are free either way. Decided as the pieces they lie
// on, every free sample's line is blocked: the faces are fully
// inaccessible (lines_blocked, type 1) and kept from the sweeps; exact
// agrees. Both ways, their lines came out free and all four were sent.
TEST(ConfirmByLines, StripSamplesOfDualBSplinesAreDecidedAsTheirPieces) {
  const std::string path = real_part_or_empty("occt/Bottom.brep");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const PartData& part = loaded.solids[0];
  const Vec3 d{1, 0, 0};
  const RayScene scene(part.mesh);
  AccessResult access = classify_accessibility(part, scene, d);
  const std::vector<FaceId> ids = {4, 8, 163, 173};
  for (const FaceId id : ids) {
    const FaceAccess& f = access.faces[static_cast<size_t>(id - 1)];
    ASSERT_EQ(f.surface, SurfaceType::kBSpline) << id;
    ASSERT_EQ(f.orientation, Orientation::kDual) << id;
    ASSERT_EQ(f.access, Access::kPartiallyAccessible) << id;
    ASSERT_LT(f.accessible_fraction, 0.05) << id;
  }
  ExactStats stats;
  confirm_by_lines(part, access, patient_exact(), stats);
  for (const FaceId id : ids) {
    SCOPED_TRACE("face " + std::to_string(id));
    const FaceAccess& f = access.faces[static_cast<size_t>(id - 1)];
    EXPECT_EQ(f.access, Access::kFullyInaccessible);
    EXPECT_TRUE(has_reason(f, Reason::kLinesBlocked));
    EXPECT_EQ(f.inaccessible_type, 1);
    EXPECT_FALSE(hybrid_sends(f));
  }
  ExactAnalyzer exact(part, d, patient_exact());
  for (const FaceId id : {163, 173}) {
    const ExactFaceResult e = exact.face(id);
    ASSERT_FALSE(e.failed || e.timed_out) << id;
    EXPECT_EQ(e.access, Access::kFullyInaccessible) << id;
  }
}

}  // namespace
}  // namespace demold
