// ProjectedFaces (demold/projected_faces.hpp): the faces' meshes seen along
// d, which prune the exact path's sweeps and the hybrid's thin occluders, on
// a stepped block:
//
//   z=20           ______ upper top (x 10..20)
//                 |      |
//   z=10   _______|      |   lower top (x 0..10), touching the upper top
//         |              |   along x = 10 when seen along z
//   z=0   |______________|   bottom (x 0..20)
//         x=0   x=10   x=20
#include <gtest/gtest.h>

#include "brep/prepare.hpp"
#include "demold/projected_faces.hpp"
#include "labelled_parts.hpp"
#include "part_builders.hpp"

namespace demold {
namespace {

using datasets::detail::box;
using datasets::detail::fuse;

// The stepped block of the header.
TopoDS_Shape step_block() {
  return fuse(box({0, 0, 0}, {20, 10, 10}), box({10, 0, 10}, {20, 10, 20}));
}

// The id of the face of `shape` at p (within 1e-3 mm), checked to exist.
FaceId face_at(const TopoDS_Shape& shape, const Vec3& p) {
  const FaceId id = datasets::face_at_probe(shape, p, 1e-3);
  EXPECT_GT(id, 0) << "no face at " << p.x << " " << p.y << " " << p.z;
  return id;
}

TEST(ProjectedOverlap, StepBlockAlongZ) {
  const TopoDS_Shape shape = step_block();
  const PartData part = prepare_solid(shape, 1, LoadParams{}, nullptr);
  auto at = [&](const Vec3& p) { return face_at(shape, p); };
  const FaceId bottom = at({15, 5, 0}), lower_top = at({5, 5, 10}),
               upper_top = at({15, 5, 20}), step_wall = at({10, 5, 15}),
               side = at({5, 0, 5});
  ProjectedFaces along_z(part, {0, 0, 1});
  const double sliver = 1e-5 * part.size();
  EXPECT_TRUE(along_z.overlap(bottom, lower_top, sliver));
  EXPECT_TRUE(along_z.overlap(bottom, upper_top, sliver));
  // Touching along a line is no overlap; within a gap tolerance it is.
  EXPECT_FALSE(along_z.overlap(lower_top, upper_top, sliver));
  EXPECT_TRUE(along_z.overlap(lower_top, upper_top, -0.1));
  // Walls along d cover no area.
  EXPECT_FALSE(along_z.overlap(step_wall, bottom, sliver));
  EXPECT_FALSE(along_z.overlap(side, bottom, -0.1));
  // Along x, the step wall (z 10..20) overlaps the x = 20 end (z 0..20)
  // and only touches the x = 0 end (z 0..10); the tops cover nothing.
  ProjectedFaces along_x(part, {1, 0, 0});
  const FaceId end_x0 = at({0, 5, 5}), end_x20 = at({20, 5, 10});
  EXPECT_TRUE(along_x.overlap(step_wall, end_x20, sliver));
  EXPECT_FALSE(along_x.overlap(step_wall, end_x0, sliver));
  EXPECT_FALSE(along_x.overlap(lower_top, upper_top, -0.1));
}

// overlap_in_front: along +z the lower top lies 10 mm in front of the
// bottom, the upper top 20 mm; nothing lies in front of the bottom along
// -z; the tops only touch, so neither hangs over the other.
TEST(ProjectedOverlap, InFrontAlongEitherSense) {
  const TopoDS_Shape shape = step_block();
  const PartData part = prepare_solid(shape, 1, LoadParams{}, nullptr);
  auto at = [&](const Vec3& p) { return face_at(shape, p); };
  const FaceId bottom = at({15, 5, 0}), lower_top = at({5, 5, 10}),
               upper_top = at({15, 5, 20});
  ProjectedFaces along_z(part, {0, 0, 1});
  const double sliver = 1e-5 * part.size();
  EXPECT_TRUE(along_z.overlap_in_front(bottom, lower_top, sliver, +1, 1.0));
  EXPECT_TRUE(along_z.overlap_in_front(bottom, upper_top, sliver, +1, 15.0));
  EXPECT_FALSE(along_z.overlap_in_front(bottom, lower_top, sliver, +1, 11.0));
  EXPECT_FALSE(along_z.overlap_in_front(bottom, lower_top, sliver, -1, 0.0));
  EXPECT_TRUE(along_z.overlap_in_front(lower_top, bottom, sliver, -1, 1.0));
  EXPECT_FALSE(along_z.overlap_in_front(lower_top, upper_top, sliver, +1, 0));
  EXPECT_FALSE(along_z.overlap_in_front(upper_top, lower_top, sliver, -1, 0));
  // The same sense along -d is the other sense along d.
  ProjectedFaces along_minus_z(part, {0, 0, -1});
  EXPECT_TRUE(
      along_minus_z.overlap_in_front(lower_top, bottom, sliver, +1, 1.0));
  EXPECT_FALSE(
      along_minus_z.overlap_in_front(bottom, lower_top, sliver, +1, 0.0));
}

// The facing filter: only triangles facing the wanted way along d count
// (within ProjectedFaces::kFacingSlack). The bottom faces -z, the tops +z:
// a positive piece's shadow test sees nothing of the bottom, and a sweep of
// a top's negative side (it has none) covers nothing.
TEST(ProjectedOverlap, OnlyTheWantedSidesCount) {
  const TopoDS_Shape shape = step_block();
  const PartData part = prepare_solid(shape, 1, LoadParams{}, nullptr);
  auto at = [&](const Vec3& p) { return face_at(shape, p); };
  const FaceId bottom = at({15, 5, 0}), lower_top = at({5, 5, 10});
  ProjectedFaces along_z(part, {0, 0, 1});
  const double sliver = 1e-5 * part.size();
  EXPECT_TRUE(
      along_z.overlap_in_front(bottom, lower_top, sliver, +1, 1.0, 0, 0));
  EXPECT_TRUE(
      along_z.overlap_in_front(bottom, lower_top, sliver, +1, 1.0, -1, +1));
  EXPECT_FALSE(
      along_z.overlap_in_front(bottom, lower_top, sliver, +1, 1.0, +1, 0));
  EXPECT_FALSE(
      along_z.overlap_in_front(bottom, lower_top, sliver, +1, 1.0, 0, -1));
}

// `near` for a wall along d, whose projection is its outline: along z the
// step wall (x = 10) projects to a segment, which the lower top (x 0..10)
// and the upper top (x 10..20) touch, and the bottom covers; the top of a
// pillar on the lower top (x 2..9) stays 1 mm away.
TEST(ProjectedOverlap, NearTheOutlineOfAWallAlongD) {
  const TopoDS_Shape shape = step_block();
  const TopoDS_Shape whole = fuse(shape, box({2, 2, 10}, {9, 8, 15}));
  const PartData part = prepare_solid(whole, 1, LoadParams{}, nullptr);
  auto at = [&](const Vec3& p) { return face_at(whole, p); };
  const FaceId bottom = at({15, 5, 0}), lower_top = at({1, 1, 10}),
               step_wall = at({10, 5, 15}), pillar_top = at({5, 5, 15});
  ProjectedFaces along_z(part, {0, 0, 1});
  EXPECT_TRUE(along_z.near(step_wall, bottom, 0.01));
  EXPECT_TRUE(along_z.near(step_wall, lower_top, 0.01));
  EXPECT_FALSE(along_z.near(step_wall, pillar_top, 0.5));
  EXPECT_TRUE(along_z.near(step_wall, pillar_top, 1.5));
  // overlap cannot see the wall at all.
  EXPECT_FALSE(along_z.overlap(step_wall, bottom, -0.5));
}

}  // namespace
}  // namespace demold
