// Interior and outer-wire samples (and the wire samples' strip twins): on
// the exact surface, with exact outward normals, weighted by area, spread
// evenly, and the same on every run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "brep/prepare.hpp"
#include "demold/brep.hpp"
#include "test_shapes.hpp"

namespace demold {
namespace {

int count_interior(const FaceData& face) {
  return static_cast<int>(
      std::count_if(face.samples.begin(), face.samples.end(),
                    [](const FaceSample& s) { return s.interior(); }));
}

int count_wire(const FaceData& face) {
  return static_cast<int>(
      std::count_if(face.samples.begin(), face.samples.end(),
                    [](const FaceSample& s) { return s.on_outer_wire; }));
}

/// Every sample sits in a triangle of its own face, near it (within the
/// deflection), with a unit normal; interior samples come first, and each
/// twin right after its wire sample, in the same triangle, deeper in.
void expect_samples_well_formed(const PartData& part) {
  for (const FaceData& face : part.faces) {
    bool wire_seen = false;
    for (size_t i = 0; i < face.samples.size(); ++i) {
      const FaceSample& s = face.samples[i];
      if (s.on_outer_wire) wire_seen = true;
      EXPECT_FALSE(wire_seen && s.interior())
          << "face " << face.id << ": interior sample after wire samples";
      EXPECT_FALSE(s.on_outer_wire && s.strip_twin);
      if (s.strip_twin) {
        ASSERT_GT(i, 0u);
        const FaceSample& wire = face.samples[i - 1];
        EXPECT_TRUE(wire.on_outer_wire) << "face " << face.id;
        EXPECT_EQ(wire.triangle, s.triangle);
        EXPECT_GE(s.inset, 3 * wire.inset);
      }
      ASSERT_LT(s.triangle, part.mesh.triangles.size());
      EXPECT_EQ(part.mesh.triangle_face[s.triangle], face.id);
      EXPECT_NEAR(norm(s.normal), 1.0, 1e-9);
      // On a plane the sample is in its triangle, not merely near it.
      const double tolerance = face.surface == SurfaceType::kPlane
                                   ? 1e-9 * part.size()
                                   : part.deflection * 1.01 + 1e-9;
      EXPECT_LE(test::distance_to_triangle(part.mesh, s.triangle, s.point),
                tolerance)
          << "face " << face.id << (s.on_outer_wire ? " wire" : " interior");
      EXPECT_EQ(s.weight == 0, !s.interior());
    }
  }
}

TEST(FaceSamples, BoxSamplesAreExact) {
  LoadParams params;
  params.samples_per_solid = 3000;
  const PartData part =
      prepare_solid(test::make_box(10, 20, 30), 1, params, nullptr);
  expect_samples_well_formed(part);
  const double inset = params.wire_inset_relative * part.size();
  const double strip_inset = params.strip_inset_relative * part.size();
  double total_area = 0;
  for (const FaceData& face : part.faces) total_area += face.area;
  const Vec3 centre{5, 10, 15};

  for (const FaceData& face : part.faces) {
    // The face's constant axis and side from its bbox.
    const Vec3 size = face.bbox.size();
    const int axis = size.x < 1e-9 ? 0 : (size.y < 1e-9 ? 1 : 2);
    const double plane = face.bbox.lo[axis];
    const double sign = plane > centre[axis] ? 1.0 : -1.0;
    Vec3 expected_normal;
    if (axis == 0) expected_normal = {sign, 0, 0};
    if (axis == 1) expected_normal = {0, sign, 0};
    if (axis == 2) expected_normal = {0, 0, sign};

    const int interior = count_interior(face);
    const int wanted = static_cast<int>(
        std::lround(params.samples_per_solid * face.area / total_area));
    EXPECT_EQ(interior, std::clamp(wanted, params.min_samples_per_face,
                                   params.max_samples_per_face));
    EXPECT_EQ(count_wire(face),
              std::max(params.min_wire_samples, params.wire_samples_per_face));

    double weights = 0;
    for (const FaceSample& s : face.samples) {
      weights += s.weight;
      EXPECT_NEAR(s.point[axis], plane, 1e-9);
      // Axis-aligned to rounding.
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(s.normal[k], expected_normal[k], 1e-12);
      // Inside the face's rectangle.
      double to_boundary = 1e300;
      for (int k = 0; k < 3; ++k) {
        if (k == axis) continue;
        EXPECT_GE(s.point[k], face.bbox.lo[k] - 1e-12);
        EXPECT_LE(s.point[k], face.bbox.hi[k] + 1e-12);
        to_boundary = std::min({to_boundary, s.point[k] - face.bbox.lo[k],
                                face.bbox.hi[k] - s.point[k]});
      }
      if (s.on_outer_wire) {
        EXPECT_GT(to_boundary, 0);
        EXPECT_LE(to_boundary, 2 * inset);
      }
      // A box face is two triangles: every wire sample has its twin, at
      // the strip inset (or the corner of its triangle nearer than that).
      if (s.strip_twin) {
        EXPECT_GT(to_boundary, 2 * inset);
        EXPECT_LE(to_boundary, strip_inset * (1 + 1e-9));
        EXPECT_NEAR(s.inset, strip_inset, 1e-9 * part.size());
      }
    }
    EXPECT_EQ(static_cast<int>(face.samples.size()) - interior,
              2 * count_wire(face))
        << "face " << face.id;
    EXPECT_NEAR(weights, face.area, 1e-9 * face.area);
  }
}

TEST(FaceSamples, InteriorSamplesAreSpreadEvenly) {
  // One 100 x 100 face of a flat box: each quadrant gets about a quarter.
  LoadParams params;
  params.samples_per_solid = 100000;
  params.max_samples_per_face = 400;
  const PartData part =
      prepare_solid(test::make_box(100, 100, 1), 1, params, nullptr);
  for (const FaceData& face : part.faces) {
    if (face.area < 5000) continue;
    ASSERT_EQ(count_interior(face), 400);
    int quadrant[4] = {0, 0, 0, 0};
    for (const FaceSample& s : face.samples)
      if (s.interior())
        ++quadrant[(s.point.x > 50 ? 1 : 0) + (s.point.y > 50 ? 2 : 0)];
    for (int q : quadrant) {
      EXPECT_GE(q, 90);
      EXPECT_LE(q, 110);
    }
  }
}

TEST(FaceSamples, CylinderNormalsAreRadial) {
  const double r = 5, h = 20;
  const PartData part =
      prepare_solid(test::make_cylinder(r, h), 1, LoadParams{}, nullptr);
  expect_samples_well_formed(part);
  const double inset = LoadParams{}.wire_inset_relative * part.size();
  for (const FaceData& face : part.faces) {
    ASSERT_GT(count_interior(face), 0);
    for (const FaceSample& s : face.samples) {
      if (face.surface == SurfaceType::kCylinder) {
        const double radial = std::hypot(s.point.x, s.point.y);
        EXPECT_NEAR(radial, r, 1e-9);  // the exact surface, not the mesh
        EXPECT_NEAR(s.normal.x, s.point.x / radial, 1e-9);
        EXPECT_NEAR(s.normal.y, s.point.y / radial, 1e-9);
        EXPECT_NEAR(s.normal.z, 0, 1e-9);
        if (s.on_outer_wire) {
          const double to_cap = std::min(s.point.z, h - s.point.z);
          EXPECT_GT(to_cap, 0);
          EXPECT_LE(to_cap, 2 * inset);
        }
      } else {
        const bool top = s.point.z > h / 2;
        EXPECT_NEAR(s.point.z, top ? h : 0, 1e-9);
        EXPECT_NEAR(s.normal.z, top ? 1 : -1, 1e-12);
        if (s.on_outer_wire) {
          const double to_rim = r - std::hypot(s.point.x, s.point.y);
          EXPECT_GT(to_rim, 0);
          EXPECT_LE(to_rim, 2 * inset + part.deflection);
        }
      }
    }
  }
}

TEST(FaceSamples, CountsAreClamped) {
  LoadParams few;
  few.samples_per_solid = 1;
  few.min_samples_per_face = 5;
  LoadParams many;
  many.samples_per_solid = 1000000;
  many.max_samples_per_face = 50;
  const TopoDS_Shape solid = test::make_boss_box();
  for (const auto& [params, expected] : {std::pair{few, 5}, {many, 50}}) {
    const PartData part = prepare_solid(solid, 1, params, nullptr);
    for (const FaceData& face : part.faces)
      EXPECT_EQ(count_interior(face), expected) << "face " << face.id;
  }
}

TEST(FaceSamples, TinyFaceWithFewTrianglesGetsMinimum) {
  // A 0.01 mm step on a 100 mm box: its side faces have about two triangles.
  LoadParams params;
  params.samples_per_solid = 20;
  const PartData part =
      prepare_solid(test::make_box(100, 100, 0.01), 1, params, nullptr);
  for (const FaceData& face : part.faces) {
    EXPECT_GE(count_interior(face), params.min_samples_per_face);
    // Distinct points even when they share a triangle.
    for (size_t i = 1; i < face.samples.size(); ++i)
      EXPECT_GT(norm(face.samples[i].point - face.samples[i - 1].point), 0);
  }
}

TEST(FaceSamples, Deterministic) {
  test::TempDir dir;
  const std::string path = dir.file("boss.step");
  test::write_shape(test::make_boss_box(), path);
  const LoadResult first = load_part(path);
  const LoadResult second = load_part(path);
  ASSERT_EQ(first.solids.size(), 1u);
  ASSERT_EQ(second.solids.size(), 1u);
  const PartData& a = first.solids[0];
  const PartData& b = second.solids[0];
  ASSERT_EQ(a.faces.size(), b.faces.size());
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (size_t f = 0; f < a.faces.size(); ++f) {
    ASSERT_EQ(a.faces[f].samples.size(), b.faces[f].samples.size());
    for (size_t i = 0; i < a.faces[f].samples.size(); ++i) {
      const FaceSample& s = a.faces[f].samples[i];
      const FaceSample& t = b.faces[f].samples[i];
      EXPECT_EQ(s.point.x, t.point.x);
      EXPECT_EQ(s.point.y, t.point.y);
      EXPECT_EQ(s.point.z, t.point.z);
      EXPECT_EQ(s.normal.z, t.normal.z);
      EXPECT_EQ(s.triangle, t.triangle);
    }
  }
}

}  // namespace
}  // namespace demold
