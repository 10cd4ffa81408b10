// Positive and negative pieces (paper §3.2): the shadow of the part on the
// piece as the union of the sweeps of the faces facing it (Eqs. 1 and 3, per
// point), Eq. 2 for type 1 / type 2, §3.2.4 from the outer wire's images.
// See include/demold/exact.hpp for why this equals the paper's tests.
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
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

// The images of `s` in the result of `op` (s itself when unmodified).
TopTools_IndexedMapOfShape images_of(BRepAlgoAPI_BuilderAlgo& op,
                                     const TopoDS_Shape& s) {
  TopTools_IndexedMapOfShape out;
  const TopTools_ListOfShape& modified = op.Modified(s);
  if (modified.IsEmpty()) {
    if (!op.IsDeleted(s)) out.Add(s);
  } else {
    for (TopTools_ListOfShape::Iterator it(modified); it.More(); it.Next())
      out.Add(it.Value());
  }
  return out;
}

bool has_face_in(const TopoDS_Shape& solid,
                 const TopTools_IndexedMapOfShape& faces) {
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next())
    if (faces.Contains(ex.Current())) return true;
  return false;
}

// Eq. 2: Bresult1 = Bswept1 − O. Type 1 when no solid of Bresult1 joins the
// piece to the far end of its sweep (the sweep is cut off by the part).
//
// Computed without a boolean against the whole solid: the sweep is split by
// the faces of O whose boxes meet it (BRepAlgoAPI_Splitter). The cells are
// separated by pieces of ∂O, which has O on one side and free space on the
// other, so every cell lies wholly inside or wholly outside O. A cell with a
// piece of the sweep's base (the face, with free space just above it) is
// outside O, and so is a cell with a piece of its far cap (beyond the part's
// box). The solids of Bresult1 that touch both ends are therefore exactly
// the cells holding a piece of each: no cell needs classifying, and O's far
// faces never enter the computation.
int inaccessible_type(ExactContext& ctx, FaceId id, size_t k) {
  const SilhouettePiece& p = ctx.pieces(id)[k];
  const double sign = p.orientation == Orientation::kPositive ? 1 : -1;
  BRepPrimAPI_MakePrism mk(p.face,
                           gp_Vec(ctx.d()) * (sign * ctx.sweep_length()), true);
  if (!mk.IsDone()) return 2;
  const TopoDS_Shape swept = mk.Shape();
  Bnd_Box box;
  BRepBndLib::Add(swept, box);
  TopTools_ListOfShape objects, tools;
  objects.Append(swept);
  for (FaceId g = 1; g <= ctx.face_count(); ++g)
    if (g != id && !ctx.face_box(g).IsOut(box)) tools.Append(ctx.face(g));
  if (tools.IsEmpty()) return 2;
  BRepAlgoAPI_Splitter op;
  ctx.run_builder(op, objects, tools, "BRepAlgoAPI_Splitter");
  const TopTools_IndexedMapOfShape base = images_of(op, mk.FirstShape());
  const TopTools_IndexedMapOfShape cap = images_of(op, mk.LastShape());
  for (TopExp_Explorer ex(op.Shape(), TopAbs_SOLID); ex.More(); ex.Next()) {
    ctx.check_deadline();
    if (has_face_in(ex.Current(), base) && has_face_in(ex.Current(), cap))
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
      ctx.shadow_tools(box, against, id, k, nullptr, true);
  TopTools_ListOfShape objects, outer, kept;
  objects.Append(p.face);
  const TopoDS_Wire wire = BRepTools::OuterWire(p.face);
  for (TopExp_Explorer ex(wire, TopAbs_EDGE); ex.More(); ex.Next())
    outer.Append(ex.Current());
  const TopoDS_Shape free = ctx.boolean_cut(objects, tools, &kept, &outer);
  const double wire_length = length_of(outer);
  const double tol = p.area > 0
                         ? std::max(ctx.params().volume_relative_tolerance,
                                    ctx.params().sliver_width_relative *
                                        ctx.size() * wire_length / p.area)
                         : 0.0;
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
  r.boundary = length_of(kept) > tol * wire_length
                   ? Boundary::kPartialOuterBoundaryAccessible
                   : Boundary::kOuterBoundaryInaccessible;
  return 0;
}

}  // namespace brep_detail
}  // namespace demold
