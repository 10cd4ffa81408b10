// Positive and negative pieces (paper §3.2): the shadow of the part on the
// piece as the union of the sweeps of the faces facing it (Eqs. 1 and 3, per
// point), Eq. 2 for type 1 / type 2, §3.2.4 from the outer wire's images.
// See include/demold/exact.hpp for why this equals the paper's tests.
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <cstdio>

#include "exact_detail.hpp"
#include "stages.hpp"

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
  // Only faces that, seen along d, overlap the piece can reach into its
  // sweep and divide it (a face beside the sweep at most touches its
  // walls), and only in front of it along the sweep: a split by every face
  // in the sweep's box of a face spanning the part takes many seconds.
  for (FaceId g = 1; g <= ctx.face_count(); ++g)
    if (g != id && !ctx.face_box(g).IsOut(box) &&
        ctx.may_overlap_along_d(id, g, sign > 0 ? +1 : -1, sign > 0 ? +1 : -1))
      tools.Append(ctx.face(g));
  // Whether a cell of the sweep split by `sheets` joins both its ends.
  auto joins_both_ends = [&](const TopTools_ListOfShape& sheets) {
    BRepAlgoAPI_Splitter op;
    ctx.run_builder(op, objects, sheets, "BRepAlgoAPI_Splitter");
    const TopTools_IndexedMapOfShape base = images_of(op, mk.FirstShape());
    const TopTools_IndexedMapOfShape cap = images_of(op, mk.LastShape());
    for (TopExp_Explorer ex(op.Shape(), TopAbs_SOLID); ex.More(); ex.Next()) {
      ctx.check_deadline();
      if (has_face_in(ex.Current(), base) && has_face_in(ex.Current(), cap))
        return true;
    }
    return false;
  };
  if (!tools.IsEmpty() && !joins_both_ends(tools)) return 1;
  // The face's other pieces are sheets of ∂O too, and the cells lie wholly
  // inside or outside O only if every sheet in the sweep divides it: the
  // far half of a bore across d cuts off the near half's sweep, whatever
  // else does (tests/brep/test_exact.cpp,
  // TheFarHalfOfABoreCutsOffTheNearHalfsSweep). They are added only to a split
  // that found type 2: more sheets can only part cells, but a piece beside
  // this one meets its sweep's wall tangentially along their silhouette,
  // which OCCT's splitter does not always survive (a B-spline piece can
  // come out one cell with its neighbour piece in, and apart without it).
  const std::vector<SilhouettePiece>& own = ctx.pieces(id);
  bool more = false;
  for (size_t j = 0; j < own.size(); ++j) {
    if (j == k || own[j].area <= 0) continue;
    Bnd_Box piece_box;
    BRepBndLib::Add(own[j].face, piece_box);
    if (piece_box.IsOut(box)) continue;
    tools.Append(own[j].face);
    more = true;
  }
  if (!more) return 2;
  try {
    return joins_both_ends(tools) ? 2 : 1;
  } catch (const ExactFailure&) {
    return 2;  // as without them
  }
}

// Eq. 2 for the pieces `ks` under its own share of the face's budget: the
// split of a sweep by the faces in it is the dearest step (many seconds for
// a face spanning the part), and it only tells type 1 from type 2 of a face
// whose class is already known. Type 2 when any piece is; when the share
// runs out first the type is unknown (-1), and so it is where an OCCT
// operation of it fails (-2): the hybrid mode keeps the rays' type, and the
// face its exact class.
int inaccessible_type_within_budget(ExactContext& ctx, FaceId id,
                                    const std::vector<size_t>& ks) {
  const Clock::time_point face_deadline = ctx.deadline();
  const double share =
      ctx.params().face_timeout_s * ctx.params().type_budget_fraction;
  ctx.set_deadline(
      std::min(face_deadline, deadline_after(Clock::now(), share)));
  int type = 1;
  struct Trace {  // the time of Eq. 2, however it ends
    FaceId id;
    Stopwatch watch;
    ~Trace() {
      if (trace_level() >= 1)
        std::fprintf(stderr, "  type of face %d: %.0f ms\n", id, watch.ms());
    }
  } trace{id, {}};
  try {
    for (size_t k : ks)
      if (inaccessible_type(ctx, id, k) == 2) {
        type = 2;
        break;
      }
  } catch (const ExactTimeout&) {
    ctx.set_deadline(face_deadline);
    ctx.check_deadline();  // the face's own budget: a timeout of the face
    type = -1;
  } catch (const ExactFailure&) {
    // The class stands without its type (the split of Eq. 2 can fail where
    // the cut did not; tests/hybrid/test_hybrid.cpp keeps such a face's
    // class, TypeTimeoutKeepsTheExactClassAndTheRaysType).
    type = -2;
  }
  ctx.set_deadline(face_deadline);
  return type;
}

// Eq. 2 without the split, where one sheet of the part covers the pieces:
// when the sweep of one piece of one face G alone cuts away all of them,
// and G's piece is a graph over its projection (sweeps_a_graph), G is a
// sheet of the part's boundary across the whole of their sweep, in front of
// them, with the part just behind it: every path from the pieces to the far
// end of their sweep crosses G, into the part. The sweep is cut off: type 1.
// (The split costs far more than the extra cut, where one is needed:
// tests/brep/test_exact.cpp, CoveredFacesNeedNoSplit.) `steps`: the cuts that emptied
// the pieces, of total area `area`; `tol`: the emptiness tolerance.
bool covered_by_one_sheet(ExactContext& ctx,
                          const TopTools_ListOfShape& objects,
                          const std::vector<ExactContext::CutStep>& steps,
                          double area, double tol) {
  size_t last = 0;
  while (last < steps.size() && steps[last].area_after > tol * area) ++last;
  if (last == steps.size() || !ctx.sweeps_a_graph(steps[last].tool))
    return false;
  bool alone = true;  // no earlier cut took anything
  for (size_t k = 0; k < last; ++k)
    alone = alone && steps[k].area_after >= (1 - tol) * area;
  if (alone) return true;
  TopTools_ListOfShape one;
  one.Append(steps[last].tool);
  try {
    return face_area_of(ctx.boolean_cut(objects, one)) <= tol * area;
  } catch (const ExactFailure&) {
    return false;
  }
}

}  // namespace

int classify_directed_pieces(ExactContext& ctx, FaceId id,
                             const std::vector<size_t>& ks, RegionAccess& r) {
  const std::vector<SilhouettePiece>& pieces = ctx.pieces(id);
  const Orientation own = pieces.at(ks.front()).orientation;
  const Orientation against = own == Orientation::kPositive
                                  ? Orientation::kNegative
                                  : Orientation::kPositive;
  // All pieces of one orientation are cut together: one boolean per sweep
  // instead of one per sweep and piece (a B-spline face can have tens of
  // pieces, most under the same sweeps).
  Bnd_Box box;
  TopoDS_Compound group;
  BRep_Builder builder;
  builder.MakeCompound(group);
  TopTools_ListOfShape objects, outer, kept;
  double area = 0;
  for (size_t k : ks) {
    const SilhouettePiece& p = pieces[k];
    BRepBndLib::Add(p.face, box);
    builder.Add(group, p.face);
    area += p.area;
    const TopoDS_Wire wire = BRepTools::OuterWire(p.face);
    for (TopExp_Explorer ex(wire, TopAbs_EDGE); ex.More(); ex.Next())
      outer.Append(ex.Current());
  }
  // Sweeps of the wanted orientation: never one of these pieces.
  const TopTools_ListOfShape tools = ctx.shadow_tools(
      box, against, id, ks.front(), nullptr, ExactContext::Prune::kOverlap);
  objects.Append(ks.size() == 1 ? TopoDS_Shape(pieces[ks.front()].face)
                                : TopoDS_Shape(group));
  std::vector<ExactContext::CutStep> steps;
  const TopoDS_Shape free =
      ctx.boolean_cut(objects, tools, &kept, &outer, &steps);
  const double wire_length = length_of(outer);
  const double tol = area > 0 ? std::max(ctx.params().volume_relative_tolerance,
                                         ctx.params().sliver_width_relative *
                                             ctx.size() * wire_length / area)
                              : 0.0;
  const double fraction =
      area > 0 ? std::clamp(face_area_of(free) / area, 0.0, 1.0) : 1.0;
  r.orientation = own;
  r.area = area;
  r.boundary = Boundary::kNone;
  if (fraction >= 1 - tol) {
    r.access = Access::kFullyAccessible;
    r.accessible_fraction = 1;
    return 0;
  }
  if (fraction <= tol) {
    r.access = Access::kFullyInaccessible;
    r.accessible_fraction = 0;
    if (ctx.params().type_by_covering_sheet &&
        covered_by_one_sheet(ctx, objects, steps, area, tol))
      return 1;
    if (ctx.take_type_from_rays()) return 1;
    return inaccessible_type_within_budget(ctx, id, ks);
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
