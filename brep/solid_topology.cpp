// Ids of a solid's faces, edges and vertices (MapShapes order), and exact
// surface evaluation with outward normals: the two things every stage of
// prepare_solid shares.
#include <BRepAdaptor_Surface.hxx>
#include <BRep_Tool.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <cmath>
#include <gp_Ax3.hxx>
#include <gp_Mat.hxx>
#include <gp_Pln.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <memory>

#include "brep/stages.hpp"

namespace demold {
namespace brep_detail {

SolidTopology::SolidTopology(const TopoDS_Shape& solid) {
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  TopExp::MapShapes(solid, TopAbs_EDGE, edges);
  TopExp::MapShapes(solid, TopAbs_VERTEX, vertices);
}

std::vector<Vec3> vertex_points(const SolidTopology& topology) {
  std::vector<Vec3> out;
  out.reserve(topology.vertices.Extent());
  for (int i = 1; i <= topology.vertices.Extent(); ++i)
    out.push_back(
        to_vec3(BRep_Tool::Pnt(TopoDS::Vertex(topology.vertices(i))).XYZ()));
  return out;
}

TopoDS_Face SolidTopology::face(FaceId id) const {
  return TopoDS::Face(faces(id));
}

bool is_mirror(const TopLoc_Location& location) {
  if (location.IsIdentity()) return false;
  return location.Transformation().VectorialPart().Determinant() < 0;
}

OutwardSurface::OutwardSurface(const TopoDS_Face& face)
    : surface_(face, /*restriction=*/true),
      mirrored_(is_mirror(face.Location())),
      flip_((face.Orientation() == TopAbs_REVERSED) != mirrored_) {
  if (surface_.GetType() == GeomAbs_Plane) {
    const gp_Ax3 axes = surface_.Plane().Position();  // located
    plane_ = true;
    origin_ = to_vec3(axes.Location().XYZ());
    x_axis_ = to_vec3(axes.XDirection().XYZ());
    y_axis_ = to_vec3(axes.YDirection().XYZ());
    // Du x Dv of a plane is X x Y, which is the axis' main direction only
    // for a right-handed placement.
    const Vec3 n = normalized(cross(x_axis_, y_axis_));
    plane_normal_ = flip_ ? -n : n;
  }
}

bool OutwardSurface::evaluate(double u, double v, Vec3& point,
                              Vec3& normal) const {
  if (plane_) {
    point = origin_ + u * x_axis_ + v * y_axis_;
    normal = plane_normal_;
    return true;
  }
  gp_Pnt p;
  gp_Vec du, dv;
  try {
    surface_.D1(u, v, p, du, dv);
  } catch (const Standard_Failure&) {
    return false;
  }
  point = to_vec3(p.XYZ());
  const gp_Vec n = du.Crossed(dv);
  const double length = n.Magnitude();
  // Relative test: |Du x Dv| vanishes against |Du||Dv| at a pole or apex,
  // whatever the parametrisation's scale.
  if (!(length > 1e-12 * du.Magnitude() * dv.Magnitude()) ||
      !(length > 1e-300)) {
    normal = {};
    return false;
  }
  normal = to_vec3(n.XYZ()) / (flip_ ? -length : length);
  return true;
}

double OutwardSurface::area_element(double u, double v) const {
  gp_Pnt p;
  gp_Vec du, dv;
  try {
    surface_.D1(u, v, p, du, dv);
  } catch (const Standard_Failure&) {
    return 0;
  }
  return du.Crossed(dv).Magnitude();
}

SurfaceList make_surfaces(const SolidTopology& topology) {
  SurfaceList surfaces;
  surfaces.reserve(topology.faces.Extent());
  for (int id = 1; id <= topology.faces.Extent(); ++id)
    surfaces.push_back(std::make_unique<OutwardSurface>(topology.face(id)));
  return surfaces;
}

}  // namespace brep_detail
}  // namespace demold
