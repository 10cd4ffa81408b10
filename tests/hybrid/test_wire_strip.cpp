// The wire samples' strip twins (LoadParams::strip_inset_relative) in
// classify_accessibility: a shadow along a face's edge narrower than the
// interior sample spacing, but wider than the twins' inset, makes the face
// partially accessible ("wire_strip"), as the exact path finds it; one
// narrower than the inset is left to hybrid ("wire_only", sent).
//
//   z=30    ________ ___           a wall (x 0..20) on a base plate, with a
//          |        |___| lip      lip (z 25..30) that overhangs the floor
//   z=25   |        |              (z = 10, x 20..100) by w along its edge
//          |  wall  |              x = 20; seen along +z the floor is
//   z=10   |________|__ floor ___  shadowed on x 20..20+w.
//          |_______________________|
//         x=0     x=20           x=100
#include <gtest/gtest.h>

#include <algorithm>

#include "brep/prepare.hpp"
#include "demold/accessibility.hpp"
#include "demold/exact.hpp"
#include "demold/hybrid.hpp"
#include "demold/rays.hpp"
#include "exact_real_parts.hpp"
#include "labelled_parts.hpp"
#include "part_builders.hpp"

namespace demold {
namespace {

using datasets::detail::box;
using datasets::detail::fuse;

TopoDS_Shape wall_with_lip(double w) {
  const TopoDS_Shape s =
      fuse(box({0, 0, 0}, {100, 100, 10}), box({0, 0, 10}, {20, 100, 30}));
  if (w <= 0) return s;  // no lip: the wall rises from the floor's edge
  return fuse(s, box({20, 0, 25}, {20 + w, 100, 30}));
}

// Few interior samples (several mm apart on the floor, the nearest 0.05 mm
// from its edge x = 20), wire samples 2e-5 of the diagonal (0.003 mm) in,
// twins 1e-4 (0.014 mm): the strips below fall between them.
LoadParams sparse_samples() {
  LoadParams p;
  p.samples_per_solid = 500;
  p.wire_inset_relative = 2e-5;
  p.strip_inset_relative = 1e-4;
  return p;
}

struct Floor {
  PartData part;
  FaceId id = 0;
};

Floor floor_of(double w, const LoadParams& params) {
  const TopoDS_Shape shape = wall_with_lip(w);
  Floor f{prepare_solid(shape, 1, params, nullptr), 0};
  f.id =
      static_cast<FaceId>(datasets::face_at_probe(shape, {60, 50, 10}, 1e-6));
  return f;
}

// The floor's interior sample nearest the lip's edge, mm from x = 20: only
// wire samples and their twins lie nearer (else a test proves nothing).
double nearest_interior(const Floor& f) {
  double nearest = 1e300;
  for (const FaceSample& s : f.part.faces[f.id - 1].samples)
    if (s.interior()) nearest = std::min(nearest, s.point.x - 20);
  return nearest;
}

TEST(WireStrip, AShadowWiderThanTheTwinsInsetMakesTheFacePartial) {
  const double w = 0.03;  // 3 mm2 of the floor's 8000
  const Floor f = floor_of(w, sparse_samples());
  ASSERT_GT(f.id, 0);
  ASSERT_GT(nearest_interior(f), w);
  const Vec3 d{0, 0, 1};
  const RayScene scene(f.part.mesh);
  const FaceAccess rays =
      classify_accessibility(f.part, scene, d).faces[f.id - 1];
  EXPECT_EQ(rays.access, Access::kPartiallyAccessible);
  EXPECT_TRUE(has_reason(rays, Reason::kWireOnly));
  EXPECT_TRUE(has_reason(rays, Reason::kWireStrip));
  // The exact path agrees; the twins see the strip at least their inset
  // wide, so the rays' free fraction is at most 1 and at least exact's.
  const ExactFaceResult exact =
      exact_face_access(f.part, f.id, d, patient_exact());
  ASSERT_FALSE(exact.failed || exact.timed_out) << exact.error;
  EXPECT_EQ(exact.access, Access::kPartiallyAccessible);
  EXPECT_NEAR(exact.accessible_fraction, 1 - w * 100 / 8000, 1e-6);
  EXPECT_LT(rays.accessible_fraction, 1.0);
  EXPECT_GE(rays.accessible_fraction, exact.accessible_fraction - 1e-9);
  // Without twins the interior decides: fully accessible, and only hybrid
  // (which sends "wire_only" faces) finds the undercut.
  LoadParams no_twins = sparse_samples();
  no_twins.strip_inset_relative = 0;
  const Floor g = floor_of(w, no_twins);
  ASSERT_GT(nearest_interior(g), w);
  const RayScene scene_g(g.part.mesh);
  const FaceAccess plain =
      classify_accessibility(g.part, scene_g, d).faces[g.id - 1];
  EXPECT_EQ(plain.access, Access::kFullyAccessible);
  EXPECT_TRUE(has_reason(plain, Reason::kWireOnly));
  EXPECT_TRUE(hybrid_sends(plain));
}

TEST(WireStrip, AShadowNarrowerThanTheTwinsInsetIsLeftToHybrid) {
  const double w = 0.008;  // beyond the wire samples, short of the twins
  const Floor f = floor_of(w, sparse_samples());
  ASSERT_GT(f.id, 0);
  ASSERT_GT(nearest_interior(f), w);
  const RayScene scene(f.part.mesh);
  const FaceAccess rays =
      classify_accessibility(f.part, scene, {0, 0, 1}).faces[f.id - 1];
  EXPECT_EQ(rays.access, Access::kFullyAccessible);
  EXPECT_TRUE(has_reason(rays, Reason::kWireOnly));
  EXPECT_FALSE(has_reason(rays, Reason::kWireStrip));
  EXPECT_TRUE(hybrid_sends(rays));
  // A wall that rises straight from the floor's edge shadows nothing.
  const Floor flush = floor_of(0, sparse_samples());
  const RayScene scene_flush(flush.part.mesh);
  const FaceAccess none =
      classify_accessibility(flush.part, scene_flush, {0, 0, 1})
          .faces[flush.id - 1];
  EXPECT_EQ(none.access, Access::kFullyAccessible);
  EXPECT_FALSE(has_reason(none, Reason::kWireStrip));
}

}  // namespace
}  // namespace demold
