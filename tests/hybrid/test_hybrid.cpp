// Hybrid mode equals the exact path where the rays cannot see (a shadow
// thinner than the sampling), fast and exact agree on the labelled parts,
// and the CLI's --mode and compare work end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "brep/prepare.hpp"
#include "demold/accessibility.hpp"
#include "demold/analyze.hpp"
#include "demold/compare.hpp"
#include "demold/hybrid.hpp"
#include "demold/projected_faces.hpp"
#include "demold/rays.hpp"
#include "exact_real_parts.hpp"
#include "labelled_parts.hpp"

namespace demold {
namespace {

namespace fs = std::filesystem;

TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1,
                 double z1) {
  return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

// A 20 x 20 x 5 block with a bridge over its top face: two pillars and a
// beam 0.01 mm wide, whose shadow on the top face (10 x 0.01 mm) is far
// below the ray sampling.
TopoDS_Shape thin_bridge() {
  TopoDS_Shape s = box(0, 0, 0, 20, 20, 5);
  s = BRepAlgoAPI_Fuse(s, box(4, 10, 5, 5, 10.01, 9)).Shape();
  s = BRepAlgoAPI_Fuse(s, box(15, 10, 5, 16, 10.01, 9)).Shape();
  s = BRepAlgoAPI_Fuse(s, box(4, 10, 8, 16, 10.01, 9)).Shape();
  return s;
}

// `shape` prepared as one solid with `samples` interior ray samples.
PartData prepare_with_samples(const TopoDS_Shape& shape, int samples) {
  LoadParams load;
  load.samples_per_solid = samples;
  return prepare_solid(shape, 1, load, nullptr);
}

// The part along d in each mode, without features.
struct ThreeModes {
  SolidReport fast, hybrid, exact;
};
ThreeModes analyze_three_ways(const PartData& part, const Vec3& d) {
  AnalyzeParams p;
  p.recognize_features = false;
  ThreeModes out;
  for (const auto& [mode, report] :
       {std::pair{Mode::kFast, &out.fast}, std::pair{Mode::kHybrid, &out.hybrid},
        std::pair{Mode::kExact, &out.exact}}) {
    p.mode = mode;
    *report = analyze_solid(part, d, p);
  }
  return out;
}

TEST(Hybrid, EqualsExactUnderAShadowThinnerThanTheSampling) {
  const TopoDS_Shape shape = thin_bridge();
  const PartData part = prepare_with_samples(shape, 2000);
  const Vec3 d{0, 0, 1};
  // The top face of the block: the largest positive face.
  FaceId top = 0;
  for (const FaceData& f : part.faces)
    if (f.bbox.hi.z < 5.001 && f.bbox.lo.z > 4.999 &&
        (top == 0 || f.area > part.face(top).area))
      top = f.id;
  ASSERT_GT(top, 0);
  const auto [fast, hybrid, exact] = analyze_three_ways(part, d);
  const FaceAccess& e = exact.access.faces[top - 1];
  EXPECT_EQ(e.source, "exact");
  EXPECT_EQ(e.access, Access::kPartiallyAccessible);
  EXPECT_NEAR(e.accessible_fraction, 1.0 - 0.1 / e.area, 1e-4);
  // The rays miss the shadow; hybrid sends the face anyway.
  EXPECT_EQ(fast.access.faces[top - 1].access, Access::kFullyAccessible);
  const FaceAccess& h = hybrid.access.faces[top - 1];
  EXPECT_EQ(h.source, "exact");
  EXPECT_TRUE(has_reason(h, Reason::kThinOccluder));
  for (size_t i = 0; i < exact.access.faces.size(); ++i) {
    SCOPED_TRACE("face " + std::to_string(i + 1));
    EXPECT_EQ(hybrid.access.faces[i].access, exact.access.faces[i].access);
  }
}

// The same beam beside the block instead of over it: a 20 x 20 x 5 block
// on a 30 x 20 x 2 plate, the beam (0.01 mm wide, underside at z = 8) from a
// pillar on the block's edge (x 19..20) to one at the plate's end
// (x 29..30). The beam's underside hangs over the plate's top (x 20..30),
// and its box ends at x = 20, where the block's top ends too.
TopoDS_Shape beam_beside_block() {
  TopoDS_Shape s = box(0, 0, 0, 30, 20, 2);
  s = BRepAlgoAPI_Fuse(s, box(0, 0, 0, 20, 20, 5)).Shape();
  s = BRepAlgoAPI_Fuse(s, box(19, 10, 5, 20, 10.01, 9)).Shape();
  s = BRepAlgoAPI_Fuse(s, box(29, 10, 2, 30, 10.01, 9)).Shape();
  s = BRepAlgoAPI_Fuse(s, box(19, 10, 8, 30, 10.01, 9)).Shape();
  return s;
}

// A thin face whose box only touches a face's, seen along d, casts no
// shadow on it: the block's top is not sent for the beam (it was, when
// boxes decided), the plate's top under the beam is, and hybrid equals
// exact on both.
TEST(Hybrid, ThinOccluderOnlyWhereItsTrianglesHangOverTheFace) {
  const TopoDS_Shape shape = beam_beside_block();
  const PartData part = prepare_with_samples(shape, 2000);
  const Vec3 d{0, 0, 1};
  const FaceId block_top = datasets::face_at_probe(shape, {5, 5, 5}, 1e-3);
  const FaceId plate_top = datasets::face_at_probe(shape, {25, 5, 2}, 1e-3);
  ASSERT_GT(block_top, 0);
  ASSERT_GT(plate_top, 0);
  const auto [fast, hybrid, exact] = analyze_three_ways(part, d);
  ASSERT_EQ(fast.access.faces[block_top - 1].access, Access::kFullyAccessible);
  ASSERT_EQ(fast.access.faces[plate_top - 1].access, Access::kFullyAccessible);
  AccessResult marked = fast.access;
  mark_thin_occluders(part, marked);
  auto has_thin = [](const FaceAccess& f) {
    return has_reason(f, Reason::kThinOccluder);
  };
  EXPECT_FALSE(has_thin(marked.faces[block_top - 1]));
  EXPECT_TRUE(has_thin(marked.faces[plate_top - 1]));

  EXPECT_EQ(exact.access.faces[block_top - 1].access, Access::kFullyAccessible);
  EXPECT_EQ(exact.access.faces[plate_top - 1].access,
            Access::kPartiallyAccessible);
  EXPECT_EQ(hybrid.access.faces[block_top - 1].source, "rays");
  for (const FaceId id : {block_top, plate_top})
    EXPECT_EQ(hybrid.access.faces[id - 1].access,
              exact.access.faces[id - 1].access)
        << "face " << id;
}

// The thin bridge's beam over the block's top: its shadow probes lie on the
// top (z = 5) under the beam's footprint (x 4..16, y 10..10.01), at most as
// many as asked; the beam lies behind the top along -z, so none that way.
// Their exact lines are blocked, and hybrid still sends the top.
TEST(Hybrid, ShadowProbesLieUnderTheThinFace) {
  const TopoDS_Shape shape = thin_bridge();
  const PartData part = prepare_with_samples(shape, 2000);
  const Vec3 d{0, 0, 1};
  const FaceId top = datasets::face_at_probe(shape, {10, 5, 5}, 1e-3);
  const FaceId beam = datasets::face_at_probe(shape, {10, 10.005, 8}, 1e-3);
  ASSERT_GT(top, 0);
  ASSERT_GT(beam, 0);
  ProjectedFaces projected(part, d);
  const double depth = 1e-7 * part.scale();
  const double deflection = part.deflection_or_default();
  const std::vector<Vec3> at =
      projected.shadow_points(top, beam, depth, +1, deflection, 8);
  ASSERT_FALSE(at.empty());
  EXPECT_LE(at.size(), 8u);
  for (const Vec3& p : at) {
    EXPECT_NEAR(p.z, 5.0, 1e-6);
    EXPECT_GE(p.x, 4.0);
    EXPECT_LE(p.x, 16.0);
    EXPECT_GE(p.y, 10.0);
    EXPECT_LE(p.y, 10.01);
  }
  EXPECT_EQ(projected.shadow_points(top, beam, depth, +1, deflection, 1).size(),
            1u);
  EXPECT_TRUE(
      projected.shadow_points(top, beam, depth, -1, deflection, 8).empty());

  AnalyzeParams fast;
  fast.mode = Mode::kFast;
  fast.recognize_features = false;
  AccessResult marked = analyze_solid(part, d, fast).access;
  ASSERT_EQ(marked.faces[top - 1].access, Access::kFullyAccessible);
  mark_thin_occluders(part, marked);
  int probes = 0;
  ExactLines lines(part);
  for (const DoubtfulSample& q : marked.doubtful_samples) {
    if (!q.shadow_probe) continue;
    EXPECT_EQ(q.face, top);
    EXPECT_EQ(q.hit[0], beam);
    EXPECT_EQ(lines.verdict(q), LineVerdict::kBlocked);
    ++probes;
  }
  EXPECT_GT(probes, 0);
  EXPECT_LE(probes, 32);
}

// A ramp (z from 5 at x = 0 to 10 at x = 10, 20 mm along y) over a slot
// 0.2 mm wide through the block (narrower than the ramp's sample spacing),
// whose ceiling (z = 8, at x 8..8.2) lies over 1 mm under the ramp: seen
// along +z its triangles overlap the ramp's, and
// it rises above the ramp's lowest point, so the ramp is marked
// thin_occluder. The shadow is not real: the exact lines from the ramp's
// shadow probes come out free, and hybrid keeps the rays' fully accessible
// without the sweeps (it sent the ramp before), as exact finds it.
TopoDS_Shape ramp_over_a_slot() {
  BRepBuilderAPI_MakePolygon outline;
  outline.Add(gp_Pnt(0, 0, 0));
  outline.Add(gp_Pnt(10, 0, 0));
  outline.Add(gp_Pnt(10, 0, 10));
  outline.Add(gp_Pnt(0, 0, 5));
  outline.Close();
  const TopoDS_Shape ramp =
      BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(outline.Wire()).Face(),
                            gp_Vec(0, 20, 0))
          .Shape();
  return BRepAlgoAPI_Cut(ramp, box(8, -1, 6, 8.2, 21, 8)).Shape();
}

TEST(Hybrid, LinesClearAThinFaceThatIsNoShadow) {
  const TopoDS_Shape shape = ramp_over_a_slot();
  const PartData part = prepare_with_samples(shape, 2000);
  const Vec3 d{0, 0, 1};
  const FaceId ramp = datasets::face_at_probe(shape, {2, 10, 6}, 1e-3);
  ASSERT_GT(ramp, 0);
  const auto [fast, hybrid, exact] = analyze_three_ways(part, d);
  ASSERT_EQ(fast.access.faces[ramp - 1].access, Access::kFullyAccessible);
  const FaceAccess& h = hybrid.access.faces[ramp - 1];
  EXPECT_TRUE(has_reason(h, Reason::kThinOccluder));
  EXPECT_EQ(h.source, "rays");
  EXPECT_GT(h.lines_confirmed, 0);
  EXPECT_EQ(exact.access.faces[ramp - 1].source, "exact");
  EXPECT_EQ(h.access, exact.access.faces[ramp - 1].access);
  for (size_t i = 0; i < exact.access.faces.size(); ++i) {
    SCOPED_TRACE("face " + std::to_string(i + 1));
    EXPECT_EQ(hybrid.access.faces[i].access, exact.access.faces[i].access);
  }
}

// On occt/r0901_ec.stp along +y, thin faces overlap faces 128, 203 and 298
// seen along d (fully accessible, 596 to 1 308 mm2); exact finds all three
// fully accessible, and the lines from their shadow probes come out free:
// hybrid no longer sends them. Face 45 is partially accessible by exact (a
// shadow 0.04 mm wide along an edge, cast by a torus 10 mm away, that the
// rays miss): lines from its probes are blocked, and it is still sent.
TEST(Hybrid, ShadowProbesSettleThinOccludersOfARealPart) {
  const std::string path = real_part_or_empty("occt/r0901_ec.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const PartData& part = loaded.solids[0];
  const Vec3 d{0, 1, 0};
  const RayScene scene(part.mesh);
  AccessResult access = classify_accessibility(part, scene, d);
  mark_thin_occluders(part, access);
  ExactStats stats;
  confirm_by_lines(part, access, patient_exact(), stats);
  // 181 and 338 are dual: some of their probes lie where the exact normal
  // faces -y, and are decided along -y, as the exact path sweeps them.
  for (const FaceId id : {128, 181, 203, 298, 338}) {
    const FaceAccess& f = access.faces[id - 1];
    SCOPED_TRACE("face " + std::to_string(id));
    EXPECT_EQ(f.access, Access::kFullyAccessible);
    EXPECT_TRUE(has_reason(f, Reason::kThinOccluder));
    EXPECT_GT(f.lines_confirmed, 0);
    EXPECT_FALSE(hybrid_sends(f));
  }
  const FaceAccess& f45 = access.faces[45 - 1];
  EXPECT_TRUE(has_reason(f45, Reason::kThinOccluder));
  EXPECT_EQ(f45.lines_confirmed, 0);
  EXPECT_TRUE(hybrid_sends(f45));
}

// Two upright cylinders of radius 10 and height 20, 19 mm apart, fused: where
// their walls meet, the gap between them closes at 36 degrees.
TopoDS_Shape two_bosses() {
  const gp_Dir z(0, 0, 1);
  return BRepAlgoAPI_Fuse(
             BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), z), 10, 20)
                 .Shape(),
             BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(19, 0, 0), z), 10, 20)
                 .Shape())
      .Shape();
}

// Along z both walls are open at both ends: fully accessible. Their rays
// start 1.5 mm out (a large offset, to make the case common): near the
// closing gap that is inside the other boss, and such rays say nothing of
// the wall. Cast again from closer, or held back, they leave both walls
// fully accessible, as exact finds them, and mark them inside_hit. Counted
// as blocked, they made the walls partially accessible.
TEST(Fast, RaysThatStartInsideTheNextWallDoNotBlockAFace) {
  const TopoDS_Shape shape = two_bosses();
  const PartData part = prepare_with_samples(shape, 4000);
  const Vec3 d{0, 0, 1};
  const FaceId wall_a = datasets::face_at_probe(shape, {-10, 0, 10}, 1e-3);
  const FaceId wall_b = datasets::face_at_probe(shape, {29, 0, 10}, 1e-3);
  ASSERT_GT(wall_a, 0);
  ASSERT_GT(wall_b, 0);
  AccessParams access;
  access.perpendicular_offset_relative = 1.5 / part.size();
  RayScene scene(part.mesh);
  const AccessResult fast = classify_accessibility(part, scene, d, access);
  AnalyzeParams p;
  p.recognize_features = false;
  p.mode = Mode::kExact;
  const SolidReport exact = analyze_solid(part, d, p);
  for (const FaceId id : {wall_a, wall_b}) {
    const FaceAccess& f = fast.faces[id - 1];
    EXPECT_EQ(f.orientation, Orientation::kPerpendicular) << id;
    EXPECT_EQ(exact.access.faces[id - 1].access, Access::kFullyAccessible)
        << id;
    EXPECT_EQ(f.access, Access::kFullyAccessible) << id;
    EXPECT_TRUE(has_reason(f, Reason::kInsideHit)) << id;
  }
}

// inside_hit alone does not send a face the rays find fully accessible
// (its other samples are all free); on any other face, or beside another
// reason, it does.
TEST(Hybrid, InsideHitAloneSendsOnlyFacesNotFullyAccessible) {
  auto face = [](Access access, std::vector<Reason> why) {
    FaceAccess f;
    f.access = access;
    f.ambiguity = std::move(why);
    f.ambiguous = !f.ambiguity.empty();
    return f;
  };
  EXPECT_FALSE(
      hybrid_sends(face(Access::kFullyAccessible, {Reason::kInsideHit})));
  EXPECT_FALSE(hybrid_sends(face(Access::kFullyAccessible,
                                 {Reason::kInsideHit, Reason::kSmallFace})));
  EXPECT_TRUE(hybrid_sends(
      face(Access::kFullyAccessible, {Reason::kInsideHit, Reason::kNearHit})));
  EXPECT_TRUE(
      hybrid_sends(face(Access::kPartiallyAccessible, {Reason::kInsideHit})));
  EXPECT_TRUE(
      hybrid_sends(face(Access::kFullyInaccessible, {Reason::kInsideHit})));
  EXPECT_TRUE(
      hybrid_sends(face(Access::kFullyAccessible, {Reason::kThinOccluder})));
}

// occt/trj10_b2-oc-214.stp along +z: face 128, a horizontal cylinder,
// meets face 168, an upright one (radius 28). By their common edge the
// offset puts the origins of 128's rays inside 168's exact surface but
// outside its chords, and the rays ran down along 168's facets until one,
// tilted by the triangulation, stopped them at a grazing angle, 10-18 mm
// down: 0.1 % of 128 came out blocked. Cast again from closer they pass, as
// every OCCT line does: fully accessible, as exact finds it, and still
// sent (grazing_hit).
TEST(Fast, RaysThatGrazeTheNextWallAreCastAgainFromCloser) {
  const std::string path = real_part_or_empty("occt/trj10_b2-oc-214.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const PartData& part = loaded.solids[0];
  const Vec3 d{0, 0, 1};
  const RayScene scene(part.mesh);
  const AccessResult rays = classify_accessibility(part, scene, d);
  const FaceAccess& f = rays.faces[128 - 1];
  EXPECT_EQ(f.access, Access::kFullyAccessible);
  EXPECT_TRUE(has_reason(f, Reason::kGrazingHit));
  EXPECT_TRUE(hybrid_sends(f));
  const ExactParams params = patient_exact();
  const ExactFaceResult e = exact_face_access(part, 128, d, params);
  ASSERT_FALSE(e.failed || e.timed_out) << e.error;
  EXPECT_EQ(e.access, Access::kFullyAccessible);
}

// Rays from curved faces start half a deflection off them. From two
// deflections, the rays of a fillet's top rose over a blocker level with it:
// on occt/r103ec.stp along +x, faces 54 and 57 (rib-top fillets, looking at
// another rib's fillet of the same height) came out 19 % and 16 % free,
// where exact finds them fully inaccessible; on MagJack_PoE_RJ45 along +x,
// the rounded tops 111 and 120 of two pins that face each other came out
// fully accessible, where exact finds half of each shadowed (a missed
// undercut).
TEST(Fast, RaysFromCurvedFacesStartCloseEnoughToSeeBlockersLevelWithThem) {
  const ExactParams params = patient_exact();
  struct Case {
    const char* part;
    std::vector<FaceId> faces;
    Access exact;
    double max_fast_fraction;
  };
  for (const Case& c :
       {Case{"occt/r103ec.stp", {54, 57}, Access::kFullyInaccessible, 0.08},
        Case{"sparkfun/MagJack_PoE_RJ45.step",
             {111, 120},
             Access::kPartiallyAccessible,
             0.9}}) {
    const std::string path = real_part_or_empty(c.part);
    if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
    const LoadResult loaded = load_part(path);
    ASSERT_FALSE(loaded.solids.empty());
    const PartData& part = loaded.solids[0];
    const Vec3 d{1, 0, 0};
    const RayScene scene(part.mesh);
    const AccessResult rays = classify_accessibility(part, scene, d);
    for (const FaceId id : c.faces) {
      SCOPED_TRACE(std::string(c.part) + " face " + std::to_string(id));
      const FaceAccess& f = rays.faces[id - 1];
      EXPECT_NE(f.access, Access::kFullyAccessible);
      EXPECT_LT(f.accessible_fraction, c.max_fast_fraction);
      const ExactFaceResult e = exact_face_access(part, id, d, params);
      ASSERT_FALSE(e.failed || e.timed_out) << e.error;
      EXPECT_EQ(e.access, c.exact);
    }
  }
}

// occt/screw.step along +y: face 1, a wall of the slot in the head, is
// held by the opposite wall (face 2) everywhere, as every OCCT line from it
// finds. One of its 731 samples lies by the head's rim, and its ray slips
// through the chordal gap between face 2's chords and its curved edge: the
// face came out partially accessible, 0.1 % free. A free part on fewer
// than three samples is taken as none, and the face is still sent.
TEST(Fast, AFreePartOnFewerThanThreeSamplesIsNone) {
  const std::string path = real_part_or_empty("occt/screw.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const PartData& part = loaded.solids[0];
  const Vec3 d{0, 1, 0};
  const RayScene scene(part.mesh);
  const AccessResult rays = classify_accessibility(part, scene, d);
  const FaceAccess& f = rays.faces[0];
  EXPECT_EQ(f.access, Access::kFullyInaccessible);
  EXPECT_EQ(f.accessible_fraction, 0);
  EXPECT_TRUE(has_reason(f, Reason::kFewSamples));
  EXPECT_TRUE(hybrid_sends(f));
  const ExactParams params = patient_exact();
  const ExactFaceResult e = exact_face_access(part, 1, d, params);
  ASSERT_FALSE(e.failed || e.timed_out) << e.error;
  EXPECT_EQ(e.access, Access::kFullyInaccessible);
}

// A 20 x 20 x 4 plate with a hole of radius r along z, its bottom rim
// rounded by a fillet of radius f (a torus).
TopoDS_Shape plate_with_filleted_hole(double r, double f) {
  TopoDS_Shape s = box(-10, -10, 0, 10, 10, 4);
  s = BRepAlgoAPI_Cut(s, BRepPrimAPI_MakeCylinder(
                             gp_Ax2(gp_Pnt(0, 0, -1), gp_Dir(0, 0, 1)), r, 6)
                             .Shape())
          .Shape();
  BRepFilletAPI_MakeFillet fillet(s);
  for (TopExp_Explorer e(s, TopAbs_EDGE); e.More(); e.Next()) {
    const BRepAdaptor_Curve c(TopoDS::Edge(e.Current()));
    if (c.GetType() == GeomAbs_Circle && c.Value(c.FirstParameter()).Z() < 0.1)
      fillet.Add(f, TopoDS::Edge(e.Current()));
  }
  return fillet.Shape();
}

// Across the hole (d = +x) every point of the rim fillet looks at the
// fillet's far side. Rays that start a few deflections off it near the rim
// start below the plate and pass under it; they are marked
// offset_sensitive, and hybrid gives the exact class: by the exact path, or
// where the rays call the fillet partial with its free side the smaller,
// by exact lines that block every free sample ("lines_blocked"), with the
// class the exact path gives (and of the rays' type 2, still typed by it).
// Fillets of 0.04 and 0.025 mm are about a deflection (0.029 mm here) wide.
TEST(Hybrid, SendsTheRimFilletOfAHoleAcrossD) {
  for (const auto& [r, f] : {std::pair{1.5, 0.5}, std::pair{0.7, 0.4},
                             std::pair{1.0, 0.04}, std::pair{1.0, 0.025}}) {
    SCOPED_TRACE("hole r " + std::to_string(r) + ", fillet " +
                 std::to_string(f));
    const PartData part =
        prepare_solid(plate_with_filleted_hole(r, f), 1, LoadParams{}, nullptr);
    FaceId torus = 0;
    for (const FaceData& face : part.faces)
      if (face.surface == SurfaceType::kTorus) torus = face.id;
    ASSERT_GT(torus, 0);
    AnalyzeParams hybrid_p;
    hybrid_p.recognize_features = false;
    hybrid_p.mode = Mode::kHybrid;
    hybrid_p.exact = patient_exact();
    const SolidReport hybrid = analyze_solid(part, {1, 0, 0}, hybrid_p);
    // The casts from closer that meet the far side head-on block their
    // samples: fast alone no longer calls the fillet fully accessible.
    const RayScene scene(part.mesh);
    const AccessResult rays = classify_accessibility(part, scene, {1, 0, 0});
    const FaceAccess& fast = rays.faces[torus - 1];
    EXPECT_NE(fast.access, Access::kFullyAccessible);
    // type_if_blocked is set exactly on the partial faces whose free side
    // is listed for the lines (their smaller side).
    for (const FaceAccess& g : rays.faces) {
      bool free_side = false;
      for (const DoubtfulSample& q : rays.doubtful_samples)
        free_side = free_side || (q.face == g.id && q.side && q.free);
      const bool listed = free_side && g.access == Access::kPartiallyAccessible;
      EXPECT_EQ(g.type_if_blocked > 0, listed) << "face " << g.id;
      EXPECT_LE(g.type_if_blocked, 2) << "face " << g.id;
    }
    const FaceAccess& h = hybrid.access.faces[torus - 1];
    EXPECT_TRUE(has_reason(h, Reason::kOffsetSensitive));
    EXPECT_EQ(h.access, Access::kFullyInaccessible);
    if (has_reason(h, Reason::kLinesBlocked)) {
      // Only a partial face whose free side is the smaller one, and then
      // fully inaccessible in every region, of the type its sweeps gave.
      EXPECT_EQ(fast.access, Access::kPartiallyAccessible);
      ASSERT_GE(fast.type_if_blocked, 1);
      ASSERT_LE(fast.type_if_blocked, 2);
      // The rays' type 1 stands; type 2 goes on to exact's Eq. 2.
      if (fast.type_if_blocked == 1) {
        EXPECT_EQ(h.source, "rays");
        EXPECT_GT(h.lines_confirmed, 0);
        EXPECT_EQ(h.inaccessible_type, 1);
      } else {
        EXPECT_EQ(h.source, "exact");
        EXPECT_GE(h.inaccessible_type, 1);
      }
      EXPECT_EQ(h.accessible_fraction, 0);
      EXPECT_EQ(h.element, Element::kSideCore);
      for (const RegionAccess& reg : h.regions)
        EXPECT_EQ(reg.access, Access::kFullyInaccessible);
      EXPECT_GE(hybrid.exact.lines_blocked, 1);
      const ExactFaceResult e =
          exact_face_access(part, torus, {1, 0, 0}, patient_exact());
      ASSERT_FALSE(e.failed || e.timed_out) << e.error;
      EXPECT_EQ(e.access, Access::kFullyInaccessible);
    } else {
      EXPECT_EQ(h.source, "exact");
    }
  }
}

// A 60 x 20 x 20 block with a groove along y (x 20..30, down to z 10), the
// top edge of its x = 30 wall rounded by a fillet of radius r, which is
// tangent to the top (z = 20). Along -x (d = +x, the fillet is negative)
// every point of the fillet below the top looks at the far wall (x = 20,
// up to z 20): fully inaccessible. A ray that starts a few deflections off
// a point within that offset of the top passes over the far wall.
TopoDS_Shape groove_with_rounded_far_edge(double r) {
  TopoDS_Shape s =
      BRepAlgoAPI_Cut(box(0, 0, 0, 60, 20, 20), box(20, -1, 10, 30, 21, 21))
          .Shape();
  BRepFilletAPI_MakeFillet fillet(s);
  for (TopExp_Explorer e(s, TopAbs_EDGE); e.More(); e.Next()) {
    const BRepAdaptor_Curve c(TopoDS::Edge(e.Current()));
    const gp_Pnt a = c.Value(c.FirstParameter()),
                 b = c.Value(c.LastParameter());
    if (std::abs(a.X() - 30) < 1e-6 && std::abs(b.X() - 30) < 1e-6 &&
        std::abs(a.Z() - 20) < 1e-6 && std::abs(b.Z() - 20) < 1e-6)
      fillet.Add(r, TopoDS::Edge(e.Current()));
  }
  return fillet.Shape();
}

// The rays of such points are cast again from closer, last from the
// point itself: they meet the far wall, and the fast path finds the fillet
// fully inaccessible, as the exact path does. Casts from a quarter and a
// sixteenth of the offset alone left the fillet of radius 2 partially
// accessible: 2.8 % free at the default offset, 12 % at 16 times it.
TEST(Rays, AFilletTangentToTheTopSeesTheWallAcrossTheGroove) {
  for (const double r : {2.0, 6.0}) {
    SCOPED_TRACE("fillet " + std::to_string(r));
    const PartData part = prepare_solid(groove_with_rounded_far_edge(r), 1,
                                        LoadParams{}, nullptr);
    FaceId fillet = 0;
    for (const FaceData& face : part.faces)
      if (face.surface == SurfaceType::kCylinder) fillet = face.id;
    ASSERT_GT(fillet, 0);
    const Vec3 d{1, 0, 0};
    const ExactFaceResult e =
        exact_face_access(part, fillet, d, patient_exact());
    ASSERT_FALSE(e.failed || e.timed_out) << e.error;
    EXPECT_EQ(e.orientation, Orientation::kNegative);
    EXPECT_EQ(e.access, Access::kFullyInaccessible);
    const RayScene scene(part.mesh);
    for (const double offset : {0.5, 8.0}) {
      SCOPED_TRACE("offset " + std::to_string(offset) + " deflections");
      AccessParams params;
      params.origin_offset_deflections = offset;
      const AccessResult rays = classify_accessibility(part, scene, d, params);
      const FaceAccess& f = rays.faces[fillet - 1];
      EXPECT_EQ(f.orientation, Orientation::kNegative);
      EXPECT_EQ(f.access, Access::kFullyInaccessible);
      EXPECT_EQ(f.accessible_fraction, 0);
      // And the far wall (x = 20, facing +x) looks at the near one.
      int walls = 0;
      for (const FaceData& g : part.faces)
        if (g.surface == SurfaceType::kPlane &&
            std::abs(g.bbox.lo.x - 20) < 1e-3 &&
            std::abs(g.bbox.hi.x - 20) < 1e-3) {
          ++walls;
          EXPECT_EQ(rays.faces[g.id - 1].orientation, Orientation::kPositive);
          EXPECT_EQ(rays.faces[g.id - 1].access, Access::kFullyInaccessible);
        }
      EXPECT_EQ(walls, 1);
    }
  }
}

// occt/bug33398.step, solid 3, d = +y: faces 5, 259, 294 (tori), 260 (a
// cylinder) and 296 (a B-spline) lie 6-7 mm under face 98, which shadows a
// strip of each along its edge, 1-4 % of it (a corner by the silhouette
// edge, within the perpendicular band, on 294 and 296). Only samples on the
// outer wire lie in the strip, and on the tori and the B-spline only their
// casts from closer than the rays' offset meet face 98. On 5, 259 and 260
// the wire samples' twins, deeper in, are blocked too: the rays find the
// strip (partially accessible, "wire_strip"). On 294 and 296 they do not,
// and the rays call the faces fully accessible. Hybrid must send all five
// (for a shadow that only wire samples see, or that depends on the
// offset): a missed undercut otherwise.
TEST(Hybrid, FilletsUnderAStripShadowOfBug33398AreSent) {
  const std::string path = real_part_or_empty("occt/bug33398.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_GE(loaded.solids.size(), 3u);
  const PartData& part = loaded.solids[2];
  const Vec3 d{0, 1, 0};
  const RayScene scene(part.mesh);
  const AccessResult rays = classify_accessibility(part, scene, d);
  for (const FaceId id : {5, 259, 260, 294, 296}) {
    const FaceAccess& f = rays.faces[id - 1];
    const bool strip = id == 5 || id == 259 || id == 260;
    EXPECT_EQ(f.access,
              strip ? Access::kPartiallyAccessible : Access::kFullyAccessible)
        << id;
    EXPECT_EQ(has_reason(f, Reason::kWireStrip), strip) << id;
    if (strip) {
      EXPECT_GT(f.accessible_fraction, 0.95) << id;
    }
    EXPECT_TRUE(hybrid_sends(f)) << id;
    EXPECT_TRUE(has_reason(f, Reason::kWireOnly) ||
                has_reason(f, Reason::kOffsetSensitive))
        << id;
  }
  const ExactParams params = patient_exact();
  const ExactFaceResult e = exact_face_access(part, 5, d, params);
  ASSERT_FALSE(e.failed || e.timed_out) << e.error;
  EXPECT_EQ(e.access, Access::kPartiallyAccessible);
  EXPECT_GT(e.accessible_fraction, 0.9);
}

// The rays' type 1 or 2 (Eq. 2) of every positive or negative face that rays
// and the exact path both find fully inaccessible is exact's, on a real part
// of pockets, slots and holes along +x, +y and +z (32 to 39 such faces a
// direction). Face 16 along +y (19.3 mm2) and face 15 along +z came out
// type 2: the column of one of their wire samples ran out past an edge.
TEST(Fast, TypeOfEveryInaccessibleFaceIsExactsOnAPocketedPart) {
  const std::string path = real_part_or_empty("mfcad/3-3-3-3-3-23.step");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const PartData& part = loaded.solids[0];
  const RayScene scene(part.mesh);
  for (const Vec3& d : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
    const AccessResult rays = classify_accessibility(part, scene, d);
    AccessResult exact = rays;
    apply_exact(part, exact, Mode::kExact, patient_exact());
    int typed = 0;
    for (size_t i = 0; i < rays.faces.size(); ++i) {
      const FaceAccess &r = rays.faces[i], &e = exact.faces[i];
      ASSERT_EQ(e.source, "exact") << e.id;
      if (r.access != Access::kFullyInaccessible ||
          e.access != Access::kFullyInaccessible ||
          e.orientation == Orientation::kPerpendicular ||
          e.orientation == Orientation::kDual)
        continue;
      EXPECT_EQ(r.inaccessible_type, e.inaccessible_type)
          << "face " << e.id << " along " << d.x << " " << d.y << " " << d.z;
      ++typed;
    }
    EXPECT_GE(typed, 25);
  }
}

// A wall whose +y side is a cylinder of radius 100 about z, from x = -40 to
// x = 2, on a base plate, with a post at x = 2.5..5 in front of its end.
// Along +x the cylinder is negative but for a strip past its silhouette,
// x = 0..2 (20 mm2 of 432; 0.87..2 beyond the band), which the post
// shadows: as
// occt/r0901_ec.stp face 80. The strip is narrower than the triangles, so
// the rays' regions (by the triangles' normals) miss it and the face came
// out fully accessible: it must be sent, and hybrid must give exact's
// partial class.
TEST(Hybrid, SendsAFaceWhosePiecePastTheSilhouetteNoRegionHolds) {
  const TopoDS_Shape drum =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 100,
                               10)
          .Shape();
  TopoDS_Shape shape =
      BRepAlgoAPI_Common(box(-40, 80, 0, 2, 110, 10), drum).Shape();
  shape = BRepAlgoAPI_Fuse(shape, box(-40, 80, -2, 5, 101, 0)).Shape();
  shape = BRepAlgoAPI_Fuse(shape, box(2.5, 95, 0, 5, 101, 10)).Shape();
  const PartData part = prepare_solid(shape, 1, LoadParams{}, nullptr);
  FaceId wall = 0;
  for (const FaceData& face : part.faces)
    if (face.surface == SurfaceType::kCylinder) wall = face.id;
  ASSERT_GT(wall, 0);
  const Vec3 d{1, 0, 0};
  const RayScene scene(part.mesh);
  const FaceAccess fast =
      classify_accessibility(part, scene, d).faces[wall - 1];
  EXPECT_TRUE(has_reason(fast, Reason::kUnsampledPiece));
  EXPECT_TRUE(hybrid_sends(fast));
  AnalyzeParams p;
  p.recognize_features = false;
  p.mode = Mode::kHybrid;
  p.exact = patient_exact();
  const SolidReport hybrid = analyze_solid(part, d, p);
  const FaceAccess& h = hybrid.access.faces[wall - 1];
  EXPECT_EQ(h.source, "exact");
  EXPECT_EQ(h.orientation, Orientation::kDual);
  EXPECT_EQ(h.access, Access::kPartiallyAccessible);
  const double area = part.faces[wall - 1].area;
  // The exact split cuts the cylinder at its silhouette (x = 0); the strip
  // within the band, a sliver there, stays with its side.
  const double strip = 10 * 100 * (M_PI / 2 - std::acos(0.02));
  EXPECT_NEAR(h.accessible_fraction, 1 - strip / area, 0.2 * strip / area);
}

// occt/r0901_ec.stp along +x: face 80, a cylinder of radius 104 mm, is
// negative but for a strip 1 mm wide past its silhouette, which face 348
// shadows (2 % of face 80). The strip rises 0.015 mm over its chords, and
// shadows 4 % of face 246 and 1 % of face 348 in turn, both beside it. The
// rays find all three fully accessible; each must be sent, and exact finds
// each partially accessible.
TEST(Hybrid, SendsTheFacesBesideAnUnsampledPiece) {
  const std::string path = real_part_or_empty("occt/r0901_ec.stp");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_FALSE(loaded.solids.empty());
  const PartData& part = loaded.solids[0];
  const Vec3 d{1, 0, 0};
  const RayScene scene(part.mesh);
  const AccessResult rays = classify_accessibility(part, scene, d);
  ExactAnalyzer exact(part, d, patient_exact());
  for (const auto& [id, why] :
       {std::pair<FaceId, Reason>{80, Reason::kUnsampledPiece},
        {246, Reason::kBesideUnsampledPiece},
        {348, Reason::kBesideUnsampledPiece}}) {
    SCOPED_TRACE("face " + std::to_string(id));
    const FaceAccess& f = rays.faces[id - 1];
    EXPECT_TRUE(has_reason(f, why));
    EXPECT_TRUE(hybrid_sends(f));
    const ExactFaceResult e = exact.face(id);
    ASSERT_FALSE(e.failed || e.timed_out) << e.error;
    EXPECT_EQ(e.access, Access::kPartiallyAccessible);
    EXPECT_GT(e.accessible_fraction, 0.9);
  }
}

// A 20 x 60 x 10 block whose x = 0 side is a cylinder of radius 5 m about
// an axis along z: along y its normal swings by ±0.35°, inside the 0.5°
// band but not ruled along y. Along z it is ruled (n.d = 0 everywhere).
TEST(Hybrid, CurvedWallWithinTheBandIsSentOnlyWhenNotRuledAlongD) {
  const TopoDS_Shape block = box(0, -30, 0, 20, 30, 10);
  const TopoDS_Shape drum =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(5000, 0, -1), gp_Dir(0, 0, 1)),
                               5000, 12)
          .Shape();
  const PartData part = prepare_solid(BRepAlgoAPI_Common(block, drum).Shape(),
                                      1, LoadParams{}, nullptr);
  FaceId wall = 0;
  for (const FaceData& f : part.faces)
    if (f.surface == SurfaceType::kCylinder) wall = f.id;
  ASSERT_GT(wall, 0);
  RayScene scene(part.mesh);
  auto reasons = [&](const Vec3& d) {
    const AccessResult r = classify_accessibility(part, scene, d);
    EXPECT_EQ(r.faces[wall - 1].orientation, Orientation::kPerpendicular);
    return r.faces[wall - 1].ambiguity;
  };
  const std::vector<Reason> along_y = reasons({0, 1, 0});
  EXPECT_NE(std::find(along_y.begin(), along_y.end(), Reason::kCurvedInBand),
            along_y.end());
  const std::vector<Reason> along_z = reasons({0, 0, 1});
  EXPECT_EQ(std::find(along_z.begin(), along_z.end(), Reason::kCurvedInBand),
            along_z.end());
}

// A rod across d (axis along y, d = x) is dual: the strips along its
// silhouettes lie within the band, and their normals swing across it, but
// they are slivers of a face the exact split cuts into two halves. They do
// not send the rod (on occt/Bottom.brep such strips sent every dual
// cylinder, cone and torus, most of the exact time).
TEST(Hybrid, SilhouetteStripsOfADualFaceAreNotCurvedInBand) {
  const TopoDS_Shape rod =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 1, 0)), 5, 40)
          .Shape();
  const PartData part = prepare_solid(rod, 1, LoadParams{}, nullptr);
  FaceId side = 0;
  for (const FaceData& f : part.faces)
    if (f.surface == SurfaceType::kCylinder) side = f.id;
  ASSERT_GT(side, 0);
  const Vec3 d{1, 0, 0};
  AccessParams wide;
  // Wide enough that the strips hold triangles of any tessellation.
  wide.perpendicular_band_deg = 10;
  for (const AccessParams& ap : {AccessParams{}, wide}) {
    RayScene scene(part.mesh);
    const AccessResult r = classify_accessibility(part, scene, d, ap);
    const FaceAccess& f = r.faces[side - 1];
    EXPECT_EQ(f.orientation, Orientation::kDual);
    EXPECT_FALSE(has_reason(f, Reason::kCurvedInBand));
    if (ap.perpendicular_band_deg > 1) {
      int strips = 0;
      for (const RegionAccess& g : f.regions)
        strips += g.orientation == Orientation::kPerpendicular;
      EXPECT_GE(strips, 2);
    }
  }
}

// The rays' classes of a part (no features).
SolidReport fast_report(const PartData& part, const Vec3& d) {
  AnalyzeParams p;
  p.mode = Mode::kFast;
  p.recognize_features = false;
  return analyze_solid(part, d, p);
}

// Budgets under which Eq. 2's split, run, always runs out: the split decides
// every type (no covering sheet), and has no time for it.
ExactParams eq2_starved() {
  ExactParams p;
  p.face_timeout_s = 60;
  p.type_budget_fraction = 1e-12;
  p.type_by_covering_sheet = false;
  return p;
}

// A face whose Eq. 2 runs out of its share of the budget takes the exact
// class, the rays' type and the reason exact_type_timeout.
TEST(Hybrid, TypeTimeoutKeepsTheExactClassAndTheRaysType) {
  int checked = 0;
  for (const std::string& name : datasets::labelled_part_names()) {
    const datasets::LabelledPart lp = datasets::build_labelled_part(name);
    const PartData part = prepare_solid(lp.shape, 1, LoadParams{}, nullptr);
    const SolidReport fast = fast_report(part, lp.direction);
    AccessResult access = fast.access;
    apply_exact(part, access, Mode::kExact, eq2_starved());
    for (size_t i = 0; i < access.faces.size(); ++i) {
      const FaceAccess& f = access.faces[i];
      const bool flagged = has_reason(f, Reason::kExactTypeTimeout);
      SCOPED_TRACE(name + " face " + std::to_string(i + 1));
      if (f.access != Access::kFullyInaccessible ||
          f.orientation == Orientation::kPerpendicular) {
        EXPECT_FALSE(flagged);
        continue;
      }
      EXPECT_TRUE(flagged);
      EXPECT_EQ(f.source, "exact");
      const FaceAccess& ray = fast.access.faces[i];
      if (ray.access == Access::kFullyInaccessible) {
        EXPECT_EQ(f.inaccessible_type, ray.inaccessible_type);
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 3);
}

// In hybrid, a face the rays find fully inaccessible of type 1 and exact
// confirms keeps type 1 without Eq. 2 (starved here: run, it would run out),
// with the reason exact_type_from_rays; any other face exact finds fully
// inaccessible runs Eq. 2. Every face is sent.
TEST(Hybrid, ConfirmedType1OfTheRaysSkipsEq2) {
  int from_rays = 0;
  for (const std::string& name : datasets::labelled_part_names()) {
    const datasets::LabelledPart lp = datasets::build_labelled_part(name);
    const PartData part = prepare_solid(lp.shape, 1, LoadParams{}, nullptr);
    const SolidReport fast = fast_report(part, lp.direction);
    AccessResult access = fast.access;
    for (FaceAccess& f : access.faces) add_reason(f, Reason::kThinOccluder);
    ExactParams starved = eq2_starved();
    starved.confirm_by_lines = false;  // no face is settled before the sweeps
    apply_exact(part, access, Mode::kHybrid, starved);
    for (size_t i = 0; i < access.faces.size(); ++i) {
      const FaceAccess& f = access.faces[i];
      const FaceAccess& ray = fast.access.faces[i];
      SCOPED_TRACE(name + " face " + std::to_string(i + 1));
      ASSERT_EQ(f.source, "exact");
      const bool taken = has_reason(f, Reason::kExactTypeFromRays);
      if (f.access != Access::kFullyInaccessible ||
          f.orientation == Orientation::kPerpendicular) {
        EXPECT_FALSE(taken);
        continue;
      }
      const bool ray1 = ray.access == Access::kFullyInaccessible &&
                        ray.inaccessible_type == 1;
      EXPECT_EQ(taken, ray1);
      EXPECT_EQ(has_reason(f, Reason::kExactTypeTimeout), !ray1);
      if (ray1) {
        EXPECT_EQ(f.inaccessible_type, 1);
        ++from_rays;
      }
    }
  }
  EXPECT_GE(from_rays, 3);
}

class FastExactAgree : public ::testing::TestWithParam<std::string> {};

TEST_P(FastExactAgree, OnTheLabelledParts) {
  const datasets::LabelledPart lp = datasets::build_labelled_part(GetParam());
  const PartData part = prepare_solid(lp.shape, 1, LoadParams{}, nullptr);
  AnalyzeParams p;
  p.recognize_features = false;
  p.mode = Mode::kFast;
  const SolidReport fast = analyze_solid(part, lp.direction, p);
  p.mode = Mode::kHybrid;
  const SolidReport hybrid = analyze_solid(part, lp.direction, p);
  p.mode = Mode::kExact;
  const SolidReport exact = analyze_solid(part, lp.direction, p);
  for (size_t i = 0; i < exact.access.faces.size(); ++i) {
    SCOPED_TRACE(GetParam() + " face " + std::to_string(i + 1));
    EXPECT_EQ(exact.access.faces[i].source, "exact");
    EXPECT_EQ(fast.access.faces[i].access, exact.access.faces[i].access);
    EXPECT_EQ(hybrid.access.faces[i].access, exact.access.faces[i].access);
    EXPECT_EQ(hybrid.access.faces[i].element, exact.access.faces[i].element);
  }
}

INSTANTIATE_TEST_SUITE_P(Datasets, FastExactAgree,
                         ::testing::ValuesIn(datasets::labelled_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

struct CliRun {
  int code = -1;
  std::string out;
};

CliRun run(const std::string& args) {
  const fs::path out = fs::temp_directory_path() /
                       ("demold_hybrid_" + std::to_string(getpid()) + ".out");
  const std::string cmd = std::string(DEMOLD_EXE) + " " + args + " >" +
                          out.string() + " 2>/dev/null </dev/null";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  std::ifstream in(out);
  std::stringstream s;
  s << in.rdbuf();
  r.out = s.str();
  fs::remove(out);
  return r;
}

class CliModes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() /
           ("demold_hybrid_parts_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    const std::string cmd = std::string(DEMOLD_DATASETS_EXE) + " " +
                            dir_.string() + " >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string part(const char* name) {
    return (dir_ / (std::string(name) + ".step")).string();
  }
  static fs::path dir_;
};
fs::path CliModes::dir_;

TEST_F(CliModes, AnalyzeReportsItsModeAndEachFaceSource) {
  for (const char* mode : {"fast", "exact", "hybrid"}) {
    const CliRun r =
        run("analyze " + part("t_slot") + " -d +z --json - --mode " + mode);
    ASSERT_EQ(r.code, 0) << mode;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["mode"], mode);
    for (const auto& f : j["solids"][0]["faces"]) {
      if (std::string(mode) == "fast") {
        EXPECT_EQ(f["source"], "rays");
      }
      if (std::string(mode) == "exact") {
        EXPECT_EQ(f["source"], "exact");
      }
      if (f["source"] == "exact" && std::string(mode) == "hybrid") {
        EXPECT_FALSE(f["ambiguity"].empty());
      }
    }
  }
  const CliRun none = run("analyze " + part("t_slot") + " -d +z --json -");
  ASSERT_EQ(none.code, 0);
  EXPECT_EQ(nlohmann::json::parse(none.out)["mode"], "hybrid");
  EXPECT_EQ(run("analyze " + part("t_slot") + " -d +z --mode slow").code, 2);
}

TEST_F(CliModes, CompareJsonHasAgreementsAndTimes) {
  const CliRun r =
      run("compare " + part("box_horizontal_cylinder") + " -d +z --json -");
  ASSERT_EQ(r.code, 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "demold.compare/1");
  for (const char* key : {"fast_vs_exact", "hybrid_vs_exact"}) {
    const auto& a = j[key];
    EXPECT_EQ(a["faces"], 9);
    EXPECT_EQ(a["missed_undercuts"], 0);
    EXPECT_TRUE(a.contains("confusion"));
    EXPECT_DOUBLE_EQ(a["area_agreement"].get<double>(), 1.0);
  }
  EXPECT_GT(j["timings_ms"]["exact"].get<double>(), 0);
  const CliRun table = run("compare " + part("t_slot") + " -d +z");
  EXPECT_EQ(table.code, 0);
  EXPECT_NE(table.out.find("missed undercuts"), std::string::npos);
  EXPECT_EQ(run("compare /nonexistent.step -d +z").code, 3);
  EXPECT_EQ(run("compare " + part("t_slot") + " -d 0,0,0").code, 6);
  EXPECT_EQ(run("compare " + part("t_slot")).code, 2);
}

// compare's hybrid run can have budgets of its own (--hybrid-timeout,
// --hybrid-part-timeout): a patient exact reference against hybrid as it
// ships. Under the thin bridge, hybrid with the exact run's budgets finds
// the shadow the rays miss; with no time for its exact checks it keeps the
// rays' classes, and misses that undercut as fast does.
TEST_F(CliModes, CompareGivesHybridItsOwnBudgets) {
  const std::string path = (dir_ / "thin_bridge.brep").string();
  ASSERT_TRUE(BRepTools::Write(thin_bridge(), path.c_str()));
  const std::string base = "compare " + path + " -d +z --samples 2000 --json -";
  const CliRun same = run(base);
  ASSERT_EQ(same.code, 0);
  const nlohmann::json a = nlohmann::json::parse(same.out);
  EXPECT_GE(a["fast_vs_exact"]["missed_undercuts"].get<int>(), 1);
  EXPECT_EQ(a["hybrid_vs_exact"]["missed_undercuts"], 0);
  const CliRun starved = run(base + " --hybrid-part-timeout 0.000001");
  ASSERT_EQ(starved.code, 0);
  const nlohmann::json b = nlohmann::json::parse(starved.out);
  EXPECT_EQ(b["hybrid_vs_exact"]["missed_undercuts"],
            b["fast_vs_exact"]["missed_undercuts"]);
  EXPECT_EQ(b["exact_unresolved"], a["exact_unresolved"]);
  EXPECT_EQ(run(base + " --hybrid-timeout -1").code, 2);
}

// compare's naive baseline on an even sample of the faces (--naive-sample):
// on large parts it needs seconds a face, and under the exact run's budgets
// its time was just the budget. Two boxes, 12 faces: a sample of 4 runs on
// 4 faces, counted over both solids, its time scaled by 12 / 4; no sample, or
// one larger than the part, runs on every face and scales by nothing.
TEST_F(CliModes, CompareNaiveSampleRunsAnEvenShareOfTheFacesAndScalesItsTime) {
  BRep_Builder builder;
  TopoDS_Compound two;
  builder.MakeCompound(two);
  builder.Add(two, BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 10, 10).Shape());
  builder.Add(two, BRepPrimAPI_MakeBox(gp_Pnt(20, 0, 0), 10, 5, 8).Shape());
  const std::string path = (dir_ / "two_boxes.brep").string();
  ASSERT_TRUE(BRepTools::Write(two, path.c_str()));
  const std::string base = "compare " + path + " -d +z --json - --exact-naive";
  for (const int sample : {0, 4, 5, 100}) {
    const CliRun r = run(base + " --naive-sample " + std::to_string(sample));
    ASSERT_EQ(r.code, 0) << sample;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["faces"], 12);
    const int expected = sample == 0 ? 12 : std::min(sample, 12);
    EXPECT_EQ(j["naive_faces"], expected) << sample;
    EXPECT_EQ(j["naive_unresolved"], 0) << sample;
    const double naive = j["timings_ms"]["naive"].get<double>();
    EXPECT_GT(naive, 0) << sample;
    EXPECT_NEAR(j["naive_estimate_ms"].get<double>(), naive * 12 / expected,
                1e-9 * naive)
        << sample;
  }
  EXPECT_EQ(run(base + " --naive-sample -1").code, 2);
}

}  // namespace
}  // namespace demold
