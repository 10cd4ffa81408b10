// Positive and negative pieces (paper §3.2): the shadow of the part on the
// piece as the union of the sweeps of the faces facing it (Eqs. 1 and 3, per
// point), Eq. 2 for type 1 / type 2, §3.2.4 from the outer wire's images.
// See include/demold/exact.hpp for why this equals the paper's tests.
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>

#include "exact_detail.hpp"

namespace demold {
namespace brep_detail {
namespace {

double length_of(const TopTools_ListOfShape& edges) {
  double total = 0;
  for (TopTools_ListOfShape::Iterator it(edges); it.More(); it.Next()) {
    GProp_GProps props;
    BRepGProp::LinearProperties(it.Value(), props);
    total += props.Mass();
  }
  return total;
}

bool touches(const TopoDS_Shape& a, const TopoDS_Shape& b, double tol) {
  BRepExtrema_DistShapeShape dist(a, b);
  return dist.IsDone() && dist.Value() <= tol;
}

// Eq. 2: Bresult1 = Bswept1 − O. Type 1 when no solid of Bresult1 joins the
// piece to the far end of its sweep (the sweep is cut off by the part).
int inaccessible_type(ExactContext& ctx, FaceId id, size_t k) {
  const SilhouettePiece& p = ctx.pieces(id)[k];
  const TopoDS_Shape& swept = ctx.prism(id, k);
  if (swept.IsNull()) return 2;
  TopTools_ListOfShape objects, tools;
  objects.Append(swept);
  tools.Append(ctx.solid());
  const TopoDS_Shape result1 = ctx.boolean_cut(objects, tools);
  const double sign = p.orientation == Orientation::kPositive ? 1 : -1;
  gp_Trsf shift;
  shift.SetTranslation(gp_Vec(ctx.d()) * (sign * ctx.sweep_length()));
  const TopoDS_Shape cap = BRepBuilderAPI_Transform(p.face, shift, true);
  const double tol = 1e-5 * ctx.size();
  for (TopExp_Explorer ex(result1, TopAbs_SOLID); ex.More(); ex.Next()) {
    ctx.check_deadline();
    if (touches(ex.Current(), cap, tol) && touches(ex.Current(), p.face, tol))
      return 2;
  }
  return 1;
}

}  // namespace

int classify_directed_piece(ExactContext& ctx, FaceId id, size_t k,
                            RegionAccess& r) {
  const SilhouettePiece& p = ctx.pieces(id)[k];
  const Orientation against = p.orientation == Orientation::kPositive
                                  ? Orientation::kNegative
                                  : Orientation::kPositive;
  Bnd_Box box;
  BRepBndLib::Add(p.face, box);
  const TopTools_ListOfShape tools =
      ctx.shadow_tools(box, against, id, k, nullptr);
  TopTools_ListOfShape objects, outer, kept;
  objects.Append(p.face);
  const TopoDS_Wire wire = BRepTools::OuterWire(p.face);
  for (TopExp_Explorer ex(wire, TopAbs_EDGE); ex.More(); ex.Next())
    outer.Append(ex.Current());
  const TopoDS_Shape free = ctx.boolean_cut(objects, tools, &kept, &outer);
  const double tol = ctx.params().volume_relative_tolerance;
  const double fraction =
      p.area > 0 ? std::clamp(face_area_of(free) / p.area, 0.0, 1.0) : 1.0;
  r.boundary = Boundary::kNone;
  if (fraction >= 1 - tol) {
    r.access = Access::kFullyAccessible;
    r.accessible_fraction = 1;
    return 0;
  }
  if (fraction <= tol) {
    r.access = Access::kFullyInaccessible;
    r.accessible_fraction = 0;
    return inaccessible_type(ctx, id, k);
  }
  r.access = Access::kPartiallyAccessible;
  r.accessible_fraction = fraction;
  const double wire_length = length_of(outer);
  r.boundary = length_of(kept) > tol * wire_length
                   ? Boundary::kPartialOuterBoundaryAccessible
                   : Boundary::kOuterBoundaryInaccessible;
  return 0;
}

}  // namespace brep_detail
}  // namespace demold
