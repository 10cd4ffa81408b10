// load_part and prepare_solid end to end on procedural solids written to
// STEP, BREP and IGES files: face ids, exact areas, the tagged mesh.
#include <gtest/gtest.h>

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Builder.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Compound.hxx>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gp_Ax2.hxx>
#include <gp_Trsf.hxx>
#include <iterator>
#include <vector>

#include "brep/prepare.hpp"
#include "demold/brep.hpp"
#include "test_shapes.hpp"

namespace demold {
namespace {

using test::TempDir;

constexpr double kPi = 3.14159265358979323846;

/// Checks that hold for any prepared solid: ids, tags, triangle lists.
void expect_consistent(const PartData& part) {
  ASSERT_FALSE(part.faces.empty());
  const TaggedMesh& mesh = part.mesh;
  ASSERT_EQ(mesh.triangle_face.size(), mesh.triangles.size());
  for (size_t i = 0; i < part.faces.size(); ++i)
    EXPECT_EQ(part.faces[i].id, static_cast<FaceId>(i + 1));
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    ASSERT_GE(mesh.triangle_face[t], 1);
    ASSERT_LE(mesh.triangle_face[t], static_cast<FaceId>(part.faces.size()));
    for (uint32_t v : mesh.triangles[t]) ASSERT_LT(v, mesh.vertices.size());
  }
  size_t listed = 0;
  for (const FaceData& face : part.faces) {
    ASSERT_EQ(face.triangle_normals.size(), face.triangles.size());
    listed += face.triangles.size();
    for (size_t j = 0; j < face.triangles.size(); ++j) {
      const uint32_t t = face.triangles[j];
      ASSERT_LT(t, mesh.triangles.size());
      EXPECT_EQ(mesh.triangle_face[t], face.id);
      // Exact normals and winding agree: both point out of the material.
      const Vec3 facet = mesh.triangle_normal(t);
      if (norm(facet) > 0) {
        EXPECT_GT(dot(facet, face.triangle_normals[j]), 0.5)
            << "face " << face.id << " triangle " << t;
      }
      EXPECT_NEAR(norm(face.triangle_normals[j]), 1.0, 1e-9);
    }
  }
  EXPECT_EQ(listed, mesh.triangles.size());
  EXPECT_EQ(part.graph.face_count, static_cast<int32_t>(part.faces.size()));
  EXPECT_EQ(part.graph.incident.size(), part.faces.size() + 1);
}

/// Face i of `part` and face i of MapShapes(solid) are the same face.
void expect_map_shapes_order(const TopoDS_Shape& solid, const PartData& part) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  ASSERT_EQ(faces.Extent(), static_cast<int>(part.faces.size()));
  const double tolerance = 2 * part.deflection + 1e-6;
  for (int i = 1; i <= faces.Extent(); ++i) {
    const BBox exact = test::exact_bbox(faces(i));
    const BBox& meshed = part.faces[i - 1].bbox;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(meshed.lo[k], exact.lo[k], tolerance) << "face " << i;
      EXPECT_NEAR(meshed.hi[k], exact.hi[k], tolerance) << "face " << i;
    }
  }
}

TEST(LoadPart, BoxFromStep) {
  TempDir dir;
  const std::string path = dir.file("box.step");
  test::write_shape(test::make_box(10, 20, 30), path);
  const LoadResult result = load_part(path);
  EXPECT_EQ(result.format, "step");
  ASSERT_EQ(result.solids.size(), 1u);
  EXPECT_TRUE(result.solid_errors.empty());
  const PartData& part = result.solids[0];
  EXPECT_EQ(part.solid_index, 1);
  ASSERT_EQ(part.faces.size(), 6u);
  expect_consistent(part);
  for (const FaceData& face : part.faces) {
    EXPECT_EQ(face.surface, SurfaceType::kPlane);
    // The face's area is the product of its two non-zero extents.
    const Vec3 s = face.bbox.size();
    const double analytic = std::max({s.x * s.y, s.y * s.z, s.x * s.z});
    EXPECT_NEAR(face.area, analytic, 1e-3 * analytic) << "face " << face.id;
  }
  EXPECT_NEAR(part.bbox.diagonal(), std::sqrt(100.0 + 400 + 900), 1e-6);
  EXPECT_NEAR(part.deflection, 1e-3 * part.bbox.diagonal(),
              1e-3 * part.bbox.diagonal() * 0.05);
  std::string why;
  EXPECT_TRUE(test::mesh_is_closed(part.mesh, &why)) << why;
  EXPECT_NEAR(test::mesh_volume(part.mesh), 6000, 60);
  EXPECT_GT(result.timings.read, 0);
  EXPECT_GT(result.timings.tessellate, 0);
}

TEST(LoadPart, CylinderFromBrep) {
  TempDir dir;
  const std::string path = dir.file("cylinder.BREP");  // extension any case
  test::write_shape(test::make_cylinder(5, 20), dir.file("cylinder.brep"));
  std::filesystem::rename(dir.file("cylinder.brep"), path);
  const LoadResult result = load_part(path);
  EXPECT_EQ(result.format, "brep");
  ASSERT_EQ(result.solids.size(), 1u);
  const PartData& part = result.solids[0];
  ASSERT_EQ(part.faces.size(), 3u);
  expect_consistent(part);
  int cylinders = 0, planes = 0;
  for (const FaceData& face : part.faces) {
    if (face.surface == SurfaceType::kCylinder) {
      ++cylinders;
      EXPECT_NEAR(face.area, 2 * kPi * 5 * 20, 1e-3 * 2 * kPi * 5 * 20);
    } else if (face.surface == SurfaceType::kPlane) {
      ++planes;
      EXPECT_NEAR(face.area, kPi * 25, 1e-3 * kPi * 25);
    }
  }
  EXPECT_EQ(cylinders, 1);
  EXPECT_EQ(planes, 2);
  std::string why;
  EXPECT_TRUE(test::mesh_is_closed(part.mesh, &why)) << why;
  const double volume = kPi * 25 * 20;
  EXPECT_NEAR(test::mesh_volume(part.mesh), volume, 0.01 * volume);
}

TEST(LoadPart, BoxFromIges) {
  TempDir dir;
  const std::string path = dir.file("box.igs");
  test::write_shape(test::make_box(10, 20, 30), path);
  const LoadResult result = load_part(path);
  EXPECT_EQ(result.format, "iges");
  ASSERT_EQ(result.solids.size(), 1u);
  const PartData& part = result.solids[0];
  ASSERT_EQ(part.faces.size(), 6u);
  expect_consistent(part);
  EXPECT_NEAR(test::mesh_volume(part.mesh), 6000, 60);
}

TEST(LoadPart, StepInMetresIsReadInMillimetres) {
  // The same numbers declared in metres instead of millimetres must come
  // out 1000 times larger.
  TempDir dir;
  test::write_shape(test::make_box(10, 20, 30), dir.file("box_mm.step"));
  std::ifstream in(dir.file("box_mm.step"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string mm = "SI_UNIT(.MILLI.,.METRE.)";
  const size_t at = text.find(mm);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, mm.size(), "SI_UNIT($,.METRE.)");
  std::ofstream(dir.file("box_m.step")) << text;

  const LoadResult in_mm = load_part(dir.file("box_mm.step"));
  const LoadResult in_m = load_part(dir.file("box_m.step"));
  ASSERT_EQ(in_mm.solids.size(), 1u);
  ASSERT_EQ(in_m.solids.size(), 1u);
  EXPECT_NEAR(in_mm.solids[0].bbox.size().z, 30, 1e-6);
  EXPECT_NEAR(in_m.solids[0].bbox.size().z, 30000, 1e-3);
}

TEST(LoadPart, SeveralSolidsInFileOrder) {
  TempDir dir;
  const std::string path = dir.file("two.brep");
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  builder.Add(compound, test::make_box(1, 1, 1));
  builder.Add(compound, test::make_cylinder(2, 3));
  test::write_shape(compound, path);
  const LoadResult result = load_part(path);
  ASSERT_EQ(result.solids.size(), 2u);
  EXPECT_EQ(result.solids[0].solid_index, 1);
  EXPECT_EQ(result.solids[1].solid_index, 2);
  EXPECT_EQ(result.solids[0].faces.size(), 6u);
  EXPECT_EQ(result.solids[1].faces.size(), 3u);
  // Timings are summed over the solids.
  EXPECT_GT(result.timings.sample, 0);
}

TEST(PrepareSolid, FaceIdsFollowMapShapes) {
  for (const TopoDS_Shape& solid :
       {test::make_l_block(), test::make_pocket_box(), test::make_boss_box(),
        test::make_filleted_box()}) {
    LoadTimings timings;
    const PartData part = prepare_solid(solid, 7, LoadParams{}, &timings);
    EXPECT_EQ(part.solid_index, 7);
    expect_consistent(part);
    expect_map_shapes_order(solid, part);
    std::string why;
    EXPECT_TRUE(test::mesh_is_closed(part.mesh, &why)) << why;
    EXPECT_GT(test::mesh_volume(part.mesh), 0);
    EXPECT_GT(timings.tessellate, 0);
  }
}

TEST(PrepareSolid, AreasMatchAnalyticOnBoolean) {
  // L-block: 2 L faces of 300, outer walls 20x10 (x2), inner walls 10x10 (x2),
  // and two 10x10 end walls.
  const PartData part =
      prepare_solid(test::make_l_block(), 1, LoadParams{}, nullptr);
  ASSERT_EQ(part.faces.size(), 8u);
  std::vector<double> areas;
  for (const FaceData& face : part.faces) areas.push_back(face.area);
  std::sort(areas.begin(), areas.end());
  const std::vector<double> expected = {100, 100, 100, 100, 200, 200, 300, 300};
  for (size_t i = 0; i < areas.size(); ++i)
    EXPECT_NEAR(areas[i], expected[i], 1e-3 * expected[i]);
  EXPECT_NEAR(test::mesh_volume(part.mesh), 3000, 30);
}

/// Area of the one face of `part` of surface type `type`.
double area_of(const PartData& part, SurfaceType type) {
  double area = 0;
  int found = 0;
  for (const FaceData& face : part.faces)
    if (face.surface == type) {
      area += face.area;
      ++found;
    }
  EXPECT_EQ(found, 1) << surface_type_name(type);
  return area;
}

TEST(PrepareSolid, CurvedAreasMatchAnalytic) {
  // Curved faces are integrated over the mesh (see surface_area.cpp): poles,
  // seams, apexes and B-splines must not spoil it.
  const LoadParams params;
  const PartData sphere =
      prepare_solid(BRepPrimAPI_MakeSphere(5).Shape(), 1, params, nullptr);
  EXPECT_NEAR(area_of(sphere, SurfaceType::kSphere), 4 * kPi * 25,
              1e-4 * 4 * kPi * 25);
  EXPECT_NEAR(test::mesh_volume(sphere.mesh), 4.0 / 3 * kPi * 125,
              0.01 * 4.0 / 3 * kPi * 125);

  const PartData torus =
      prepare_solid(BRepPrimAPI_MakeTorus(10, 2).Shape(), 1, params, nullptr);
  EXPECT_NEAR(area_of(torus, SurfaceType::kTorus), 4 * kPi * kPi * 20,
              1e-4 * 4 * kPi * kPi * 20);

  const PartData cone =
      prepare_solid(BRepPrimAPI_MakeCone(5, 0, 10).Shape(), 1, params, nullptr);
  const double lateral = kPi * 5 * std::sqrt(25.0 + 100.0);
  EXPECT_NEAR(area_of(cone, SurfaceType::kCone), lateral, 1e-4 * lateral);

  const TopoDS_Shape nurbs =
      BRepBuilderAPI_NurbsConvert(test::make_cylinder(5, 20)).Shape();
  const PartData spline = prepare_solid(nurbs, 1, params, nullptr);
  double spline_area = 0;
  for (const FaceData& face : spline.faces) {
    EXPECT_EQ(face.surface, SurfaceType::kBSpline);
    spline_area += face.area;
  }
  const double total = 2 * kPi * 5 * 20 + 2 * kPi * 25;
  EXPECT_NEAR(spline_area, total, 1e-4 * total);
  EXPECT_NEAR(test::mesh_volume(spline.mesh), kPi * 25 * 20,
              0.01 * kPi * 25 * 20);
  for (const PartData* part : {&sphere, &torus, &cone, &spline}) {
    expect_consistent(*part);
    std::string why;
    EXPECT_TRUE(test::mesh_is_closed(part->mesh, &why)) << why;
  }
}

TEST(PrepareSolid, InsideOutSolidIsReversed) {
  TopoDS_Shape solid = test::make_box(10, 10, 10);
  solid.Reverse();
  const PartData part = prepare_solid(solid, 1, LoadParams{}, nullptr);
  EXPECT_NEAR(test::mesh_volume(part.mesh), 1000, 10);
  for (const FaceData& face : part.faces)
    for (const FaceSample& s : face.samples)
      EXPECT_GT(dot(s.normal, s.point - Vec3{5, 5, 5}), 0);
  ASSERT_FALSE(part.warnings.empty());
}

TEST(PrepareSolid, MirroredLocationKeepsNormalsOutward) {
  // OCCT 7.6 forbids mirror locations by default, but older files and
  // tools make them: winding, normals and convexity must not flip.
  gp_Trsf mirror;
  mirror.SetMirror(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)));
  TopoDS_Shape solid = test::make_l_block();
  solid.Location(TopLoc_Location(mirror), /*theRaiseExc=*/false);
  const PartData part = prepare_solid(solid, 1, LoadParams{}, nullptr);
  EXPECT_NEAR(part.bbox.hi.x, 0, 1e-9);  // mirrored to x <= 0
  EXPECT_NEAR(test::mesh_volume(part.mesh), 3000, 30);
  expect_consistent(part);
  int concave = 0;
  for (const GraphEdge& e : part.graph.edges)
    concave += e.convexity == Convexity::kConcave;
  EXPECT_EQ(concave, 1);
  EXPECT_EQ(part.graph.edges.size(), 18u);
}

TEST(PrepareSolid, NullShapeIsAnError) {
  try {
    prepare_solid(TopoDS_Shape(), 1, LoadParams{}, nullptr);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidShape);
  }
}

}  // namespace
}  // namespace demold
