// ProbeOrigins (include/demold/ray_origin.hpp): the one ray-origin rule of the
// classification and the release checks, on a procedural "C" profile.
#include <gtest/gtest.h>

#include <cmath>

#include "demold/rays.hpp"
#include "demold/ray_origin.hpp"
#include "synthetic_part.hpp"

namespace demold {
namespace {

using testing::extruded_part;
using testing::Point2;

// Faces 1..8 as in test_classify_accessibility.cpp's c_profile: 1 the x = 0
// side, 4 the notch floor (z = 3), 8 the top (z = 10); 9, 10 the caps.
PartData c_part() {
  return extruded_part(
      {{0, 0}, {10, 0}, {10, 3}, {3, 3}, {3, 7}, {10, 7}, {10, 10}, {0, 10}},
      20);
}

TEST(ProbeOrigins, PlanesStartAtThePlanarOffsetPlusTheirLean) {
  const PartData part = c_part();
  const AccessParams params;
  const ProbeOrigins origins(part, params);
  const double planar = params.planar_offset_relative * part.scale();
  const FaceSample& top = part.faces[7].samples.at(0);
  EXPECT_NEAR(origins.normal_offset(7, top, {0, 0, 1}, false), planar, 1e-12);
  // The x = 0 wall along d: no lean, the planar offset.
  const FaceSample& wall = part.faces[0].samples.at(0);
  EXPECT_NEAR(origins.normal_offset(0, wall, {0, 0, 1}, true), planar, 1e-12);
  // Tilted 0.3 degrees towards the wall's normal (-x): the wall, 10 mm tall,
  // leans by 10 x tan(0.3 deg) over the start.
  const double a = 0.3 * M_PI / 180;
  const Vec3 u{-std::sin(a), 0, std::cos(a)};
  const double height = 10 * std::cos(a) + 0 * std::sin(a);
  EXPECT_NEAR(origins.normal_offset(0, wall, u, true),
              planar + height * std::tan(a), 1e-9);
  // The origin is the point moved along its normal, then across it.
  const Vec3 o = origins.origin(7, top, {0, 0, 1}, false);
  EXPECT_NEAR(dot(o - top.point, top.normal), planar, 1e-12);
}

TEST(ProbeOrigins, JitterStaysInsideTheFaceNextToAnEdge) {
  const PartData part = c_part();
  const ProbeOrigins origins(part, AccessParams{});
  const double full = AccessParams{}.sideways_jitter_relative * part.scale();
  // A sample of the notch floor (face 4, z = 3, x 3..10) 1e-5 mm from its
  // concave edge with the back wall (x = 3): the shift stays within a
  // quarter of that, off the wall, though the full jitter is larger.
  const FaceData& floor = part.faces[3];
  ASSERT_GT(full, 4e-5);
  bool tried = false;
  for (uint32_t t : floor.triangles) {
    const auto& tr = part.mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = part.mesh.vertices[tr[k]];
      const Vec3& b = part.mesh.vertices[tr[(k + 1) % 3]];
      if (std::abs(a.x - 3) > 1e-9 || std::abs(b.x - 3) > 1e-9) continue;
      FaceSample s;
      s.point = (a + b) * 0.5 + Vec3{1e-5, 0, 0};
      s.normal = {0, 0, 1};
      s.triangle = t;
      const Vec3 j = origins.jitter(3, s);
      EXPECT_NEAR(dot(j, s.normal), 0, 1e-15);
      EXPECT_LE(norm(j), 0.25e-5 + 1e-12);
      EXPECT_GT(norm(j), 0);
      tried = true;
    }
  }
  ASSERT_TRUE(tried) << "no floor triangle on the edge x = 3";
  // Far from every edge the full jitter.
  FaceSample mid;
  mid.point = {6.5, 10, 3};
  mid.normal = {0, 0, 1};
  for (uint32_t t : floor.triangles) {
    const auto& tr = part.mesh.triangles[t];
    const Vec3 &p0 = part.mesh.vertices[tr[0]], &p1 = part.mesh.vertices[tr[1]],
               &p2 = part.mesh.vertices[tr[2]];
    const auto side = [&](const Vec3& a, const Vec3& b) {
      return (b.x - a.x) * (mid.point.y - a.y) -
             (b.y - a.y) * (mid.point.x - a.x);
    };
    const double s0 = side(p0, p1), s1 = side(p1, p2), s2 = side(p2, p0);
    if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0))
      mid.triangle = t;
  }
  EXPECT_NEAR(norm(origins.jitter(3, mid)), full, 1e-12);
}

TEST(ProbeOrigins, CrossesOnlyTheChordalBand) {
  const PartData part = c_part();
  const RayScene scene(part.mesh);
  const ProbeOrigins origins(part, AccessParams{});
  const double deflection = part.deflection_or_default();
  // Just under the top (z = 10): its facet is met from behind within the
  // band and crossed, the ray is free. Deep in the material: blocked.
  std::vector<Ray> rays{Ray{{1.3, 7.1, 10 - 0.2 * deflection}, {0, 0, 1}},
                        Ray{{1.3, 7.1, 5}, {0, 0, 1}}};
  std::vector<RayHit> hits;
  origins.trace(scene, rays, hits);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_FALSE(hits[0].hit());
  EXPECT_TRUE(hits[1].hit());
  EXPECT_EQ(hits[1].face, 8);
}

}  // namespace
}  // namespace demold
