// The reference's points (brep/reference_samples.cpp): inside their face,
// off its boundary by the margin, weighted by the area they stand for.
#include <gtest/gtest.h>

#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <ShapeFix_ShapeTolerance.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>

#include "brep/reference_detail.hpp"
#include "reference_shapes.hpp"

namespace demold::test {
namespace {

using reference_detail::FaceSamples;
using reference_detail::SamplePoint;

TopoDS_Shape filleted_pocket_plate() {
  TopoDS_Shape s = pocket_plate(30, 10, 10, 20, 10, 20, 5);
  BRepFilletAPI_MakeFillet fillet(s);
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(s, TopAbs_EDGE, edges);
  for (int i = 1; i <= edges.Extent(); ++i)
    fillet.Add(1.0, TopoDS::Edge(edges(i)));
  fillet.Build();
  return fillet.IsDone() ? fillet.Shape() : s;
}

// Every point of every face: classified IN by OCCT's own face classifier,
// and at least the margin from the face's wires as BRepExtrema measures it
// (not the polylines sample_face uses); the weights add up to the area.
void check_samples_off_boundary(const TopoDS_Shape& solid) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(solid, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  const ReferenceParams params;
  for (int i = 1; i <= faces.Extent(); ++i) {
    const TopoDS_Face& face = TopoDS::Face(faces(i));
    const double tol = reference_detail::local_tolerance(face, edge_faces);
    const FaceSamples fs = reference_detail::sample_face(face, i, tol, params);
    ASSERT_GE(fs.points.size(),
              static_cast<size_t>(params.samples_per_face / 4))
        << "face " << i;
    EXPECT_GE(fs.margin, params.margin_tolerances * tol);
    EXPECT_LE(fs.start_offset, 0.5 * fs.margin + 1e-15);
    double weight = 0;
    for (const SamplePoint& p : fs.points) {
      weight += p.weight;
      BRepClass_FaceClassifier in(face, p.point, 1e-7);
      EXPECT_EQ(in.State(), TopAbs_IN) << "face " << i;
      const TopoDS_Vertex v = BRepBuilderAPI_MakeVertex(p.point);
      for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
        BRepExtrema_DistShapeShape dist(v, w.Current());
        ASSERT_TRUE(dist.IsDone());
        EXPECT_GE(dist.Value(), 0.99 * fs.margin) << "face " << i;
      }
    }
    GProp_GProps props;
    BRepGProp::SurfaceProperties(face, props);
    // The margin strip is missing from the points' area: at most the
    // perimeter times the margin, far under 10 % here.
    EXPECT_NEAR(weight, props.Mass(), 0.1 * props.Mass()) << "face " << i;
  }
}

TEST(ReferenceSamples, StayInsideAndOffTheBoundaryOfPlanesAndFillets) {
  check_samples_off_boundary(filleted_pocket_plate());
}

TEST(ReferenceSamples, StayOffWideToleranceBands) {
  TopoDS_Shape s = pocket_plate(30, 10, 10, 20, 10, 20, 5);
  ShapeFix_ShapeTolerance fix;
  fix.SetTolerance(s, 0.012, TopAbs_EDGE);
  check_samples_off_boundary(s);
}

TEST(ReferenceSamples, SphereWithPolesIsSampledEvenly) {
  const TopoDS_Shape sphere = BRepPrimAPI_MakeSphere(5.0).Shape();
  check_samples_off_boundary(sphere);
  // By area: the cap z > 4 holds a tenth of the sphere's area (2 pi R h),
  // and a tenth of the points' weight, though a fifth of the UV grid.
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(sphere, TopAbs_FACE, faces);
  ReferenceParams params;
  params.samples_per_face = 400;
  const FaceSamples fs =
      reference_detail::sample_face(TopoDS::Face(faces(1)), 1, 1e-7, params);
  double cap = 0, total = 0;
  for (const SamplePoint& p : fs.points) {
    total += p.weight;
    if (p.point.Z() > 4) cap += p.weight;
  }
  EXPECT_NEAR(cap / total, 0.1, 0.02);
}

TEST(ReferenceSamples, SameFaceSameSeedSamePoints) {
  const TopoDS_Shape s = filleted_pocket_plate();
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(s, TopAbs_FACE, faces);
  const ReferenceParams params;
  const TopoDS_Face& face = TopoDS::Face(faces(faces.Extent()));
  const FaceSamples a = reference_detail::sample_face(face, 7, 1e-7, params);
  const FaceSamples b = reference_detail::sample_face(face, 7, 1e-7, params);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t k = 0; k < a.points.size(); ++k)
    EXPECT_EQ(a.points[k].point.Distance(b.points[k].point), 0.0);
}

}  // namespace
}  // namespace demold::test
