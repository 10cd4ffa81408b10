// Perpendicular pieces (paper §3.3): the offset body Boffset (the piece
// thickened outward), and what of it the sweeps of the faces facing it along
// +d and along -d leave free (Eq. 4, then Eqs. 1 and 2 on Bcombined, as
// volumes, or areas of the mid-surface). See include/demold/exact.hpp.
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepGProp.hxx>
#include <BRepOffsetAPI_MakeOffsetShape.hxx>
#include <BRepOffsetAPI_MakeThickSolid.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <algorithm>
#include <cstdio>
#include <limits>

#include "demold/local_depth.hpp"
#include "exact_detail.hpp"
#include "stages.hpp"

namespace demold {
namespace brep_detail {
double perpendicular_thickness(ExactContext& ctx, FaceId id) {
  const double t = ctx.params().offset_relative * ctx.size();
  const double depth = ctx.part() ? local_depth(*ctx.part(), id)
                                  : std::numeric_limits<double>::infinity();
  double band = 0;
  for (TopExp_Explorer ex(ctx.face(id), TopAbs_EDGE); ex.More(); ex.Next())
    band = std::max(band, BRep_Tool::Tolerance(TopoDS::Edge(ex.Current())));
  const double half = std::max(offset_within_depth(0.5 * t, depth), 2 * band);
  if (trace_level() >= 1 && half < 0.5 * t)
    std::fprintf(stderr, "  face %d: offset body %.3g mm (local depth %.3g)\n",
                 id, 2 * half, depth);
  return std::min(t, 2 * half);
}

TopoDS_Shape offset_body(ExactContext& ctx, const TopoDS_Face& face, double t) {
  (void)ctx;
  Vec3 p, n;
  if (!inner_point(face, p, n)) throw ExactFailure{"no point inside face"};
  const BRepAdaptor_Surface s(face);
  if (s.GetType() == GeomAbs_Plane) {
    BRepPrimAPI_MakePrism mk(face, gp_Vec(n.x, n.y, n.z) * t, true);
    if (!mk.IsDone()) throw ExactFailure{"offset prism failed"};
    return mk.Shape();
  }
  for (double sign : {1.0, -1.0}) {
    BRepOffsetAPI_MakeThickSolid mk;
    mk.MakeThickSolidBySimple(face, sign * t);
    if (!mk.IsDone()) continue;
    TopoDS_Shape body = mk.Shape();
    // The simple offset may come out inside-out (negative volume).
    GProp_GProps props;
    BRepGProp::VolumeProperties(body, props);
    if (props.Mass() < 0) body.Reverse();
    // Outward: a point just off the face along n must be in the body.
    const Vec3 q = p + n * (0.5 * t);
    BRepClass3d_SolidClassifier cls(body, gp_Pnt(q.x, q.y, q.z), 1e-3 * t);
    if (cls.State() == TopAbs_IN) return body;
  }
  throw ExactFailure{"offset body failed"};
}

TopoDS_Shape mid_face(ExactContext& ctx, const TopoDS_Face& face, double t) {
  (void)ctx;
  Vec3 q, n;
  if (!inner_point(face, q, n)) return {};
  if (BRepAdaptor_Surface(face).GetType() == GeomAbs_Plane) {
    gp_Trsf out;
    out.SetTranslation(gp_Vec(n.x, n.y, n.z) * (0.5 * t));
    return BRepBuilderAPI_Transform(face, out, true).Shape();
  }
  // Curved faces: the face offset along its normal (an analytic surface
  // stays analytic). OCCT's simple offset does not say which side it took,
  // so the side is checked: the offset must pass through the point half
  // the thickness out of an inner point. The thick solid (offset_body)
  // was the first choice here, but where OCCT builds it inside-out, cuts
  // of the reversed solid leave it whole where sweeps cover it (a cylinder
  // comes out free where every ray is blocked: tests/brep/
  // test_perpendicular.cpp, PowerJackRodStripIsWalledIn), and its
  // solid-by-solid cuts cost several times more.
  const Vec3 want = q + n * (0.5 * t);
  const TopoDS_Vertex probe =
      BRepBuilderAPI_MakeVertex(gp_Pnt(want.x, want.y, want.z));
  for (double sign : {1.0, -1.0}) {
    BRepOffsetAPI_MakeOffsetShape mk;
    mk.PerformBySimple(face, sign * 0.5 * t);
    if (!mk.IsDone()) continue;
    const TopoDS_Shape off = mk.Shape();
    BRepExtrema_DistShapeShape dist(off, probe);
    if (dist.IsDone() && dist.NbSolution() > 0 && dist.Value() < 0.1 * t)
      return off;
  }
  return {};  // the caller falls back to the thick solid
}

void classify_perpendicular_piece(ExactContext& ctx, FaceId id, size_t k,
                                  RegionAccess& r) {
  const SilhouettePiece& p = ctx.pieces(id)[k];
  // The piece is probed by the mid-surface of its offset body, the face
  // moved out by half the thickness, and areas stand for volumes (the body
  // is that face swept across its thickness, and the shadow columns run
  // along d, parallel to it): face-by-solid cuts instead of solid-by-solid
  // ones, several times cheaper. Where OCCT cannot offset a curved piece
  // (see mid_face), the body itself is cut, and volumes are compared.
  const double thickness = perpendicular_thickness(ctx, id);
  TopoDS_Shape body = mid_face(ctx, p.face, thickness);
  const bool by_area = !body.IsNull();
  if (!by_area) body = offset_body(ctx, p.face, thickness);
  auto measure = [&](const TopoDS_Shape& s) {
    return by_area ? face_area_of(s) : volume_of(s);
  };
  const double volume = measure(body);
  if (volume <= 0) throw ExactFailure{"empty offset body"};
  Bnd_Box box;
  BRepBndLib::Add(body, box);
  TopTools_ListOfShape objects;
  objects.Append(body);
  // Along +d the body meets O where faces facing -d lie above it.
  // Only faces that, seen along d, come near the face's outline can reach
  // its body (a wall's box alone can meet most of a part's sweeps).
  const TopTools_ListOfShape up = ctx.shadow_tools(
      box, Orientation::kNegative, id, k, nullptr, ExactContext::Prune::kNear);
  const TopTools_ListOfShape down = ctx.shadow_tools(
      box, Orientation::kPositive, id, k, nullptr, ExactContext::Prune::kNear);
  // The body stands out of the face by its thickness, so a free strip that
  // wide along the face's edge comes from how the body ends there, not
  // from the part (a chamfer held both ways comes out a few % free:
  // tests/brep/test_perpendicular.cpp, ChamferHeldBothWaysHasNoFreeStrip).
  // So a free piece no wider than the thickness (by twice its area over its
  // perimeter) is no free part, while the strips make at most a twentieth
  // of the face: on a narrow face they are most of it. Wider pieces count
  // whatever their share: on a large wall a free column of 1 % is real,
  // and a rule by share alone throws it away
  // (FreePiecesWiderThanTheBodyCountOnALargeWall).
  //
  // Nor is a piece that lies inside the part: where the next face folds
  // back over this one at a small angle θ (an acute concave edge), the
  // mid-surface, half the thickness out, runs into the next face's material
  // for (t/2)/tan θ from the edge, and no sweep covers the inside of the
  // part: such strips come out free where every ray and every line from the
  // face's samples is blocked (tests/brep/test_perpendicular.cpp,
  // StripOfTheBodyInsideThePartIsNotFree). On a face with such an edge (a fold-back of 60° or less, from the face
  // graph), a piece up to 10 thicknesses wide (θ of 3° or more) whose inner
  // point OCCT classifies inside the solid is dropped. (Classifying every
  // free piece, on every face, makes the exact path many times slower.)
  const bool acute_edge = ctx.has_concave_edge_over(id, 300);
  auto inside_part = [&](const TopoDS_Face& piece) {
    Vec3 x, n;
    return acute_edge && inner_point(piece, x, n) && ctx.inside_solid(x);
  };
  auto without_edge_strips = [&](const TopoDS_Shape& free) {
    if (!by_area || free.IsNull()) return free;
    BRep_Builder builder;
    TopoDS_Compound kept, with_strips;
    builder.MakeCompound(kept);
    builder.MakeCompound(with_strips);
    double strips = 0, inside = 0;
    for (TopExp_Explorer ex(free, TopAbs_FACE); ex.More(); ex.Next()) {
      const double area = face_area_of(ex.Current());
      GProp_GProps edges;
      BRepGProp::LinearProperties(ex.Current(), edges);
      if (trace_level() >= 2) {
        Bnd_Box b;
        BRepBndLib::Add(ex.Current(), b);
        double x0, y0, z0, x1, y1, z1;
        b.Get(x0, y0, z0, x1, y1, z1);
        std::fprintf(stderr,
                     "  free piece %.4g mm2, width %.3g mm, box (%.3f %.3f "
                     "%.3f)-(%.3f %.3f %.3f)\n",
                     area, edges.Mass() > 0 ? 2 * area / edges.Mass() : 0.0, x0,
                     y0, z0, x1, y1, z1);
      }
      if (2 * area <= 10 * thickness * edges.Mass() &&
          inside_part(TopoDS::Face(ex.Current()))) {
        inside += area;
      } else if (2 * area <= thickness * edges.Mass()) {
        strips += area;
        builder.Add(with_strips, ex.Current());
      } else {
        builder.Add(kept, ex.Current());
        builder.Add(with_strips, ex.Current());
      }
    }
    if (trace_level() >= 1 && inside > 0)
      std::fprintf(stderr, "  dropped %.4g mm2 free inside the part\n", inside);
    return TopoDS_Shape(strips > 0.05 * volume ? with_strips : kept);
  };
  const TopoDS_Shape free_up =
      without_edge_strips(ctx.boolean_cut(objects, up));
  const TopoDS_Shape free_down =
      without_edge_strips(ctx.boolean_cut(objects, down));
  // The body's volume is its area x the thickness: the sliver width rule
  // of directed pieces applies to it as an area rule.
  GProp_GProps lp;
  BRepGProp::LinearProperties(BRepTools::OuterWire(p.face), lp);
  const double perimeter_ratio = p.area > 0 ? lp.Mass() / p.area : 0;
  const double tol = std::max(
      ctx.params().volume_relative_tolerance,
      ctx.params().sliver_width_relative * ctx.size() * perimeter_ratio);
  auto fraction = [&](double v) {
    const double f = std::clamp(v / volume, 0.0, 1.0);
    return f >= 1 - tol ? 1.0 : f <= tol ? 0.0 : f;
  };
  r.free_plus_fraction = fraction(measure(free_up));
  r.free_minus_fraction = fraction(measure(free_down));
  double both = 0;
  if (r.free_plus_fraction > 0 && r.free_minus_fraction > 0) {
    if (r.free_plus_fraction == 1 || r.free_minus_fraction == 1)
      both = std::min(r.free_plus_fraction, r.free_minus_fraction);
    else
      both = fraction(measure(ctx.boolean_common(free_up, free_down)));
  }
  r.accessible_fraction =
      std::clamp(r.free_plus_fraction + r.free_minus_fraction - both, 0.0, 1.0);
  if (r.accessible_fraction >= 1 - tol) r.accessible_fraction = 1;
  r.access = r.accessible_fraction >= 1   ? Access::kFullyAccessible
             : r.accessible_fraction <= 0 ? Access::kFullyInaccessible
                                          : Access::kPartiallyAccessible;
}

}  // namespace brep_detail
}  // namespace demold
