// Ray-layer tests on procedural meshes: hits, misses, face ids, precision far
// from the origin, and packets against single rays.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "box_mesh.hpp"
#include "demold/rays.hpp"

namespace demold {
namespace {

using testing::box_mesh;

TEST(BoxMesh, IsOutwardWound) {
  const TaggedMesh m = box_mesh({0, 0, 0}, {1, 2, 3});
  // Each face's normal points away from the centre.
  const Vec3 c{0.5, 1, 1.5};
  for (size_t t = 0; t < m.triangle_count(); ++t)
    EXPECT_GT(dot(m.triangle_normal(t), m.triangle_centroid(t) - c), 0) << t;
}

TEST(RayScene, HitsTheFaceBelowAndReportsItsId) {
  const TaggedMesh m = box_mesh({0, 0, 0}, {10, 10, 10});
  RayScene scene(m);
  const RayHit h = scene.intersect(Ray{{3, 4, 25}, {0, 0, -1}});
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.face, 6);
  EXPECT_NEAR(h.t, 15.0, 1e-4);
  EXPECT_GE(h.edge_closeness, 0.0f);
}

TEST(RayScene, MissesWhenPointingAway) {
  const TaggedMesh m = box_mesh({0, 0, 0}, {10, 10, 10});
  RayScene scene(m);
  EXPECT_FALSE(scene.intersect(Ray{{3, 4, 25}, {0, 0, 1}}).hit());
  EXPECT_FALSE(scene.intersect(Ray{{13, 4, 5}, {0, 0, -1}}).hit());
}

// Debian's Embree asserts that rays are finite and aborts the process: a ray
// it would reject meets nothing instead, alone or in a bundle, and leaves
// the other rays of its bundle as they are.
TEST(RayScene, ARayEmbreeWouldRejectMeetsNothing) {
  const TaggedMesh m = box_mesh({0, 0, 0}, {10, 10, 10});
  RayScene scene(m);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Ray> bad = {Ray{{3, 4, -inf}, {0, 0, 1}},
                                Ray{{3, nan, 25}, {0, 0, -1}},
                                Ray{{3, 4, 25}, {0, 0, nan}}};
  for (const Ray& r : bad) EXPECT_FALSE(scene.intersect(r).hit());
  std::vector<Ray> bundle(8, Ray{{3, 4, 25}, {0, 0, -1}});
  bundle[2] = bad[0];
  bundle[5] = bad[1];
  std::vector<RayHit> hits;
  scene.intersect(bundle, hits);
  ASSERT_EQ(hits.size(), bundle.size());
  for (size_t i = 0; i < hits.size(); ++i)
    EXPECT_EQ(hits[i].hit(), i != 2 && i != 5) << i;
}

TEST(RayScene, RespectsTheRayInterval) {
  const TaggedMesh m = box_mesh({0, 0, 0}, {10, 10, 10});
  RayScene scene(m);
  Ray r{{3, 4, 25}, {0, 0, -1}};
  r.t_far = 14.0f;
  EXPECT_FALSE(scene.intersect(r).hit());
  r.t_far = 16.0f;
  EXPECT_TRUE(scene.intersect(r).hit());
}

TEST(RayScene, FromInsideHitsTheFarWall) {
  // A ray that starts inside the material sees the back of a face: the
  // classification layer relies on getting that face and its distance.
  const TaggedMesh m = box_mesh({0, 0, 0}, {10, 10, 10});
  RayScene scene(m);
  const RayHit h = scene.intersect(Ray{{5, 5, 5}, {1, 0, 0}});
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.face, 2);
  EXPECT_NEAR(h.t, 5.0, 1e-4);
}

TEST(RayScene, KeepsPrecisionFarFromTheOrigin) {
  // Single precision at 1e6 mm has a 0.06 mm ulp; recentring keeps hits exact.
  const Vec3 off{1e6, -2e6, 5e5};
  const TaggedMesh m = box_mesh(off, off + Vec3{1, 1, 1});
  RayScene scene(m);
  const RayHit h =
      scene.intersect(Ray{off + Vec3{0.5, 0.5, 1.001}, {0, 0, -1}});
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.face, 6);
  EXPECT_NEAR(h.t, 0.001, 1e-5);
}

TEST(RayScene, FlagsHitsNearASharedEdge) {
  const TaggedMesh m = box_mesh({0, 0, 0}, {10, 10, 10});
  RayScene scene(m);
  // The top face is split along its diagonal (0,0)-(10,10): a ray through it
  // lands on an edge shared by two triangles of face 6.
  const RayHit h = scene.intersect(Ray{{5, 5, 20}, {0, 0, -1}});
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.face, 6);
  EXPECT_LT(h.edge_closeness, 1e-4f);
}

TEST(RayScene, BundlesEqualSingleRays) {
  // Two boxes, one floating over the other, and 1001 random vertical rays:
  // packets (8 wide, with a ragged last packet) must match single rays.
  TaggedMesh m = box_mesh({0, 0, 0}, {10, 10, 2});
  const TaggedMesh top = box_mesh({2, 2, 5}, {6, 6, 7});
  const uint32_t base = static_cast<uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), top.vertices.begin(), top.vertices.end());
  for (size_t t = 0; t < top.triangle_count(); ++t) {
    const auto& tr = top.triangles[t];
    m.triangles.push_back({tr[0] + base, tr[1] + base, tr[2] + base});
    m.triangle_face.push_back(top.triangle_face[t] + 6);
  }
  RayScene scene(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 11);
  std::vector<Ray> rays;
  for (int i = 0; i < 1001; ++i)
    rays.push_back(Ray{{u(rng), u(rng), 2.5}, {0, 0, 1}});
  std::vector<RayHit> hits;
  scene.intersect(rays, hits);
  ASSERT_EQ(hits.size(), rays.size());
  int blocked = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    const RayHit one = scene.intersect(rays[i]);
    EXPECT_EQ(hits[i].face, one.face) << i;
    const Vec3 o = rays[i].origin;
    const bool under_top = o.x > 2 && o.x < 6 && o.y > 2 && o.y < 6;
    if (std::abs(o.x - 2) > 1e-3 && std::abs(o.x - 6) > 1e-3 &&
        std::abs(o.y - 2) > 1e-3 && std::abs(o.y - 6) > 1e-3) {
      EXPECT_EQ(hits[i].hit(), under_top) << i;
      if (under_top) {
        EXPECT_EQ(hits[i].face, 5 + 6);  // the floating box's bottom
        EXPECT_NEAR(hits[i].t, 2.5, 1e-4);
      }
    }
    blocked += hits[i].hit();
  }
  // 16/144 of the sampled square lies under the top box.
  EXPECT_NEAR(blocked / 1001.0, 16.0 / 144.0, 0.04);
}

TEST(RayScene, ObliqueBundlesEqualSingleRays) {
  // Parallel oblique rays through a box, some grazing past its edges.
  const TaggedMesh m = box_mesh({0, 0, 0}, {10, 20, 5});
  RayScene scene(m);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-15, 35);
  const Vec3 dir = normalized(Vec3{-0.39474, 0.0713925, -0.916015});
  std::vector<Ray> rays;
  for (int i = 0; i < 2000; ++i)
    rays.push_back(Ray{Vec3{u(rng), u(rng), 30}, dir});
  std::vector<RayHit> hits;
  scene.intersect(rays, hits);
  int n_hit = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    const RayHit one = scene.intersect(rays[i]);
    ASSERT_EQ(hits[i].face, one.face) << i;
    if (one.hit()) {
      ++n_hit;
      EXPECT_NEAR(hits[i].t, one.t, 1e-3) << i;
      // The hit point lies on the box's surface.
      const Vec3 p = rays[i].origin + dir * one.t;
      const double out =
          std::max({-p.x, p.x - 10, -p.y, p.y - 20, -p.z, p.z - 5});
      EXPECT_NEAR(out, 0.0, 1e-3) << i;
    }
  }
  EXPECT_GT(n_hit, 100);
}

TEST(RayScene, MixedDirectionBundlesEqualSingleRays) {
  // Perpendicular faces are probed by +d/-d pairs: packets then mix
  // opposite directions, which must not change any hit.
  const TaggedMesh m = box_mesh({0, 0, 0}, {10, 20, 5});
  RayScene scene(m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-5, 25);
  const Vec3 dir = normalized(Vec3{-0.39474, 0.0713925, -0.916015});
  std::vector<Ray> rays;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 o{u(rng), u(rng), u(rng) - 10};
    rays.push_back(Ray{o, dir});
    rays.push_back(Ray{o, -dir});
  }
  std::vector<RayHit> hits;
  scene.intersect(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    const RayHit one = scene.intersect(rays[i]);
    ASSERT_EQ(hits[i].face, one.face) << i;
    if (one.hit()) {
      EXPECT_NEAR(hits[i].t, one.t, 1e-3) << i;
    }
  }
}

TEST(RayScene, RaysInAFacePlaneAreNotBlockedByIt) {
  // A ray in the plane of the box's +x face but beside it, after a generic
  // rotation of everything: single precision alone reports spurious hits on
  // such coplanar triangles; the scene must skip them.
  const Vec3 k = normalized(Vec3{1, 2, 3});
  const double a = 0.7;
  auto rot = [&](const Vec3& v) {
    return v * std::cos(a) + cross(k, v) * std::sin(a) +
           k * (dot(k, v) * (1 - std::cos(a)));
  };
  TaggedMesh m = box_mesh({0, 0, 0}, {10, 20, 10});
  for (Vec3& v : m.vertices) v = rot(v);
  RayScene scene(m);
  std::vector<Ray> rays;
  for (int i = 0; i < 200; ++i) {
    const double y = -0.01 - 0.05 * i;  // beside the face, y < 0
    rays.push_back(Ray{rot({10, y, -5}), rot({0, 0, 1})});
    rays.push_back(Ray{rot({10, 20 - y, 15}), rot({0, 0, -1})});
  }
  std::vector<RayHit> hits;
  scene.intersect(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    EXPECT_FALSE(hits[i].hit()) << i << " face " << hits[i].face;
    EXPECT_FALSE(scene.intersect(rays[i]).hit()) << i;
  }
}

TEST(RayScene, EmptyMeshHitsNothing) {
  TaggedMesh m;
  RayScene scene(m);
  std::vector<RayHit> hits;
  scene.intersect({Ray{{0, 0, 0}, {0, 0, 1}}}, hits);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_FALSE(hits[0].hit());
}

}  // namespace
}  // namespace demold
