#include "part_builders.hpp"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeWedge.hxx>
#include <GProp_GProps.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <stdexcept>

namespace demold::datasets::detail {

namespace {

gp_Pnt pnt(const Vec3& v) { return gp_Pnt(v.x, v.y, v.z); }
gp_Dir dir(const Vec3& v) { return gp_Dir(v.x, v.y, v.z); }

double signed_area(const Profile& profile) {
  double a = 0;
  for (size_t i = 0; i < profile.size(); ++i) {
    const auto& p = profile[i];
    const auto& q = profile[(i + 1) % profile.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

/// The one solid of `shape`, oriented so that its volume is positive.
TopoDS_Shape single_solid(const TopoDS_Shape& shape, const char* what) {
  TopoDS_Shape solid;
  int count = 0;
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next()) {
    solid = ex.Current();
    ++count;
  }
  if (count != 1)
    throw std::runtime_error(std::string(what) + " gave " +
                             std::to_string(count) + " solids, not 1");
  GProp_GProps props;
  BRepGProp::VolumeProperties(solid, props);
  // An inside-out solid would flip every normal and so every expectation.
  if (props.Mass() < 0) solid.Reverse();
  return solid;
}

TopoDS_Shape unify(const TopoDS_Shape& shape) {
  ShapeUpgrade_UnifySameDomain unifier(shape, /*UnifyEdges=*/true,
                                       /*UnifyFaces=*/true,
                                       /*ConcatBSplines=*/false);
  unifier.Build();
  return unifier.Shape();
}

}  // namespace

TopoDS_Shape prism_xz(const Profile& profile, double y0, double y1) {
  if (profile.size() < 3 || signed_area(profile) <= 0 || y1 <= y0)
    throw std::invalid_argument("prism_xz: profile must be counter-clockwise");
  BRepBuilderAPI_MakePolygon polygon;
  for (const auto& p : profile) polygon.Add(gp_Pnt(p[0], y0, p[1]));
  polygon.Close();
  BRepBuilderAPI_MakeFace face(polygon.Wire(), /*OnlyPlane=*/true);
  BRepPrimAPI_MakePrism prism(face.Face(), gp_Vec(0, y1 - y0, 0));
  return single_solid(prism.Shape(), "prism_xz");
}

TopoDS_Shape box(const Vec3& lo, const Vec3& hi) {
  return single_solid(BRepPrimAPI_MakeBox(pnt(lo), pnt(hi)).Shape(), "box");
}

TopoDS_Shape cylinder(const Vec3& base, const Vec3& axis, const Vec3& seam,
                      double r, double h) {
  const gp_Ax2 ax(pnt(base), dir(axis), dir(seam));
  return single_solid(BRepPrimAPI_MakeCylinder(ax, r, h).Shape(), "cylinder");
}

TopoDS_Shape cone(const Vec3& base, const Vec3& axis, const Vec3& seam,
                  double r1, double r2, double h) {
  const gp_Ax2 ax(pnt(base), dir(axis), dir(seam));
  return single_solid(BRepPrimAPI_MakeCone(ax, r1, r2, h).Shape(), "cone");
}

TopoDS_Shape frustum(const Vec3& lo, const Vec3& hi, double inset) {
  // MakeWedge grows along its local y: local x = global x, local y = global
  // z, local z = global -y, so the origin sits at the base's (lo.x, hi.y).
  const double dx = hi.x - lo.x, dy = hi.z - lo.z, dz = hi.y - lo.y;
  if (dx <= 2 * inset || dz <= 2 * inset || dy <= 0 || inset <= 0)
    throw std::invalid_argument("frustum: bad size");
  const gp_Ax2 ax(gp_Pnt(lo.x, hi.y, lo.z), gp_Dir(0, -1, 0), gp_Dir(1, 0, 0));
  return single_solid(BRepPrimAPI_MakeWedge(ax, dx, dy, dz, inset, inset,
                                            dx - inset, dz - inset)
                          .Shape(),
                      "frustum");
}

TopoDS_Shape fuse(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  BRepAlgoAPI_Fuse op(a, b);
  if (!op.IsDone()) throw std::runtime_error("fuse failed");
  return single_solid(unify(op.Shape()), "fuse");
}

TopoDS_Shape cut(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  BRepAlgoAPI_Cut op(a, b);
  if (!op.IsDone()) throw std::runtime_error("cut failed");
  return single_solid(unify(op.Shape()), "cut");
}

Probe edge_probe(const Profile& profile, size_t i, double y) {
  const auto& a = profile.at(i);
  const auto& b = profile.at((i + 1) % profile.size());
  const double dx = b[0] - a[0], dz = b[1] - a[1];
  // For a counter-clockwise (x, z) polygon the material is on the left of
  // each edge, so the outward normal is the edge direction turned clockwise.
  return {{0.5 * (a[0] + b[0]), y, 0.5 * (a[1] + b[1])},
          normalized(Vec3{dz, 0, -dx})};
}

namespace {

ExpectedFace base_face(const std::string& name, const Probe& at,
                       const char* orientation, const char* access) {
  ExpectedFace f;
  f.name = name;
  f.probe = at.p;
  f.normal = normalized(at.n);
  f.orientation = orientation;
  f.access = access;
  return f;
}

}  // namespace

ExpectedFace accessible(const std::string& name, const Probe& at,
                        const char* orientation, const char* element) {
  ExpectedFace f = base_face(name, at, orientation, kFullyAccessible);
  f.element = element;
  f.boundary = "";
  f.inaccessible_type = 0;
  return f;
}

ExpectedFace inaccessible(const std::string& name, const Probe& at,
                          const char* orientation, std::optional<int> type) {
  ExpectedFace f = base_face(name, at, orientation, kFullyInaccessible);
  f.element = kSideCore;
  f.boundary = "";
  f.inaccessible_type = type;
  return f;
}

ExpectedFace partial(const std::string& name, const Probe& at,
                     const char* orientation,
                     std::optional<std::string> boundary) {
  ExpectedFace f = base_face(name, at, orientation, kPartiallyAccessible);
  f.element = kSideCore;
  f.boundary = std::move(boundary);
  f.inaccessible_type = 0;
  return f;
}

ExpectedFace dual(const std::string& name, const Probe& at, const char* access,
                  const char* element,
                  std::vector<std::pair<std::string, std::string>> regions,
                  std::optional<int> type,
                  std::optional<std::string> boundary) {
  ExpectedFace f = base_face(name, at, kDual, access);
  f.element = element;
  f.regions = std::move(regions);
  f.inaccessible_type = type;
  f.boundary = std::move(boundary);
  return f;
}

LabelledPart transformed(const LabelledPart& part, const gp_Trsf& trsf,
                         const std::string& name,
                         const std::string& description) {
  auto move_point = [&](const Vec3& v) {
    const gp_Pnt p = pnt(v).Transformed(trsf);
    return Vec3{p.X(), p.Y(), p.Z()};
  };
  auto move_dir = [&](const Vec3& v) {
    const gp_Dir d = dir(v).Transformed(trsf);
    return Vec3{d.X(), d.Y(), d.Z()};
  };
  LabelledPart out = part;
  out.name = name;
  out.description = description;
  // Copy the geometry so that the surfaces themselves are rotated instead
  // of carrying a TopLoc_Location (which a STEP round trip would rewrite).
  out.shape = single_solid(
      BRepBuilderAPI_Transform(part.shape, trsf, /*Copy=*/true).Shape(),
      "transform");
  out.direction = move_dir(part.direction);
  for (ExpectedFace& f : out.faces) {
    f.probe = move_point(f.probe);
    f.normal = move_dir(f.normal);
  }
  return out;
}

}  // namespace demold::datasets::detail
