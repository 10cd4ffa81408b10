// The ray phases of classify_accessibility (src/classify/ray_bundles.cpp,
// classify_accessibility.cpp's set_up_samples) on the C profile, each on its
// own: samples per region, the bundles' origins and directions, the crossing
// of back-facing facets, and the casts from closer.
#include <gtest/gtest.h>

#include <cmath>

#include "phase_fixture.hpp"

namespace demold {
namespace {

using namespace access_phases;
using testing::c_profile;
using testing::extruded_part;
using testing::PhaseFixture;

TEST(SetUpSamples, EveryTriangleHasItsRegionAndSampledRegionsNoExtra) {
  PhaseFixture f(extruded_part(c_profile(), 20));
  const SampleSet s = set_up_samples(*f.ctx);
  ASSERT_EQ(s.regions.size(), f.part.faces.size());
  for (size_t fi = 0; fi < f.part.faces.size(); ++fi) {
    ASSERT_EQ(s.regions[fi].size(), 1u) << fi;  // planar: one orientation
    EXPECT_TRUE(s.extra[fi].empty()) << fi;
    for (uint32_t t : f.part.faces[fi].triangles)
      EXPECT_EQ(s.region_of_triangle[t], 0) << fi;
  }
}

TEST(SetUpSamples, ARegionWithoutSamplesIsProbedAtItsLargestTriangles) {
  PartData part = extruded_part(c_profile(), 20);
  FaceData& floor = part.faces[3];  // face 4
  floor.samples.clear();
  PhaseFixture f(std::move(part));
  const SampleSet s = set_up_samples(*f.ctx);
  const std::vector<FaceSample>& extra = s.extra[3];
  const size_t n = std::min<size_t>(3, f.part.faces[3].triangles.size());
  ASSERT_EQ(extra.size(), n);
  double weight = 0;
  for (const FaceSample& e : extra) {
    EXPECT_NEAR(e.point.z, 3.0, 1e-9);  // on the floor
    EXPECT_NEAR(e.normal.z, 1.0, 1e-9);
    weight += e.weight;
    EXPECT_EQ(&s.at(f.part, 3, static_cast<uint32_t>(&e - extra.data())), &e);
  }
  EXPECT_NEAR(weight, s.regions[3][0].area, 1e-9);
  EXPECT_NEAR(s.regions[3][0].area, 7.0 * 20.0, 1e-6);
}

TEST(BuildRayBundles, DirectedFacesCastOneRayPerpendicularOnesTwo) {
  PhaseFixture f(extruded_part(c_profile(), 20));
  const SampleSet s = set_up_samples(*f.ctx);
  const RayBundle b = build_ray_bundles(*f.ctx, s);
  ASSERT_EQ(b.rays.size(), b.probes.size());
  ASSERT_EQ(b.probe_begin.size(), f.part.faces.size() + 1);
  EXPECT_EQ(b.probe_begin.back(), b.probes.size());
  for (uint32_t fi = 0; fi < f.part.faces.size(); ++fi) {
    const Orientation o = s.regions[fi][0].orientation;
    for (size_t i = b.probe_begin[fi]; i < b.probe_begin[fi + 1]; ++i) {
      ASSERT_EQ(b.probes[i].face, fi);
      const Ray& r = b.rays[i];
      const FaceSample& sample = s.at(f.part, fi, b.probes[i].sample);
      const Vec3 off = r.origin - sample.point;
      // Planar faces start planar_offset out (plus the plane's lean over
      // its height, none here), shifted sideways by at most the jitter.
      EXPECT_NEAR(dot(off, sample.normal), (f.ctx->params.planar_offset_relative * f.ctx->size), 1e-9) << fi;
      const Vec3 across = off - sample.normal * dot(off, sample.normal);
      EXPECT_LE(norm(across), (f.ctx->params.sideways_jitter_relative * f.ctx->size) * (1 + 1e-9)) << fi;
      if (o == Orientation::kPerpendicular) {
        ASSERT_LT(i + 1, b.probe_begin[fi + 1]);
        EXPECT_DOUBLE_EQ(r.direction.z, 1.0);
        EXPECT_DOUBLE_EQ(b.rays[i + 1].direction.z, -1.0);
        EXPECT_EQ(norm(b.rays[i + 1].origin - r.origin), 0.0);
        ++i;
      } else {
        EXPECT_DOUBLE_EQ(r.direction.z,
                         o == Orientation::kPositive ? 1.0 : -1.0);
      }
    }
  }
  // Every sample of the top face was cast, none across the silhouette.
  EXPECT_EQ(b.probe_begin[8] - b.probe_begin[7],
            f.part.faces[7].samples.size());
  EXPECT_EQ(b.tallies[7][0].skipped_across_silhouette, 0);
  EXPECT_DOUBLE_EQ(b.tallies[7][0].max_abs_nd, 1.0);
}

TEST(CrossBackFacets, CrossesAFacetWithinTheBandOnly) {
  PhaseFixture f(extruded_part(c_profile(), 20));
  const double band = ((f.ctx->params.origin_offset_deflections + 1) * f.ctx->deflection);
  // Just under the top (z = 10) inside the upper arm, and deep inside it.
  std::vector<Ray> cast = {Ray{{1, 10, 10 - 0.5 * band}, {0, 0, 1}},
                           Ray{{1, 10, 8.5}, {0, 0, 1}}};
  std::vector<RayHit> hits;
  f.scene->intersect(cast, hits);
  ASSERT_TRUE(hits[0].hit());
  ASSERT_TRUE(hits[1].hit());
  std::vector<char> crossed(2, 0);
  EXPECT_EQ(cross_back_facets(*f.ctx, cast, hits, &crossed), 1u);
  EXPECT_FALSE(hits[0].hit());  // on past the top: free
  EXPECT_EQ(crossed[0], 1);
  EXPECT_TRUE(hits[1].hit());  // real material: stays blocked
  EXPECT_EQ(hits[1].face, 8);
  EXPECT_EQ(crossed[1], 0);
}

TEST(CrossBackFacets, NoneWhenCrossingsAreOff) {
  AccessParams params;
  params.max_back_crossings = 0;
  PhaseFixture f(extruded_part(c_profile(), 20), {0, 0, 1}, params);
  std::vector<Ray> cast = {Ray{{1, 10, 10 - 0.5 * ((f.ctx->params.origin_offset_deflections + 1) * f.ctx->deflection)}, {0, 0, 1}}};
  std::vector<RayHit> hits;
  f.scene->intersect(cast, hits);
  EXPECT_EQ(cross_back_facets(*f.ctx, cast, hits, nullptr), 0u);
  EXPECT_TRUE(hits[0].hit());
}

// A floor ray whose origin was pushed into the upper arm (as an offset past a
// concave edge does) starts inside; from a quarter of that offset it starts
// in the notch and meets the ceiling from the front, which stands for it.
TEST(RecastDoubtfulStarts, ARayStartedInsideTakesTheCastFromCloser) {
  PhaseFixture f(extruded_part(c_profile(), 20));
  const SampleSet s = set_up_samples(*f.ctx);
  RayBundle b = build_ray_bundles(*f.ctx, s);
  const size_t i = b.probe_begin[3];  // the floor's first ray
  const FaceSample& sample = s.at(f.part, 3, b.probes[i].sample);
  ASSERT_GT(sample.point.x, 3.5);                         // under the upper arm
  b.rays[i].origin = sample.point + sample.normal * 5.0;  // z = 8
  trace_ray_bundles(*f.ctx, b);
  ASSERT_TRUE(f.ctx->starts_inside(b.rays[i], b.hits[i]));
  const size_t before = b.ray_count;
  recast_doubtful_starts(*f.ctx, s, b);
  EXPECT_GT(b.ray_count, before);
  EXPECT_EQ(b.recast[i], kFromInside);
  EXPECT_EQ(b.crossed_back[i], 1);
  EXPECT_NEAR(b.rays[i].origin.z, 3 + 0.25 * 5.0, 1e-9);
  ASSERT_TRUE(b.hits[i].hit());
  EXPECT_EQ(b.hits[i].face, 6);
  // The other floor rays started in the notch: not recast.
  for (size_t k = i + 1; k < b.probe_begin[4]; ++k)
    EXPECT_EQ(b.recast[k], kNotRecast) << k;
  EXPECT_EQ(b.first_origin[i].z, 8.0);
}

// The floor taken as curved, its rays starting 8 mm out (above the part):
// free; from a quarter of that (z = 5) they meet the ceiling, which faces
// them: offset_sensitive, and the hit is taken.
TEST(RecastFreeFromCloser, AFreeRayThatMeetsAFacingFaceFromCloserIsBlocked) {
  PartData part = extruded_part(c_profile(), 20);
  part.faces[3].surface = SurfaceType::kOther;
  AccessParams params;
  params.origin_offset_deflections = 8.0 / part.deflection_or_default();
  PhaseFixture f(std::move(part), {0, 0, 1}, params);
  const SampleSet s = set_up_samples(*f.ctx);
  RayBundle b = build_ray_bundles(*f.ctx, s);
  trace_ray_bundles(*f.ctx, b);
  recast_doubtful_starts(*f.ctx, s, b);
  int under_arm = 0;
  for (size_t i = b.probe_begin[3]; i < b.probe_begin[4]; ++i) {
    const FaceSample& sample = s.at(f.part, 3, b.probes[i].sample);
    if (sample.point.x <= 3.01) continue;  // by the back wall's foot
    ASSERT_EQ(b.offset_sensitive[i], 0) << i;
    ASSERT_FALSE(b.hits[i].hit()) << i;  // from z = 11: over the part
    ++under_arm;
  }
  ASSERT_GT(under_arm, 0);
  recast_free_from_closer(*f.ctx, s, b);
  for (size_t i = b.probe_begin[3]; i < b.probe_begin[4]; ++i) {
    const FaceSample& sample = s.at(f.part, 3, b.probes[i].sample);
    if (sample.point.x <= 3.01) continue;
    EXPECT_EQ(b.offset_sensitive[i], 1) << i;
    ASSERT_TRUE(b.hits[i].hit()) << i;
    EXPECT_EQ(b.hits[i].face, 6) << i;
    EXPECT_NEAR(b.rays[i].origin.z, 5.0, 1e-6) << i;
  }
  // The top face is planar: its rays are not cast again.
  for (size_t i = b.probe_begin[7]; i < b.probe_begin[8]; ++i)
    EXPECT_EQ(b.offset_sensitive[i], 0);
}

}  // namespace
}  // namespace demold
