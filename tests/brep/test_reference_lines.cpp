// The reference's classes and fractions on solids whose answers follow from
// their geometry (brep/reference_lines.cpp).
#include <gtest/gtest.h>

#include <BRepAdaptor_Surface.hxx>
#include <ShapeFix_ShapeTolerance.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <cmath>

#include "brep/reference_detail.hpp"
#include "reference_shapes.hpp"

namespace demold::test {
namespace {

ReferenceResult judge(const TopoDS_Shape& shape, const Vec3& d,
                      const std::vector<ReleaseQuery>& releases = {},
                      const ReferenceParams& params = {}) {
  ScratchDir dir;
  const std::string path = dir.file("part.brep");
  write_brep(shape, path);
  return reference_file(path, d, releases, params);
}

std::vector<FaceId> only(const std::vector<FaceId>& ids, size_t n = 1) {
  EXPECT_EQ(ids.size(), n);
  return ids;
}

// Along the pocket's axis every face is reached: the walls are
// perpendicular and free out of the opening, the floor faces +z.
TEST(ReferenceLines, PocketPlateAlongItsAxisIsAllAccessible) {
  const TopoDS_Shape part = pocket_plate(30, 10, 10, 20, 10, 20, 5);
  const ReferenceResult r = judge(part, {0, 0, 1});
  ASSERT_EQ(r.solids.size(), 1u);
  for (const ReferenceFace& f : r.solids[0].faces) {
    EXPECT_EQ(f.access, Access::kFullyAccessible) << "face " << f.id;
    EXPECT_GE(f.samples, 16) << "face " << f.id;
  }
}

// Across the pocket (d = +x), the floor and all four walls are closed in
// both ways; the top face and the outside stay free.
TEST(ReferenceLines, PocketPlateAcrossThePocket) {
  const TopoDS_Shape part = pocket_plate(30, 10, 10, 20, 10, 20, 5);
  ScratchDir dir;
  const std::string path = dir.file("part.brep");
  write_brep(part, path);
  const TopoDS_Shape solid = read_back(path);
  const ReferenceResult r = reference_file(path, {1, 0, 0}, {});
  const ReferenceSolid& s = r.solids.at(0);
  const FaceId floor = only(planar_faces(solid, {0, 0, 1}, 5))[0];
  const FaceId top = only(planar_faces(solid, {0, 0, 1}, 10))[0];
  EXPECT_EQ(s.faces[floor - 1].access, Access::kFullyInaccessible);
  EXPECT_EQ(s.faces[floor - 1].perpendicular, s.faces[floor - 1].samples);
  EXPECT_EQ(s.faces[top - 1].access, Access::kFullyAccessible);
  for (const auto& [n, offset] :
       std::vector<std::pair<Vec3, double>>{{{1, 0, 0}, 10},
                                            {{-1, 0, 0}, -20},
                                            {{0, 1, 0}, 10},
                                            {{0, -1, 0}, -20}}) {
    const FaceId wall = only(planar_faces(solid, n, offset))[0];
    EXPECT_EQ(s.faces[wall - 1].access, Access::kFullyInaccessible)
        << "wall " << wall;
  }
  const FaceId outside = only(planar_faces(solid, {1, 0, 0}, 30))[0];
  EXPECT_EQ(s.faces[outside - 1].access, Access::kFullyAccessible);
}

// A pocket shallower than any share of the part: 0.01 mm deep, 10 x 5 mm,
// in plates 30 and 300 mm wide, d in the floor's plane. The floor is
// fully inaccessible at both sizes.
TEST(ReferenceLines, ShallowPocketFloorStaysClosedAtTwoSizes) {
  for (double w : {30.0, 300.0}) {
    const double x0 = w / 2 - 5, y0 = w / 2 - 2.5;
    const TopoDS_Shape part =
        pocket_plate(w, 0.8, x0, x0 + 10, y0, y0 + 5, 0.01);
    ScratchDir dir;
    const std::string path = dir.file("part.brep");
    write_brep(part, path);
    const TopoDS_Shape solid = read_back(path);
    const FaceId floor = only(planar_faces(solid, {0, 0, 1}, 0.79))[0];
    for (const Vec3& d : {Vec3{1, 0, 0}, Vec3{0, -1, 0}}) {
      const ReferenceResult r = reference_file(path, d, {});
      const ReferenceFace& f = r.solids.at(0).faces[floor - 1];
      EXPECT_EQ(f.access, Access::kFullyInaccessible) << "plate " << w;
      EXPECT_LT(f.start_offset, 0.01) << "plate " << w;
    }
  }
}

// The base's top face x in [5, 20] under an overhang reaching x = cover:
// along +z its free share is (20 - cover) / 15; the overhang's underside
// faces the base and is closed.
TEST(ReferenceLines, OverhangCoversItsShareOfTheFaceBelow) {
  for (double cover : {12.5, 9.5}) {
    const TopoDS_Shape part = overhang_block(cover);
    ScratchDir dir;
    const std::string path = dir.file("part.brep");
    write_brep(part, path);
    const TopoDS_Shape solid = read_back(path);
    const ReferenceResult r = reference_file(path, {0, 0, 1}, {});
    const ReferenceSolid& s = r.solids.at(0);
    const std::vector<FaceId> base = planar_faces(solid, {0, 0, 1}, 5);
    ASSERT_FALSE(base.empty());
    const double expected = (20 - cover) / 15;
    EXPECT_NEAR(fraction_over(s, base), expected, 0.06) << "cover " << cover;
    for (FaceId id : base)
      EXPECT_EQ(s.faces[id - 1].access, Access::kPartiallyAccessible);
    const FaceId under = only(planar_faces(solid, {0, 0, -1}, -12))[0];
    EXPECT_EQ(s.faces[under - 1].access, Access::kFullyInaccessible);
    // Along -z the base top faces away from d and is cast along +z: the
    // same share.
    const ReferenceResult down = reference_file(path, {0, 0, -1}, {});
    EXPECT_NEAR(fraction_over(down.solids.at(0), base), expected, 0.06);
  }
}

// A blocked strip 0.3 mm wide along a 15 x 10 mm face (2 % of it): the
// points spread by area over the solid see it, 32 a face alone would not
// be sure to.
TEST(ReferenceLines, ThinCoveredStripOfALargeFaceIsSeen) {
  const TopoDS_Shape part = overhang_block(5.3);
  ScratchDir dir;
  const std::string path = dir.file("part.brep");
  write_brep(part, path);
  const TopoDS_Shape solid = read_back(path);
  const std::vector<FaceId> base = planar_faces(solid, {0, 0, 1}, 5);
  ASSERT_EQ(base.size(), 1u);
  const ReferenceResult r = reference_file(path, {0, 0, 1}, {});
  const ReferenceFace& f = r.solids.at(0).faces[base[0] - 1];
  EXPECT_EQ(f.access, Access::kPartiallyAccessible);
  EXPECT_NEAR(f.accessible_fraction, 14.7 / 15, 0.01);
  EXPECT_GE(f.samples, 400);
}

// Edge tolerances of 0.02 mm (real files reach 0.012): lines from the
// perpendicular walls of a box must start clear of them, or the top and
// bottom faces' tolerance bands would block every wall point.
TEST(ReferenceLines, WallLinesStartClearOfWideEdgeTolerances) {
  TopoDS_Shape box = pocket_plate(10, 10, 3, 7, 3, 7, 4);
  ShapeFix_ShapeTolerance fix;
  fix.SetTolerance(box, 0.02, TopAbs_EDGE);
  const ReferenceResult r = judge(box, {0, 0, 1});
  for (const ReferenceFace& f : r.solids.at(0).faces) {
    EXPECT_EQ(f.access, Access::kFullyAccessible) << "face " << f.id;
    EXPECT_GE(f.start_offset, 0.02) << "face " << f.id;
    EXPECT_GE(f.margin, 0.04) << "face " << f.id;
  }
}

// A blind side hole along +x from the face x = 0: released along -x (out
// of the hole) it is free; along +x, or along +z, it is not.
TEST(ReferenceLines, SideHoleReleasesOnlyOutOfItsOpening) {
  ScratchDir dir;
  const std::string path = dir.file("part.brep");
  write_brep(side_hole_cube(), path);
  const TopoDS_Shape solid = read_back(path);
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  ASSERT_EQ(faces.Extent(), 8);
  const FaceId bottom = only(planar_faces(solid, {-1, 0, 0}, -5))[0];
  // The hole's faces: its bottom and the one non-planar face.
  std::vector<FaceId> hole = {bottom};
  for (FaceId id = 1; id <= faces.Extent(); ++id) {
    bool planar = false;
    for (const Vec3& n : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 1, 0},
                          Vec3{0, -1, 0}, Vec3{0, 0, 1}, Vec3{0, 0, -1}})
      for (double o : {0.0, 20.0, -20.0, -5.0})
        for (FaceId p : planar_faces(solid, n, o)) planar |= p == id;
    if (!planar) hole.push_back(id);
  }
  ASSERT_EQ(hole.size(), 2u);
  std::vector<ReleaseQuery> queries;
  for (const Vec3& r : {Vec3{-1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 0, 1}}) {
    ReleaseQuery q;
    q.label = "test";
    q.solid_index = 1;
    q.feature_id = static_cast<int>(queries.size()) + 1;
    q.direction = r;
    q.faces = hole;
    queries.push_back(q);
  }
  const ReferenceResult r = reference_file(path, {0, 0, 1}, queries);
  ASSERT_EQ(r.releases.size(), 3u);
  EXPECT_TRUE(r.releases[0].free);
  EXPECT_FALSE(r.releases[1].free);
  EXPECT_FALSE(r.releases[2].free);
  // Along -x nothing of the hole is blocked.
  for (int b : r.releases[0].blocked) EXPECT_EQ(b, 0);
  // Along +z the hole's bottom, perpendicular to it, is closed on every
  // point by the wall above it.
  EXPECT_EQ(r.releases[2].blocked[0], r.releases[2].samples[0]);
  // And the hole along the parting direction z: its cylinder is dual
  // (faces +z and -z) and closed both ways by the cube.
  const FaceId wall = hole[1];
  EXPECT_EQ(r.solids[0].faces[wall - 1].access, Access::kFullyInaccessible);
  EXPECT_GT(r.solids[0].faces[wall - 1].positive, 0);
  EXPECT_GT(r.solids[0].faces[wall - 1].negative, 0);
}

// A point within the band slides along its own face: a groove 10 um deep
// whose normals tilt at most 0.1 degree off the wall (the band is 0.5) is
// perpendicular to z and free both ways, though lines along z from it
// re-enter the groove's own surface within the band. A recess's rounded
// end, where the own face turns out of the band, still blocks (the
// stadium pockets of ShallowPocketFloorStaysClosedAtTwoSizes).
TEST(ReferenceLines, PerpendicularFaceSlidesAlongItself) {
  ScratchDir dir;
  const std::string path = dir.file("part.brep");
  write_brep(shallow_groove_block(3000, 0.01), path);
  const TopoDS_Shape solid = read_back(path);
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  FaceId groove = 0;
  for (FaceId id = 1; id <= faces.Extent(); ++id)
    if (BRepAdaptor_Surface(TopoDS::Face(faces(id))).GetType() ==
        GeomAbs_Cylinder)
      groove = id;
  ASSERT_GT(groove, 0);
  const ReferenceResult r = reference_file(path, {0, 0, 1}, {});
  const ReferenceFace& f = r.solids.at(0).faces.at(groove - 1);
  EXPECT_GE(f.perpendicular, 16);
  EXPECT_EQ(f.access, Access::kFullyAccessible) << f.blocked << " blocked";
  // Released along z tilted 0.3 degree into the groove: within the release
  // band, free; tilted 3 degrees into it, the groove blocks.
  std::vector<ReleaseQuery> queries;
  for (double deg : {0.3, 3.0}) {
    ReleaseQuery q;
    q.solid_index = 1;
    q.feature_id = static_cast<int>(queries.size()) + 1;
    q.direction = {std::sin(deg * M_PI / 180), 0, std::cos(deg * M_PI / 180)};
    q.faces = {groove};
    queries.push_back(q);
  }
  const ReferenceResult rr = reference_file(path, {0, 0, 1}, queries);
  ASSERT_EQ(rr.releases.size(), 2u);
  EXPECT_TRUE(rr.releases[0].free);
  EXPECT_FALSE(rr.releases[1].free);
}

// The rule behind the reference's lines: blocked where a line enters the
// material, not where it leaves it. A line that starts inside the box
// (as a line starting in a grazing neighbour's tolerance band is, for that
// neighbour's untrimmed surface) leaves through the top: free; the same
// line from below the box enters it: blocked.
TEST(ReferenceLines, GrazingConvexEdgeDoesNotBlock) {
  const TopoDS_Shape box = pocket_plate(10, 10, 3, 7, 3, 7, 4);
  reference_detail::SolidLines lines(box, 1e-7);
  EXPECT_FALSE(lines.blocked(gp_Pnt(1, 1, 5), gp_Dir(0, 0, 1), 1e-6));
  EXPECT_TRUE(lines.blocked(gp_Pnt(1, 1, -1), gp_Dir(0, 0, 1), 1e-6));
  // From the pocket's floor up: free; from under the floor (inside the
  // plate) up: it leaves into the pocket, then nothing: free.
  EXPECT_FALSE(lines.blocked(gp_Pnt(5, 5, 6.5), gp_Dir(0, 0, 1), 1e-6));
  EXPECT_FALSE(lines.blocked(gp_Pnt(5, 5, 5), gp_Dir(0, 0, 1), 1e-6));
  // Across the pocket along +x from its wall: enters the far wall.
  EXPECT_TRUE(lines.blocked(gp_Pnt(3.01, 5, 8), gp_Dir(1, 0, 0), 1e-6));
  int face = 0;
  double distance = 0;
  ASSERT_TRUE(lines.nearest_hit(gp_Pnt(3.01, 5, 8), gp_Dir(1, 0, 0), 1e-6, face,
                                distance));
  EXPECT_NEAR(distance, 3.99, 1e-6);
}

TEST(ReferenceLines, ReleaseOnAMissingFaceIsReportedNotFree) {
  ReleaseQuery q;
  q.solid_index = 1;
  q.direction = {0, 0, 1};
  q.faces = {99};
  const ReferenceResult r =
      judge(pocket_plate(30, 10, 10, 20, 10, 20, 5), {0, 0, 1}, {q});
  ASSERT_EQ(r.releases.size(), 1u);
  EXPECT_FALSE(r.releases[0].free);
  EXPECT_FALSE(r.releases[0].problem.empty());
}

}  // namespace
}  // namespace demold::test
