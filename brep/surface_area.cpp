// Face areas. BRepGProp::SurfaceProperties integrates curved faces with
// Gauss points over the whole UV box of every knot span, which on real parts
// costs as much as meshing them (and on some faces of the real parts errs by
// more than 1%, against its own adaptive mode at 1e-8). Curved faces are
// therefore integrated over the mesh, where the only approximation worth
// correcting is the boundary: the mesh's UV polygon is made of chords of the
// exact pcurves.
//
//   area = sum over triangles of the integral of |Du x Dv| over the UV
//          triangle (degree-2 Gauss rule, refined where |Du x Dv| is far
//          from linear)
//        + sum over boundary chords of the parabolic sliver between the chord
//          and its pcurve arc: (2/3) * chord x sagitta in UV, times |Du x Dv|
//
// The sliver is added when the arc bulges out of the mesh and subtracted when
// it bulges in; which side is "out" follows from B-rep orientation: on a
// FORWARD face, the material lies on the left of each edge in UV. Planes keep
// BRepGProp: cheap for them, and independent of the mesh.
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <Geom2d_Curve.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_HArray1OfReal.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <algorithm>
#include <cmath>
#include <string>

#include "brep/stages.hpp"

namespace demold {
namespace brep_detail {
namespace {

double cross2(const gp_Pnt2d& o, const gp_Pnt2d& a, const gp_Pnt2d& b) {
  return (a.X() - o.X()) * (b.Y() - o.Y()) - (a.Y() - o.Y()) * (b.X() - o.X());
}

/// Degree-2 Gauss rule on the UV triangle (a, b, c): barycentric
/// (2/3, 1/6, 1/6) and its permutations, equal weights.
double gauss3(const OutwardSurface& surface, const gp_Pnt2d& a,
              const gp_Pnt2d& b, const gp_Pnt2d& c) {
  const double uv_area = 0.5 * std::abs(cross2(a, b, c));
  if (!(uv_area > 0)) return 0;
  const double sum = surface.area_element((4 * a.X() + b.X() + c.X()) / 6,
                                          (4 * a.Y() + b.Y() + c.Y()) / 6) +
                     surface.area_element((a.X() + 4 * b.X() + c.X()) / 6,
                                          (a.Y() + 4 * b.Y() + c.Y()) / 6) +
                     surface.area_element((a.X() + b.X() + 4 * c.X()) / 6,
                                          (a.Y() + b.Y() + 4 * c.Y()) / 6);
  return uv_area * sum / 3;
}

/// Integral over (a, b, c) refined by midpoint splitting until the rule on
/// the four halves agrees with `estimate`, the rule on the whole, within
/// `tolerance` (mm^2, shared out among the halves).
double refined(const OutwardSurface& surface, const gp_Pnt2d& a,
               const gp_Pnt2d& b, const gp_Pnt2d& c, double estimate,
               double tolerance, int depth) {
  const gp_Pnt2d ab((a.XY() + b.XY()) / 2), bc((b.XY() + c.XY()) / 2),
      ca((c.XY() + a.XY()) / 2);
  const double parts[4] = {
      gauss3(surface, a, ab, ca), gauss3(surface, ab, b, bc),
      gauss3(surface, ca, bc, c), gauss3(surface, ab, bc, ca)};
  const double sum = parts[0] + parts[1] + parts[2] + parts[3];
  if (depth <= 1 || std::abs(sum - estimate) <= tolerance) return sum;
  const double share = tolerance / 4;
  return refined(surface, a, ab, ca, parts[0], share, depth - 1) +
         refined(surface, ab, b, bc, parts[1], share, depth - 1) +
         refined(surface, ca, bc, c, parts[2], share, depth - 1) +
         refined(surface, ab, bc, ca, parts[3], share, depth - 1);
}

/// Integral of |Du x Dv| over the mesh triangles in UV. Each triangle may
/// err by 1e-3 of the face's mean triangle area, as measured by the
/// difference between the degree-2 rule and the midpoint rule, a pessimistic
/// estimate of the former's error. Where they disagree,
/// |Du x Dv| is far from linear inside the triangle (near a collapsed edge,
/// say) and the triangle is refined.
double triangles_integral(const FaceMesh& mesh, const OutwardSurface& surface,
                          const TaggedMesh& tagged) {
  const Poly_Triangulation& triangulation = *mesh.triangulation;
  const int count = triangulation.NbTriangles();
  double flat_area = 0;
  for (int j = 0; j < count; ++j)
    flat_area += tagged.triangle_area(mesh.first_triangle + j);
  const double tolerance = 1e-3 * flat_area / std::max(1, count);
  double area = 0;
  for (int j = 1; j <= count; ++j) {
    int n[3];
    triangulation.Triangle(j).Get(n[0], n[1], n[2]);
    const gp_Pnt2d& a = mesh.uv[n[0] - 1];
    const gp_Pnt2d& b = mesh.uv[n[1] - 1];
    const gp_Pnt2d& c = mesh.uv[n[2] - 1];
    const double estimate = gauss3(surface, a, b, c);
    const double midpoint = 0.5 * std::abs(cross2(a, b, c)) *
                            surface.area_element((a.X() + b.X() + c.X()) / 3,
                                                 (a.Y() + b.Y() + c.Y()) / 3);
    // The flat triangle differs from the patch only by curvature (< 0.5%
    // with 20 degree angular deflection): more means a bad estimate.
    const double flat = tagged.triangle_area(mesh.first_triangle + j - 1);
    const bool smooth = std::abs(estimate - midpoint) <= tolerance &&
                        std::abs(estimate - flat) <= 1e-2 * flat;
    area +=
        smooth ? estimate : refined(surface, a, b, c, estimate, tolerance, 4);
  }
  return area;
}

/// Signed area between the mesh boundary and the exact pcurves. Returns
/// false when an edge lacks what it takes (polygon parameters, pcurve).
bool boundary_correction(const TopoDS_Face& face, const FaceMesh& mesh,
                         const OutwardSurface& surface, double& correction) {
  correction = 0;
  // The UV domain does not depend on the face's orientation in the solid.
  const TopoDS_Face forward = TopoDS::Face(face.Oriented(TopAbs_FORWARD));
  for (TopExp_Explorer it(forward, TopAbs_EDGE); it.More(); it.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(it.Current());
    // Seams and degenerated edges are straight in UV: no sliver.
    if (BRep_Tool::Degenerated(edge) || BRep_Tool::IsClosed(edge, forward))
      continue;
    const Handle(Poly_PolygonOnTriangulation)& polygon =
        BRep_Tool::PolygonOnTriangulation(edge, mesh.triangulation,
                                          mesh.location);
    double first = 0, last = 0;
    const Handle(Geom2d_Curve) pcurve =
        BRep_Tool::CurveOnSurface(edge, forward, first, last);
    if (polygon.IsNull() || !polygon->HasParameters() || pcurve.IsNull())
      return false;
    const TColStd_Array1OfInteger& nodes = polygon->Nodes();
    const TColStd_Array1OfReal& parameters = polygon->Parameters()->Array1();
    if (parameters.Length() != nodes.Length()) return false;
    // Nodes run with the edge's parameter; the material is on the left of
    // the edge as oriented in the face.
    const double side = edge.Orientation() == TopAbs_REVERSED ? -1.0 : 1.0;
    const int shift = parameters.Lower() - nodes.Lower();
    const int node_count = static_cast<int>(mesh.uv.size());
    for (int i = nodes.Lower(); i < nodes.Upper(); ++i) {
      if (nodes(i) < 1 || nodes(i) > node_count || nodes(i + 1) < 1 ||
          nodes(i + 1) > node_count)
        return false;
      const gp_Pnt2d& a = mesh.uv[nodes(i) - 1];
      const gp_Pnt2d& b = mesh.uv[nodes(i + 1) - 1];
      const gp_Pnt2d m = pcurve->Value(
          0.5 * (parameters(i + shift) + parameters(i + 1 + shift)));
      // |cross2| is chord x sagitta; the parabolic segment is 2/3 of that.
      // cross2 > 0 with side > 0: the arc bulges to the left, i.e. into the
      // material, so the mesh covers the sliver and overestimates.
      const double sliver_uv = -side * (2.0 / 3.0) * cross2(a, b, m);
      if (sliver_uv == 0) continue;
      correction += sliver_uv * surface.area_element(0.5 * (a.X() + b.X()),
                                                     0.5 * (a.Y() + b.Y()));
    }
  }
  return true;
}

double gprop_area(const TopoDS_Face& face) {
  GProp_GProps properties;
  BRepGProp::SurfaceProperties(face, properties);
  return std::abs(properties.Mass());
}

}  // namespace

double face_area(const TopoDS_Face& face, const FaceMesh& mesh,
                 const OutwardSurface& surface, const TaggedMesh& tagged,
                 std::string& note) {
  // Planes are cheap for BRepGProp (a constant integrand) and their area
  // does not depend on the mesh, which would hide a meshing problem.
  const bool curved = surface.adaptor().GetType() != GeomAbs_Plane;
  if (curved && !mesh.triangulation.IsNull()) {
    try {
      double correction = 0;
      if (boundary_correction(face, mesh, surface, correction)) {
        const double area =
            triangles_integral(mesh, surface, tagged) + correction;
        if (area > 0) return area;
      }
    } catch (const Standard_Failure&) {
      // Fall back to the exact integration below.
    }
  }
  try {
    const double area = gprop_area(face);
    if (area > 0) return area;
  } catch (const Standard_Failure&) {
    // Fall back to the mesh below.
  }
  double area = 0;
  if (!mesh.triangulation.IsNull())
    for (int j = 0; j < mesh.triangle_count(); ++j)
      area += tagged.triangle_area(mesh.first_triangle + j);
  if (area > 0) note = "exact area unavailable, mesh area used";
  return area;
}

}  // namespace brep_detail
}  // namespace demold
