// The benchmark baseline of the exact path: for every silhouette piece of the
// face, its own prism (or, perpendicular, its offset body united with the
// prisms of that body's faces, Eq. 4) against the whole solid by Eq. 1 and
// Eq. 2, with no pruning and nothing reused across faces. Gives access only
// (no accessible fraction beyond 0/1/0.5, no boundary class).
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <cmath>
#include <set>

#include "exact_detail.hpp"

namespace demold {
namespace brep_detail {
namespace {

// Through ExactContext::run_boolean, non-destructive like the exact path:
// a destructive boolean updates the tolerances of the solid's own edges,
// which the instances of an assembly share (as1-oc-214: 18 solids), so the
// baseline changed the later solids' exact results.
TopoDS_Shape run(BRepAlgoAPI_BooleanOperation& op, const TopoDS_Shape& a,
                 const TopTools_ListOfShape& b, ExactContext& ctx) {
  ctx.check_deadline();
  TopTools_ListOfShape args;
  args.Append(a);
  ctx.run_boolean(op, args, b, "naive boolean");
  return op.Shape();
}

TopoDS_Shape prism_of(const TopoDS_Face& f, Orientation o, ExactContext& ctx) {
  const double sign = o == Orientation::kPositive ? 1 : -1;
  const TopoDS_Shape swept =
      sweep_of(f, gp_Vec(ctx.d()) * (sign * ctx.sweep_length()));
  if (swept.IsNull()) throw ExactFailure{"naive prism failed"};
  return swept;
}

// Eq. 1 then Eq. 2 of `swept` against the whole solid.
Access eq12(const TopoDS_Shape& swept, ExactContext& ctx) {
  const double v0 = ctx.solid_volume();
  TopTools_ListOfShape tools;
  tools.Append(swept);
  BRepAlgoAPI_Cut eq1;
  const double v1 = volume_of(run(eq1, ctx.solid(), tools, ctx));
  if (std::abs(v0 - v1) <= ctx.params().volume_relative_tolerance * v0)
    return Access::kFullyAccessible;
  TopTools_ListOfShape solid;
  solid.Append(ctx.solid());
  BRepAlgoAPI_Cut eq2;
  const TopoDS_Shape r1 = run(eq2, swept, solid, ctx);
  return count_solids(r1) >= 2 ? Access::kFullyInaccessible
                               : Access::kPartiallyAccessible;
}

}  // namespace

ExactFaceResult naive_face_access(ExactContext& ctx, FaceId id) {
  ExactFaceResult out;
  out.id = id;
  const TopoDS_Face face = ctx.face(id);
  std::vector<SilhouettePiece> pieces =
      silhouette_split(face, ctx.d(), ctx.sin_band(), ctx.fuzzy());
  std::set<Orientation> orientations;
  int full = 0, none = 0, n = 0;
  for (const SilhouettePiece& p : pieces) {
    if (p.area <= 0) continue;
    RegionAccess r;
    r.orientation = p.orientation;
    r.area = p.area;
    if (p.orientation == Orientation::kPerpendicular) {
      const TopoDS_Shape body =
          offset_body(ctx, p.face, ctx.params().offset_relative * ctx.size());
      TopTools_ListOfShape sweeps;
      for (TopExp_Explorer ex(body, TopAbs_FACE); ex.More(); ex.Next()) {
        const TopoDS_Face f = TopoDS::Face(ex.Current());
        double lo, hi;
        if (!normal_dot_range(f, ctx.d(), 3, lo, hi)) continue;
        if (lo > ctx.sin_band())
          sweeps.Append(prism_of(f, Orientation::kPositive, ctx));
        else if (hi < -ctx.sin_band())
          sweeps.Append(prism_of(f, Orientation::kNegative, ctx));
      }
      BRepAlgoAPI_Fuse fuse;
      const TopoDS_Shape combined = run(fuse, body, sweeps, ctx);
      r.access = eq12(combined, ctx);
    } else {
      r.access = eq12(prism_of(p.face, p.orientation, ctx), ctx);
    }
    r.accessible_fraction = r.access == Access::kFullyAccessible     ? 1
                            : r.access == Access::kFullyInaccessible ? 0
                                                                     : 0.5;
    orientations.insert(r.orientation);
    ++n;
    full += r.access == Access::kFullyAccessible;
    none += r.access == Access::kFullyInaccessible;
    out.regions.push_back(r);
  }
  if (n == 0) return out;
  out.orientation =
      orientations.size() == 1 ? *orientations.begin() : Orientation::kDual;
  out.access = full == n   ? Access::kFullyAccessible
               : none == n ? Access::kFullyInaccessible
                           : Access::kPartiallyAccessible;
  out.accessible_fraction = out.access == Access::kFullyAccessible ? 1 : 0;
  out.element = out.access == Access::kFullyAccessible ? Element::kCoreCavity
                                                       : Element::kSideCore;
  return out;
}

}  // namespace brep_detail
}  // namespace demold
