// ExactContext's booleans (exact_detail.hpp): the cut of a face by the
// sweeps that may shadow it, one tool at a time, with the checks that catch
// OCCT's failures on it and the splits by lines that replace a failed cut.
#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <IntCurvesFace_ShapeIntersector.hxx>
#include <Precision.hxx>
#include <ShapeFix_Shape.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <gp_Lin.hxx>
#include <set>
#include <sstream>
#include <stdexcept>

#include "brep/prepare.hpp"
#include "exact_detail.hpp"
#include "stages.hpp"

namespace demold {
namespace brep_detail {

namespace {

// Counts one boolean and its time, also when it throws (a timeout).
struct TimeInto {
  explicit TimeInto(ExactContext::Counters& c) : c_(c), t0_(Clock::now()) {
    ++c_.booleans;
  }
  ~TimeInto() {
    c_.boolean_ms +=
        std::chrono::duration<double, std::milli>(Clock::now() - t0_).count();
  }
  ExactContext::Counters& c_;
  Clock::time_point t0_;
};

// Both OCCT algorithms take arguments and tools, and the same options.
template <class Algo>
void run_algo(Algo& op, const TopTools_ListOfShape& objects,
              const TopTools_ListOfShape& tools, double fuzzy,
              Clock::time_point deadline, const char* name) {
  op.SetArguments(objects);
  op.SetTools(tools);
  op.SetRunParallel(false);  // OCCT stays single-threaded in a process
  op.SetNonDestructive(true);
  op.SetFuzzyValue(fuzzy);
  Handle(DeadlineIndicator) progress = new DeadlineIndicator(deadline);
  const auto t0 = Clock::now();
  op.Build(progress->Start());
  if (trace_level() >= 2)
    std::fprintf(
        stderr, "  %s: %d + %d shapes, %.0f ms\n", name, objects.Extent(),
        tools.Extent(),
        std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  if (Clock::now() > deadline) throw ExactTimeout{};
  if (op.HasErrors() || !op.IsDone()) {
    if (trace_level() >= 2) {
      std::ostringstream why;
      op.DumpErrors(why);
      std::fprintf(stderr, "  %s failed: %s\n", name, why.str().c_str());
    }
    throw ExactFailure{std::string(name) + " failed"};
  }
}

// The widest gap in a wire of `shape`'s faces: the largest distance
// between two ends of its edges at one vertex, on their curves (OCCT can
// merge the ends of a short edge into one vertex as tolerant as the edge
// is long, and drop the edge).
double widest_wire_gap(const TopoDS_Shape& shape) {
  double widest = 0;
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
    const TopoDS_Face& face = TopoDS::Face(f.Current());
    for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
      std::vector<std::pair<const void*, gp_Pnt>> ends;
      for (TopExp_Explorer e(w.Current(), TopAbs_EDGE); e.More(); e.Next()) {
        const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
        if (BRep_Tool::Degenerated(edge)) continue;
        TopoDS_Vertex a, b;
        TopExp::Vertices(edge, a, b);
        if (a.IsNull() || b.IsNull()) continue;
        const BRepAdaptor_Curve c(edge, face);
        ends.emplace_back(a.TShape().get(), c.Value(c.FirstParameter()));
        ends.emplace_back(b.TShape().get(), c.Value(c.LastParameter()));
      }
      for (size_t x = 0; x < ends.size(); ++x)
        for (size_t y = x + 1; y < ends.size(); ++y)
          if (ends[x].first == ends[y].first)
            widest = std::max(widest, ends[x].second.Distance(ends[y].second));
    }
  }
  return widest;
}

}  // namespace

void ExactContext::run_boolean(BRepAlgoAPI_BooleanOperation& op,
                               const TopTools_ListOfShape& objects,
                               const TopTools_ListOfShape& tools,
                               const char* name) {
  const TimeInto timer(counters_);
  run_algo(op, objects, tools, fuzzy_, deadline_, name);
}

void ExactContext::run_builder(BRepAlgoAPI_Splitter& op,
                               const TopTools_ListOfShape& objects,
                               const TopTools_ListOfShape& tools,
                               const char* name) {
  const TimeInto timer(counters_);
  run_algo(op, objects, tools, fuzzy_, deadline_, name);
}

bool ExactContext::emptied_outside(const TopoDS_Shape& before,
                                   const Bnd_Box& tool,
                                   const TopoDS_Shape& result) const {
  if (TopExp_Explorer(result, TopAbs_FACE).More()) return false;
  // Nothing is left: right only if all of `before` lay in the tool's box.
  // Boxes of curved faces are loose: the tight one decides.
  Bnd_Box tight;
  BRepBndLib::AddOptimal(before, tight, false, false);
  if (tight.IsVoid()) return false;
  Bnd_Box room = tool;
  room.Enlarge(params_.sliver_width_relative * size_);
  return room.IsOut(tight.CornerMin()) || room.IsOut(tight.CornerMax());
}

bool ExactContext::in_sweep(SweepSource& src, const Vec3& p) {
  // p lies in the sweep of face G along s d (length L) exactly when the
  // line from p back along -s d meets G within L: no solid to classify
  // (sweeps of pieces bounded by a seam edge are invalid solids, in which
  // OCCT's classifier finds inner points ON).
  if (!src.intersector) {
    src.intersector = std::make_unique<IntCurvesFace_ShapeIntersector>();
    src.intersector->Load(src.face, params_.sliver_width_relative * size_);
  }
  const gp_Dir back = src.sign > 0 ? d_.Reversed() : d_;
  src.intersector->Perform(gp_Lin(gp_Pnt(p.x, p.y, p.z), back),
                           params_.sliver_width_relative * size_, length_);
  if (!src.intersector->IsDone()) return false;
  // Inside the piece, not on its boundary: a face kept beside the sweep
  // has points whose lines graze the piece's edge. The intersector's ON
  // takes the 3D tolerance in the surface's parameters, so on a B-spline a
  // line well inside the piece can come out ON: such hits are classified
  // again with the tolerance turned into parameters
  // (ExactCuts.LinesThatMeetAPieceWellInsideItsEdgeAreInIt).
  for (int k = 1; k <= src.intersector->NbPnt(); ++k) {
    const TopAbs_State state = src.intersector->State(k);
    if (state == TopAbs_IN) return true;
    if (state != TopAbs_ON) continue;
    if (!src.classifier) {
      const BRepAdaptor_Surface s(src.face, false);
      const double tol3d = params_.sliver_width_relative * size_;
      const double tol2d =
          std::max(Precision::PConfusion(),
                   std::min(s.UResolution(tol3d), s.VResolution(tol3d)));
      src.classifier =
          std::make_unique<BRepTopAdaptor_FClass2d>(src.face, tol2d);
    }
    const gp_Pnt2d uv(src.intersector->UParameter(k),
                      src.intersector->VParameter(k));
    if (src.classifier->Perform(uv) == TopAbs_IN) return true;
  }
  return false;
}

double ExactContext::fraction_in_sweep(const TopoDS_Shape& faces,
                                       SweepSource& source, int grid) {
  double all = 0, in = 0;
  for (TopExp_Explorer ex(faces, TopAbs_FACE); ex.More(); ex.Next())
    for_each_inner_grid_point(TopoDS::Face(ex.Current()), grid,
                              [&](double u, double v, const Vec3& p,
                                  const Vec3&, const OutwardSurface& surface) {
                                const double w = surface.area_element(u, v);
                                all += w;
                                if (in_sweep(source, p)) in += w;
                              });
  return all > 0 ? in / all : 0;
}

bool ExactContext::wholly_in_sweep(const TopoDS_Shape& faces,
                                   SweepSource& source) {
  // Every point in: the sums of the weights in and of all are the same.
  for (TopExp_Explorer ex(faces, TopAbs_FACE); ex.More(); ex.Next())
    if (fraction_in_sweep(ex.Current(), source, 25) < 1) return false;
  return true;
}

TopoDS_Shape ExactContext::faces_outside(const TopoDS_Shape& shape,
                                         const Bnd_Box& tool_box,
                                         SweepSource& source, bool strict,
                                         bool& dropped) {
  BRep_Builder builder;
  TopoDS_Compound kept;
  builder.MakeCompound(kept);
  dropped = false;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& f = TopoDS::Face(ex.Current());
    Vec3 p, n;
    bool inside = false;
    if (inner_point(f, p, n))
      inside = !tool_box.IsOut(gp_Pnt(p.x, p.y, p.z)) && in_sweep(source, p);
    else if (strict)
      throw ExactFailure{
          "BRepAlgoAPI_Splitter made a face with no inner point"};
    if (trace_level() >= 3)
      std::fprintf(stderr,
                   "    split face %.4g mm2, inner (%.4f %.4f %.4f) %s\n",
                   face_area_of(f), p.x, p.y, p.z, inside ? "in" : "out");
    if (inside)
      dropped = true;
    else
      builder.Add(kept, f);
  }
  return kept;
}

TopoDS_Shape ExactContext::split_outside(BRepAlgoAPI_Splitter& op,
                                         const TopoDS_Shape& faces,
                                         const TopoDS_Shape& tool,
                                         const Bnd_Box& tool_box,
                                         SweepSource& source) {
  TopTools_ListOfShape objects, tools;
  objects.Append(faces);
  tools.Append(tool);
  run_builder(op, objects, tools, "BRepAlgoAPI_Splitter");
  bool dropped = false;
  return faces_outside(op.Shape(), tool_box, source, true, dropped);
}

TopoDS_Shape ExactContext::drop_faces_inside(const TopoDS_Shape& tool,
                                             const Bnd_Box& tool_box,
                                             const TopoDS_Shape& result) {
  // Only the sweeps of prism() are known well enough to test points in.
  auto source = sweep_sources_.find(tool.TShape().get());
  if (source == sweep_sources_.end()) return result;
  // A face the cut kept is outside its tool, or OCCT missed part of the
  // tool: a point of the face tells which. OCCT's cut can keep a face the
  // tool holds but only touches along its boundary (half of a hole across
  // d, whose edges lie on the walls of the other half's sweep), or cut a
  // sliver off it and keep the rest
  // (ExactTypes.TheFarHalfOfABoreCutsOffTheNearHalfsSweep).
  bool dropped = false;
  const TopoDS_Shape kept =
      faces_outside(result, tool_box, source->second, false, dropped);
  if (dropped && trace_level() >= 2)
    std::fprintf(stderr, "  dropped faces the cut kept inside its tool\n");
  return dropped ? kept : result;
}

bool ExactContext::sweeps_a_graph(const TopoDS_Shape& tool) const {
  const auto source = sweep_sources_.find(tool.TShape().get());
  if (source == sweep_sources_.end()) return false;
  switch (BRepAdaptor_Surface(source->second.face, false).GetType()) {
    case GeomAbs_Plane:
    case GeomAbs_Cylinder:
    case GeomAbs_Cone:
    case GeomAbs_Sphere:
    case GeomAbs_Torus:
      return true;
    default:
      return false;
  }
}

// boolean_cut's state across its tools.
struct ExactContext::CutState {
  TopoDS_Shape current;  // what is left
  bool of_faces = false;
  double current_area = -1;   // measured once a tool reaches it
  double original_area = -1;  // of the objects, where needed
  double current_gap = -1;    // widest_wire_gap(current), once needed
  TopTools_ListOfShape current_edges;
  // A sweep along d of a piece G covers at most area(G) / facing of a face
  // whose normal n has |n.d| >= facing; 0: no bound. exact_cos: all planes.
  double facing = 0;
  bool exact_cos = true;

  double area() {
    if (current_area < 0) current_area = face_area_of(current);
    return current_area;
  }
};

// One tool's cut of what is left.
struct ExactContext::ToolCut {
  TopoDS_Shape shape;  // the tool
  Bnd_Box box;         // its box
  TopTools_ListOfShape object, one;
  SweepSource* source = nullptr;  // where the tool is a sweep of prism()
  BRepAlgoAPI_Cut op;
  BRepAlgoAPI_Splitter split;  // its history, where it replaced the cut
  bool was_split = false;
  TopoDS_Shape cut;
  double cut_area = -1;  // of `cut`, once measured
};

// OCCT's cut can fail to build the faces it cut on valid faces and sweeps.
// The face is then split by the sweep instead, each part kept or dropped by
// its inner point's line; where the split fails too, what is left is dropped
// if lines from a 25 x 25 grid of each of its faces find it wholly in the
// sweep (only "all in", never "all out": a sweep narrower than the grid
// falls between its points), else the face fails
// (ExactCuts.WhereACutAndItsSplitFailLinesDecideWholePieces,
// ExactCuts.AFailedCutKeepsNoFaceThatLinesCannotPlace).
void ExactContext::cut_or_split(CutState& s, ToolCut& c) {
  try {
    run_boolean(c.op, c.object, c.one, "BRepAlgoAPI_Cut");
    c.cut = c.op.Shape();
    return;
  } catch (const ExactFailure&) {
    if (!s.of_faces || !c.source) throw;
  }
  try {
    c.cut = split_outside(c.split, s.current, c.shape, c.box, *c.source);
    c.was_split = true;
  } catch (const ExactFailure&) {
    if (!wholly_in_sweep(s.current, *c.source))
      throw ExactFailure{
          "BRepAlgoAPI_Cut failed, and lines do not find the face wholly "
          "in its sweep"};
    TopoDS_Compound nothing;
    BRep_Builder().MakeCompound(nothing);
    c.cut = nothing;
  }
  if (trace_level() >= 2)
    std::fprintf(stderr, "  the cut failed: %s\n",
                 c.was_split ? "split by the sweep" : "dropped by lines");
}

// A wire of the cut open on its curves, wider than any of the face's own
// (faces of some files have gaps), means OCCT merged the ends of a short
// edge on the tool's wall into one vertex and dropped the edge, and the face
// may have lost area outside the tool. The common is made too: where the two
// add up to the face, the cut stands; otherwise lines from a grid of the
// face's points pick the one they bear out (an empty common stands for no
// cut: false, the tool is skipped), and where neither is borne out within 5 %
// of the faces cut, neither stands
// (ExactCuts.ACutThatOpensAWireTakesNothingOutsideItsTool,
// ExactCuts.LinesDecideBetweenAnOpenCutAndAnEmptyCommon,
// ExactCuts.AnOpenCutAndACommonThatLinesBelieBothFail).
bool ExactContext::open_wire_stands(CutState& s, ToolCut& c,
                                    const TopTools_ListOfShape& objects) {
  if (s.current_gap < 0) s.current_gap = widest_wire_gap(s.current);
  if (!(widest_wire_gap(c.cut) >
        params_.sliver_width_relative * size_ + s.current_gap))
    return true;
  BRepAlgoAPI_Common common;
  run_boolean(common, c.object, c.one, "BRepAlgoAPI_Common");
  const double current_area = s.area();
  const double in_tool = face_area_of(common.Shape());
  const double outside = face_area_of(c.cut);
  const bool add_up =
      std::abs(outside + in_tool - current_area) <= 1e-3 * current_area;
  const double shadow =
      add_up || !c.source ? -1 : fraction_in_sweep(s.current, *c.source);
  if (trace_level() >= 2)
    std::fprintf(stderr,
                 "  cut with an open wire: %g outside + %g in the tool, "
                 "of %g; %g in the sweep by lines\n",
                 outside, in_tool, current_area, shadow);
  if (add_up) return true;
  if (shadow < 0) throw ExactFailure{"BRepAlgoAPI_Cut left an open wire"};
  const double off_cut =
      std::abs(1 - outside / current_area - shadow) * current_area;
  const double off_common =
      std::abs(in_tool / current_area - shadow) * current_area;
  if (s.original_area < 0) s.original_area = face_area_of(objects.First());
  if (std::min(off_cut, off_common) > 0.05 * s.original_area)
    throw ExactFailure{
        "BRepAlgoAPI_Cut left an open wire, and neither it nor the "
        "common agrees with the face's lines"};
  if (off_common < off_cut) {
    if (in_tool <= 1e-6 * current_area) return false;
    throw ExactFailure{"BRepAlgoAPI_Cut left an open wire"};
  }
  return true;
}

// The sweep of another piece of the same face meets this one along their
// silhouette, tangentially, where OCCT's cut can take what lies outside it.
// Where the cut takes area that lines from a grid of the face's points do
// not bear out (off by more than 5 % of the face), the face is split by the
// sweep instead; where that split disagrees grossly with the lines too (by
// 20 %: the grid misses thin shadows along the silhouette), neither stands.
// A split that leaves a face with no inner point keeps the cut, whose faces
// drop_faces_inside tests
// (ExactCuts.ASweepOfTheFacesOwnPieceTakesOnlyItsShadow,
// ExactCuts.ACutAndSplitThatLinesBelieNeitherStand).
void ExactContext::check_own_piece_cut(CutState& s, ToolCut& c) {
  const double current_area = s.area();
  c.cut_area = face_area_of(c.cut);
  if (!(c.cut_area < current_area * (1 - 1e-6))) return;
  const double shadow = fraction_in_sweep(s.current, *c.source);
  if (trace_level() >= 2)
    std::fprintf(stderr,
                 "  the sweep of the face's own piece took %g of %g; "
                 "%g in it by lines\n",
                 current_area - c.cut_area, current_area, shadow);
  if (!(std::abs((1 - c.cut_area / current_area) - shadow) > 0.05)) return;
  try {
    const TopoDS_Shape parts =
        split_outside(c.split, s.current, c.shape, c.box, *c.source);
    c.cut = parts;
    c.was_split = true;
    c.cut_area = face_area_of(c.cut);
  } catch (const ExactFailure&) {
  }
  if (c.was_split && std::abs((1 - c.cut_area / current_area) - shadow) > 0.2)
    throw ExactFailure{
        "the cuts by the sweep of the face's own piece disagree "
        "with its lines"};
}

// OCCT's cut can drop faces that lie outside its tool: a cut that removes
// more than the sweep can cover (area(G) / facing) is replaced by a split
// by the tool, each face of it kept or dropped by a point inside it; where
// the bound is exact (planes) and the split removes more too, the face
// fails (ExactCuts.APlaneKeepsWhatATinySweepCannotCover,
// ExactCuts.ACurvedFaceKeepsWhatATinySweepCannotCover).
void ExactContext::check_cut_within_cover(CutState& s, ToolCut& c) {
  const double current_area = s.area();
  const double most =
      c.source->area / s.facing * (1 + 1e-3) + 1e-9 * size_ * size_;
  c.cut_area = face_area_of(c.cut);
  if (!(current_area - c.cut_area > most)) return;
  if (trace_level() >= 2)
    std::fprintf(stderr, "  cut removed %g, its sweep covers <= %g\n",
                 current_area - c.cut_area, most);
  c.cut = split_outside(c.split, s.current, c.shape, c.box, *c.source);
  c.was_split = true;
  c.cut_area = face_area_of(c.cut);
  if (s.exact_cos && current_area - c.cut_area > most)
    throw ExactFailure{"BRepAlgoAPI_Cut removed more than its tool covers"};
}

// What a cut of faces leaves, checked: a cut that empties what lies outside
// its tool's box lost it; faces the cut kept inside the tool are dropped (a
// split's were each tested already); a cut never adds area, and where it did
// the faces it made are not to be trusted. Each failure leaves the face to
// the rays (ExactFailure).
TopoDS_Shape ExactContext::checked_cut(CutState& s, ToolCut& c,
                                       std::vector<CutStep>* steps) {
  if (emptied_outside(s.current, c.box, c.cut))
    throw ExactFailure{"BRepAlgoAPI_Cut lost what lies outside its tool"};
  TopoDS_Shape result = c.cut;
  if (!s.of_faces) return result;
  if (!c.was_split) result = drop_faces_inside(c.shape, c.box, result);
  const double current_area = s.area();
  const double result_area = c.cut_area >= 0 && result.IsSame(c.cut)
                                 ? c.cut_area
                                 : face_area_of(result);
  if (result_area > current_area * (1 + 1e-3) + 1e-9 * size_ * size_)
    throw ExactFailure{"BRepAlgoAPI_Cut added area"};
  s.current_area = result_area;
  if (steps) steps->push_back({c.shape, result_area});
  return result;
}

// The images of the outer edges that are still edges of `result`.
TopTools_ListOfShape ExactContext::kept_edges(const CutState& s, ToolCut& c,
                                              const TopoDS_Shape& result) {
  TopTools_IndexedMapOfShape present;
  TopExp::MapShapes(result, TopAbs_EDGE, present);
  TopTools_ListOfShape next;
  for (TopTools_ListOfShape::Iterator it(s.current_edges); it.More();
       it.Next()) {
    const TopTools_ListOfShape& images =
        c.was_split ? c.split.Modified(it.Value()) : c.op.Modified(it.Value());
    if (images.IsEmpty()) {
      if (present.Contains(it.Value())) next.Append(it.Value());
    } else {
      for (TopTools_ListOfShape::Iterator im(images); im.More(); im.Next())
        if (present.Contains(im.Value())) next.Append(im.Value());
    }
  }
  return next;
}

// One tool at a time: a cut by several tools at once makes the General Fuse
// intersect the tools with each other too, and the sweeps of neighbouring
// faces share their walls (coincident faces, the slowest case of OCCT's
// face/face intersection). A tool whose box misses what is left is skipped.
// After each cut, the tools still to come at this run's mean cut are weighed
// against the time left: a face that cannot finish stops now (ExactTimeout
// with gave_up), leaving the time to the next faces.
TopoDS_Shape ExactContext::boolean_cut(const TopTools_ListOfShape& objects,
                                       const TopTools_ListOfShape& tools,
                                       TopTools_ListOfShape* kept,
                                       const TopTools_ListOfShape* edges,
                                       std::vector<CutStep>* steps) {
  check_deadline();
  if (tools.IsEmpty()) {
    if (kept && edges) *kept = *edges;
    return objects.First();
  }
  CutState s;
  s.current = objects.First();
  s.of_faces = !TopExp_Explorer(s.current, TopAbs_SOLID).More();
  if (edges) s.current_edges = *edges;
  int left_tools = tools.Extent(), cuts = 0;
  double cut_ms = 0;
  // The bound is exact for planes; for curved faces it is estimated, and
  // only where the face clearly faces d (not a perpendicular face's
  // mid-surface).
  s.facing = s.of_faces ? facing_cos(s.current, d_, s.exact_cos) : 0;
  if (!s.exact_cos && s.facing < sin_band_) s.facing = 0;
  for (TopTools_ListOfShape::Iterator t(tools); t.More();
       t.Next(), --left_tools) {
    Bnd_Box left, box;
    BRepBndLib::Add(s.current, left);
    BRepBndLib::Add(t.Value(), box);
    if (left.IsVoid() || left.IsOut(box)) continue;
    ToolCut c;
    c.shape = t.Value();
    c.box = box;
    c.object.Append(s.current);
    c.one.Append(c.shape);
    const auto cut_start = Clock::now();
    const auto source = sweep_sources_.find(c.shape.TShape().get());
    if (source != sweep_sources_.end()) c.source = &source->second;
    cut_or_split(s, c);
    if (s.of_faces && !c.was_split && !open_wire_stands(s, c, objects))
      continue;
    if (s.of_faces && !c.was_split && face_ > 0 && c.source &&
        c.source->owner == face_)
      check_own_piece_cut(s, c);
    if (s.facing > 0 && !c.was_split && c.source) check_cut_within_cover(s, c);
    const TopoDS_Shape result = checked_cut(s, c, steps);
    if (kept && edges) s.current_edges = kept_edges(s, c, result);
    s.current = result;
    s.current_gap = -1;
    // Nothing left to cut: the later tools would be skipped by their boxes,
    // but would count against the budget in the give-up estimate below.
    if (!TopExp_Explorer(s.current, TopAbs_FACE).More() && s.of_faces) {
      if (kept && edges) *kept = s.current_edges;
      return s.current;
    }
    const auto now = Clock::now();
    if (trace_level() >= 2)
      std::fprintf(
          stderr, "  cut by tool %d: area %g volume %g, %.0f ms\n",
          tools.Extent() - left_tools,
          s.of_faces ? s.current_area : face_area_of(s.current),
          volume_of(s.current),
          std::chrono::duration<double, std::milli>(now - cut_start).count());
    check_deadline();
    // (Tools whose boxes miss what is left cost nothing: the factor allows
    // for them.)
    cut_ms +=
        std::chrono::duration<double, std::milli>(now - cut_start).count();
    ++cuts;
    if (cuts >= 2 && params_.give_up_factor > 0 &&
        deadline_ != Clock::time_point::max()) {
      const double left_ms =
          std::chrono::duration<double, std::milli>(deadline_ - now).count();
      if ((left_tools - 1) * cut_ms / cuts > params_.give_up_factor * left_ms)
        throw ExactTimeout{true};
    }
  }
  if (kept && edges) *kept = s.current_edges;
  return s.current;
}

TopoDS_Shape ExactContext::boolean_common(const TopoDS_Shape& a,
                                          const TopoDS_Shape& b) {
  check_deadline();
  BRepAlgoAPI_Common op;
  TopTools_ListOfShape args, tools;
  args.Append(a);
  tools.Append(b);
  run_boolean(op, args, tools, "BRepAlgoAPI_Common");
  return op.Shape();
}

}  // namespace brep_detail
}  // namespace demold
