// The exact path's part-level cache (silhouette pieces, their sweeps and
// boxes) and ExactAnalyzer, which classifies one face from its pieces under
// the face and part time budgets. See include/demold/exact.hpp.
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

int trace_level() {
  static const int level = [] {
    const char* v = std::getenv("DEMOLD_EXACT_TRACE");
    return v ? std::max(1, std::atoi(v)) : 0;
  }();
  return level;
}

double face_area_of(const TopoDS_Shape& s) {
  GProp_GProps props;
  BRepGProp::SurfaceProperties(s, props);
  return std::abs(props.Mass());
}

double face_area_precise(const TopoDS_Shape& s) {
  GProp_GProps props;
  BRepGProp::SurfaceProperties(s, props, 1e-5);
  return std::abs(props.Mass());
}

TopoDS_Shape sweep_of(const TopoDS_Face& face, const gp_Vec& v) {
  BRepPrimAPI_MakePrism mk(face, v, true);
  if (!mk.IsDone()) return {};
  TopoDS_Shape shape = mk.Shape();
  // Where the normal at the middle of the face's UV box faces along v, the
  // solid is the right way out; elsewhere (past the silhouette, or off the
  // face) the infinite point tells.
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  Vec3 p, n;
  if (OutwardSurface(face).evaluate(0.5 * (u0 + u1), 0.5 * (v0 + v1), p, n) &&
      n.x * v.X() + n.y * v.Y() + n.z * v.Z() > 0)
    return shape;
  BRepClass3d_SolidClassifier infinity(shape);
  infinity.PerformInfinitePoint(Precision::Confusion());
  if (infinity.State() == TopAbs_IN) shape.Reverse();
  return shape;
}

bool has_seam_edge(const TopoDS_Face& face) {
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next())
    if (BRep_Tool::IsClosed(TopoDS::Edge(ex.Current()), face)) return true;
  return false;
}

bool inner_point(const TopoDS_Face& face, Vec3& p, Vec3& n) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  const OutwardSurface surface(face);
  BRepTopAdaptor_FClass2d classifier(face, 1e-9);
  for (int grid = 1; grid <= 9; grid += 2)
    for (int i = 0; i < grid; ++i)
      for (int j = 0; j < grid; ++j) {
        const double u = u0 + (u1 - u0) * (i + 0.5) / grid;
        const double v = v0 + (v1 - v0) * (j + 0.5) / grid;
        if (classifier.Perform(gp_Pnt2d(u, v)) == TopAbs_IN &&
            surface.evaluate(u, v, p, n))
          return true;
      }
  return false;
}

double facing_cos(const TopoDS_Shape& faces, const gp_Dir& d, bool& exact) {
  exact = true;
  double c = -1;
  for (TopExp_Explorer ex(faces, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& f = TopoDS::Face(ex.Current());
    BRepAdaptor_Surface s(f, false);
    if (s.GetType() == GeomAbs_Plane) {
      const double ci = std::abs(s.Plane().Axis().Direction().Dot(d));
      c = c < 0 ? ci : std::min(c, ci);
      continue;
    }
    // Curved: the least |n.d| on a grid over the face's UV box, halved
    // for what lies between the grid's points.
    exact = false;
    double u0, u1, v0, v1;
    BRepTools::UVBounds(f, u0, u1, v0, v1);
    constexpr int kGrid = 5;
    for (int i = 0; i < kGrid; ++i)
      for (int j = 0; j < kGrid; ++j) {
        const double u = u0 + (u1 - u0) * (i + 0.5) / kGrid;
        const double v = v0 + (v1 - v0) * (j + 0.5) / kGrid;
        gp_Pnt p;
        gp_Vec du, dv;
        s.D1(u, v, p, du, dv);
        const gp_Vec n = du.Crossed(dv);
        if (n.Magnitude() < 1e-12) return 0;
        const double ci = 0.5 * std::abs(n.Normalized().Dot(gp_Vec(d)));
        c = c < 0 ? ci : std::min(c, ci);
      }
  }
  return std::max(c, 0.0);
}

double volume_of(const TopoDS_Shape& s) {
  if (s.IsNull()) return 0;
  GProp_GProps props;
  BRepGProp::VolumeProperties(s, props);
  return std::abs(props.Mass());
}

int count_solids(const TopoDS_Shape& s) {
  int n = 0;
  for (TopExp_Explorer ex(s, TopAbs_SOLID); ex.More(); ex.Next()) ++n;
  return n;
}

ExactContext::ExactContext(const TopoDS_Shape& solid, const Vec3& direction,
                           double diagonal, const ExactParams& params,
                           const PartData* part)
    : solid_(solid),
      d_(direction.x, direction.y, direction.z),
      params_(params),
      size_(diagonal > 0 ? diagonal : 1.0) {
  TopExp::MapShapes(solid_, TopAbs_FACE, faces_);
  if (part && part->faces.size() == static_cast<size_t>(faces_.Extent()))
    part_ = part;
  exact_mesh_.assign(static_cast<size_t>(faces_.Extent()) + 1, -1);
  if (part && params_.prune_by_projection &&
      part->faces.size() == static_cast<size_t>(faces_.Extent())) {
    projected_ = std::make_unique<ProjectedFaces>(*part, direction);
    deflection_ = part->deflection_or_default();
  }
  length_ = params_.sweep_length_factor * size_;
  fuzzy_ = params_.fuzzy_relative * size_;
  sin_band_ = std::sin(params_.perpendicular_band_deg * M_PI / 180.0);
  cache_.resize(static_cast<size_t>(faces_.Extent()) + 1);
  // Boxes of the faces (from their triangulations when meshed), enlarged by
  // twice the default deflection to cover the exact surface.
  face_boxes_.resize(cache_.size());
  raw_boxes_.resize(cache_.size());
  for (int g = 1; g <= faces_.Extent(); ++g) {
    Bnd_Box fb;
    BRepBndLib::Add(faces_(g), fb);
    fb.Enlarge(2e-3 * size_);
    raw_boxes_[static_cast<size_t>(g)] = fb;
    const gp_Pnt lo = fb.CornerMin(), hi = fb.CornerMax();
    const gp_Vec shift = gp_Vec(d_) * length_;
    fb.Add(lo.Translated(shift));
    fb.Add(hi.Translated(shift));
    fb.Add(lo.Translated(-shift));
    fb.Add(hi.Translated(-shift));
    face_boxes_[static_cast<size_t>(g)] = fb;
  }
}

bool ExactContext::exact_mesh(FaceId id) {
  const size_t i = static_cast<size_t>(id);
  if (exact_mesh_[i] < 0) {
    bool exact = BRepAdaptor_Surface(face(id)).GetType() == GeomAbs_Plane;
    for (TopExp_Explorer ex(faces_(id), TopAbs_EDGE); exact && ex.More();
         ex.Next()) {
      const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
      if (BRep_Tool::Degenerated(e)) continue;
      exact = BRepAdaptor_Curve(e).GetType() == GeomAbs_Line;
    }
    exact_mesh_[i] = exact ? 1 : 0;
  }
  return exact_mesh_[i] == 1;
}

double ExactContext::overlap_depth(FaceId a, FaceId b) {
  // Planes bounded by lines are meshed exactly: touching is no overlap, and
  // an overlap thinner than a sliver is none. Otherwise each mesh may be off
  // its surface by the deflection: only a gap of two of them is sure.
  if (exact_mesh(a) && exact_mesh(b))
    return params_.sliver_width_relative * size_;
  return -2 * deflection_;
}

bool ExactContext::may_overlap_along_d(FaceId a, FaceId b, int toward,
                                       int a_facing, int b_facing) {
  if (!projected_ || a == b) return true;
  return projected_->overlap_in_front(a, b, overlap_depth(a, b), toward,
                                      -2 * deflection_, a_facing, b_facing);
}

bool ExactContext::may_reach_along_d(FaceId a, FaceId b) {
  if (!projected_ || a == b) return true;
  // The body reaches the offset thickness out (the mid-surface half of it),
  // and each mesh may be a deflection off its surface.
  const double error = exact_mesh(a) && exact_mesh(b)
                           ? params_.sliver_width_relative * size_
                           : 2 * deflection_;
  return projected_->near(a, b, params_.offset_relative * size_ + error);
}

TopoDS_Face ExactContext::face(FaceId id) const {
  return TopoDS::Face(faces_(id));
}

bool ExactContext::inside_solid(const Vec3& p) {
  // Loading explores every face of the solid (tens of ms on the real
  // parts); each point after that is one classification.
  if (!classifier_)
    classifier_ = std::make_unique<BRepClass3d_SolidClassifier>(solid_);
  classifier_->Perform(gp_Pnt(p.x, p.y, p.z), 1e-7 * size_);
  return classifier_->State() == TopAbs_IN;
}

bool ExactContext::has_concave_edge_over(FaceId id, double min_deg) const {
  if (!part_ || id < 1 ||
      static_cast<size_t>(id) >= part_->graph.incident.size())
    return false;
  for (uint32_t e : part_->graph.incident[static_cast<size_t>(id)]) {
    const GraphEdge& g = part_->graph.edges[e];
    if (g.convexity == Convexity::kConcave && g.angle_deg >= min_deg)
      return true;
  }
  return false;
}

double ExactContext::solid_volume() {
  if (!volume_) volume_ = volume_of(solid_);
  return *volume_;
}

ExactContext::PieceCache& ExactContext::cache(FaceId id) {
  std::optional<PieceCache>& c = cache_.at(static_cast<size_t>(id));
  if (!c) {
    PieceCache pc;
    const Stopwatch watch;
    pc.pieces = silhouette_split(face(id), d_, sin_band_, fuzzy_);
    counters_.split_ms += watch.ms();
    pc.prisms.resize(pc.pieces.size());
    pc.boxes.resize(pc.pieces.size());
    c = std::move(pc);
  }
  return *c;
}

size_t ExactContext::piece_count(FaceId id) const {
  if (id < 1 || static_cast<size_t>(id) >= cache_.size()) return 0;
  const std::optional<PieceCache>& c = cache_[static_cast<size_t>(id)];
  return c ? c->pieces.size() : 0;
}

const std::vector<SilhouettePiece>& ExactContext::pieces(FaceId id) {
  return cache(id).pieces;
}

const TopoDS_Shape& ExactContext::prism(FaceId id, size_t k) {
  PieceCache& c = cache(id);
  if (!c.prisms[k]) {
    const Stopwatch watch;
    const SilhouettePiece& p = c.pieces[k];
    TopoDS_Shape shape;
    Bnd_Box box;
    if (p.orientation == Orientation::kPositive ||
        p.orientation == Orientation::kNegative) {
      const double sign = p.orientation == Orientation::kPositive ? 1 : -1;
      shape = sweep_of(p.face, gp_Vec(d_) * (sign * length_));
      if (!shape.IsNull()) {
        // A piece bounded by its face's seam edge (which keeps both
        // p-curves) sweeps to an unorientable solid, and cuts by it go wrong
        // (Bottom.brep: the sweep of half of the cone, face 93, emptied a
        // small cylinder, face 15, that nothing lies under). The sweep of a
        // mended copy of the piece is valid. Mended on a copy: ShapeFix
        // changes tolerances in place, and the piece shares its edges with
        // the part (a fix in place made a later cut of Power_Jack_PTH hang).
        if (has_seam_edge(p.face) && !BRepCheck_Analyzer(shape).IsValid()) {
          ShapeFix_Shape fix(BRepBuilderAPI_Copy(p.face).Shape());
          fix.Perform();
          const TopoDS_Shape mended =
              fix.Shape().ShapeType() == TopAbs_FACE
                  ? sweep_of(TopoDS::Face(fix.Shape()),
                             gp_Vec(d_) * (sign * length_))
                  : TopoDS_Shape();
          if (!mended.IsNull() && BRepCheck_Analyzer(mended).IsValid())
            shape = mended;
        }
        BRepBndLib::Add(shape, box);
        SweepSource& source = sweep_sources_[shape.TShape().get()];
        source.owner = id;
        source.face = p.face;
        source.sign = sign;
        source.area = p.area;
      }
    }
    c.prisms[k] = shape;
    c.boxes[k] = box;
    counters_.prism_ms += watch.ms();
  }
  return *c.prisms[k];
}

const Bnd_Box& ExactContext::prism_box(FaceId id, size_t k) {
  prism(id, k);
  return cache(id).boxes[k];
}

void ExactContext::set_face(FaceId id) { face_ = id; }

TopTools_ListOfShape ExactContext::shadow_tools(
    const Bnd_Box& box, Orientation wanted, FaceId skip_face, size_t skip_piece,
    std::vector<FaceId>* owners, Prune prune) {
  TopTools_ListOfShape tools;
  Bnd_Box probe = box;
  probe.Enlarge(1e-6 * size_);
  for (FaceId g = 1; g <= faces_.Extent(); ++g) {
    // The face's swept box first: a cheap reject before splitting it.
    if (face_boxes_[static_cast<size_t>(g)].IsOut(probe)) continue;
    // Then the meshes seen along d: a face whose projection does not
    // overlap the source's cannot shadow any point of it.
    // Sweeps of negative faces come down onto a positive source: they must
    // lie in front of it along +d; those of positive faces, along -d.
    if (prune == Prune::kOverlap &&
        !may_overlap_along_d(skip_face, g,
                             wanted == Orientation::kNegative ? +1 : -1,
                             wanted == Orientation::kNegative ? +1 : -1,
                             wanted == Orientation::kPositive ? +1 : -1))
      continue;
    if (prune == Prune::kNear && !may_reach_along_d(skip_face, g)) continue;
    const std::vector<SilhouettePiece>& ps = pieces(g);
    bool used = false;
    for (size_t k = 0; k < ps.size(); ++k) {
      if (g == skip_face && k == skip_piece) continue;
      if (ps[k].orientation != wanted || ps[k].area <= 0) continue;
      const TopoDS_Shape& pr = prism(g, k);
      if (pr.IsNull()) continue;
      if (prism_box(g, k).IsOut(probe)) continue;
      tools.Append(pr);
      ++counters_.tools;
      if (trace_level() >= 3) {
        GProp_GProps props;
        BRepGProp::VolumeProperties(pr, props);
        std::fprintf(stderr, "  tool %d.%zu: piece area %g, volume %g\n", g, k,
                     ps[k].area, props.Mass());
      } else if (trace_level() >= 2) {
        std::fprintf(stderr, "  tool %d.%zu\n", g, k);
      }
      used = true;
    }
    if (used && owners) owners->push_back(g);
    check_deadline();
  }
  return tools;
}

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
  // takes the 3D tolerance in the surface's parameters: on a B-spline of
  // occt/bug33398.step (solid 3, face 269 along +x) a line 0.0011 in u off
  // an edge, well inside its own piece, came out ON, and the face 31 %
  // free where every line is blocked. Such hits are classified again with
  // the tolerance in parameters.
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
  // tool: a point of the face tells which. OCCT's cut keeps a face the tool
  // holds but only touches along its boundary (half of a hole across d,
  // whose edges lie on the walls of the other half's sweep: Bottom.brep
  // face 313 came out free), or cuts a sliver off it and keeps the rest
  // (Bottom.brep face 317 along x, a hole across d: 22 % free).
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
  // One tool at a time: a cut by several tools at once makes the General
  // Fuse intersect the tools with each other too, and the sweeps of
  // neighbouring faces share their walls (coincident faces, the slowest
  // case of OCCT's face/face intersection). On ec_soapbox-A that made one
  // cut of a face by 5 prisms take 3-5 s.
  TopoDS_Shape current = objects.First();
  const bool of_faces = !TopExp_Explorer(current, TopAbs_SOLID).More();
  double current_area = -1;   // measured once a tool reaches it
  double original_area = -1;  // of the objects, where needed
  double current_gap = -1;    // widest_wire_gap(current), once needed
  TopTools_ListOfShape current_edges;
  if (edges) current_edges = *edges;
  int left_tools = tools.Extent(), cuts = 0;
  double cut_ms = 0;
  // A sweep along d of a piece G covers at most area(G) / c of a face
  // whose normal n has |n.d| >= c: a cut that removes more went wrong.
  // Exact for planes; for curved faces c is estimated, and only where the
  // face clearly faces d (not a perpendicular face's mid-surface).
  bool exact_cos = true;
  double facing = of_faces ? facing_cos(current, d_, exact_cos) : 0;
  if (!exact_cos && facing < sin_band_) facing = 0;
  for (TopTools_ListOfShape::Iterator t(tools); t.More();
       t.Next(), --left_tools) {
    // A tool whose box misses what is left cannot cut it.
    Bnd_Box left, tool;
    BRepBndLib::Add(current, left);
    BRepBndLib::Add(t.Value(), tool);
    if (left.IsVoid() || left.IsOut(tool)) continue;
    TopTools_ListOfShape object, one;
    object.Append(current);
    one.Append(t.Value());
    const auto cut_start = Clock::now();
    const auto source = sweep_sources_.find(t.Value().TShape().get());
    const bool known = source != sweep_sources_.end();
    BRepAlgoAPI_Cut op;
    BRepAlgoAPI_Splitter split;  // its history, where it replaced the cut
    bool was_split = false;
    TopoDS_Shape cut;
    try {
      run_boolean(op, object, one, "BRepAlgoAPI_Cut");
      cut = op.Shape();
    } catch (const ExactFailure&) {
      // OCCT's cut can fail to build the faces it cut
      // (BOPAlgo_AlertBuilderFailed: 11 faces of sparkfun/
      // Tactal_Switch_THRU_12mmx12mmx8mm_Black.stp along +x and +y, valid
      // faces and sweeps; a fuzzy value up to 1e-4 of the part's size did
      // not help). The face is split by the sweep instead, each part kept or
      // dropped by its inner point's line, as where a cut goes wrong below;
      // where the split fails too (it did on all 11), what is left of the
      // face is dropped if lines from a 25 x 25 grid of each of its faces
      // find it wholly in the sweep. Otherwise the face fails.
      if (!of_faces || !known) throw;
      try {
        cut = split_outside(split, current, t.Value(), tool, source->second);
        was_split = true;
      } catch (const ExactFailure&) {
        // Only "all in: nothing left", not "all out: all kept": a sweep
        // narrower than the grid falls between its points
        // (sparkfun/MagJack_PoE_RJ45.step along +x, face 421: the sweep of
        // face 423 covers a strip 0.09 mm wide, and a 9 x 9 grid kept the
        // whole face).
        if (!wholly_in_sweep(current, source->second))
          throw ExactFailure{
              "BRepAlgoAPI_Cut failed, and lines do not find the face wholly "
              "in its sweep"};
        TopoDS_Compound nothing;
        BRep_Builder().MakeCompound(nothing);
        cut = nothing;
      }
      if (trace_level() >= 2)
        std::fprintf(stderr, "  the cut failed: %s\n",
                     was_split ? "split by the sweep" : "dropped by lines");
    }
    if (of_faces && current_gap < 0) current_gap = widest_wire_gap(current);
    if (of_faces && !was_split &&
        widest_wire_gap(cut) >
            params_.sliver_width_relative * size_ + current_gap) {
      // A wire of the cut is open on its curves, wider than any of the
      // face's own (the faces of some STEP files have gaps). OCCT can merge
      // the ends of a short edge of the face that lies on the tool's wall
      // into one vertex, as tolerant as the edge is long, and drop the
      // edge: the face loses area that lies outside the tool (sparkfun/
      // M.2-E.step along +y: the sweep of face 1005, whose wall runs along
      // an edge of face 984's mid-surface, took 13 % of it, where their
      // common is empty and every line from it runs free). So the common
      // is made too: where the two add up to the face, the cut stands.
      // Otherwise lines from a grid of the face's points pick the one they
      // bear out; an empty common stands for no cut. (On occt/r0901_ec.stp
      // along +y the common was the wrong one: four sweeps each took a
      // third of what was left of face 31, in common with none, and lines
      // find all of the face blocked.)
      BRepAlgoAPI_Common common;
      run_boolean(common, object, one, "BRepAlgoAPI_Common");
      if (current_area < 0) current_area = face_area_of(current);
      const double in_tool = face_area_of(common.Shape());
      const double outside = face_area_of(cut);
      const bool add_up =
          std::abs(outside + in_tool - current_area) <= 1e-3 * current_area;
      const double shadow =
          add_up || !known ? -1 : fraction_in_sweep(current, source->second);
      if (trace_level() >= 2)
        std::fprintf(stderr,
                     "  cut with an open wire: %g outside + %g in the tool, "
                     "of %g; %g in the sweep by lines\n",
                     outside, in_tool, current_area, shadow);
      if (!add_up) {
        if (shadow < 0) throw ExactFailure{"BRepAlgoAPI_Cut left an open wire"};
        const double off_cut =
            std::abs(1 - outside / current_area - shadow) * current_area;
        const double off_common =
            std::abs(in_tool / current_area - shadow) * current_area;
        // Neither borne out, by more than 5 % of the faces cut (not of what
        // is left of them): neither stands (occt/r0901_ec.stp along +z,
        // face 220: the cut took 18 % of a piece, the common 18 %, and
        // lines find all of it in the sweep).
        if (original_area < 0) original_area = face_area_of(objects.First());
        if (std::min(off_cut, off_common) > 0.05 * original_area)
          throw ExactFailure{
              "BRepAlgoAPI_Cut left an open wire, and neither it nor the "
              "common agrees with the face's lines"};
        if (off_common < off_cut) {
          if (in_tool <= 1e-6 * current_area) continue;
          throw ExactFailure{"BRepAlgoAPI_Cut left an open wire"};
        }
      }
    }
    double cut_area = -1;  // of `cut`, once measured
    if (of_faces && !was_split && face_ > 0 && known &&
        source->second.owner == face_) {
      // The sweep of another piece of the same face: it meets this one
      // along their silhouette, tangentially, where OCCT's cut can take
      // what lies outside it (occt/Bottom.brep along +x: the sweep of the
      // positive piece of face 262 took all of its negative piece, 69 %
      // free by lines). Where the cut takes area that lines from a grid of
      // the face's points do not bear out (off by more than 5 % of the
      // face), the face is split by the sweep instead, each part kept or
      // dropped by its inner point's line. (Most faces are convex across
      // their silhouette: the cut takes nothing, and no line is cast.)
      if (current_area < 0) current_area = face_area_of(current);
      cut_area = face_area_of(cut);
      if (cut_area < current_area * (1 - 1e-6)) {
        const double shadow = fraction_in_sweep(current, source->second);
        if (trace_level() >= 2)
          std::fprintf(stderr,
                       "  the sweep of the face's own piece took %g of %g; "
                       "%g in it by lines\n",
                       current_area - cut_area, current_area, shadow);
        if (std::abs((1 - cut_area / current_area) - shadow) > 0.05) {
          // (A split that leaves a face with no inner point keeps the cut,
          // whose faces drop_faces_inside tests below: occt/Bottom.brep +x,
          // face 317, a hole across d whose halves face each other.)
          try {
            const TopoDS_Shape parts =
                split_outside(split, current, t.Value(), tool, source->second);
            cut = parts;
            was_split = true;
            cut_area = face_area_of(cut);
          } catch (const ExactFailure&) {
          }
          // The split keeps or drops each of its faces by one point: where
          // it did not cut along the sweep's edge either, neither stands
          // (occt/trj10_b2-oc-214.stp +y, face 103: lines from 30 % of its
          // negative piece meet its positive piece, and both took it all).
          // Only a gross disagreement: the grid misses thin shadows along
          // the silhouette (Bottom +x face 262: the split takes 6 % of what
          // is left, a strip no grid point falls in).
          if (was_split &&
              std::abs((1 - cut_area / current_area) - shadow) > 0.2)
            throw ExactFailure{
                "the cuts by the sweep of the face's own piece disagree "
                "with its lines"};
        }
      }
    }
    if (facing > 0 && !was_split) {
      // OCCT's cut can also drop faces that lie outside its tool (occt/
      // Bottom.brep along +y: the sweep of a 0.003 mm2 piece of face 4
      // took 58 mm2 of face 16, a plane facing d; a fuzzy value did not
      // help). Then the face is split by the tool instead, and each face
      // of the split kept or dropped by a point inside it.
      if (known) {
        if (current_area < 0) current_area = face_area_of(current);
        const double most =
            source->second.area / facing * (1 + 1e-3) + 1e-9 * size_ * size_;
        cut_area = face_area_of(cut);
        if (current_area - cut_area > most) {
          if (trace_level() >= 2)
            std::fprintf(stderr, "  cut removed %g, its sweep covers <= %g\n",
                         current_area - cut_area, most);
          cut = split_outside(split, current, t.Value(), tool, source->second);
          was_split = true;
          cut_area = face_area_of(cut);
          // (Where c is only estimated, the split's own classification
          // stands.)
          if (exact_cos && current_area - cut_area > most)
            throw ExactFailure{
                "BRepAlgoAPI_Cut removed more than its tool covers"};
        }
      }
    }
    // OCCT's cut can drop a whole face that a tiny tool only touches (a
    // 0.004 mm2 piece of a B-spline of occt/bug33398.step emptied a 550 mm2
    // cylinder it meets at one end; a fuzzy value did not help): the face
    // is then left to the rays.
    if (emptied_outside(current, tool, cut))
      throw ExactFailure{"BRepAlgoAPI_Cut lost what lies outside its tool"};
    TopoDS_Shape result = cut;
    if (of_faces) {
      // (A split's faces were each tested already.)
      if (!was_split) result = drop_faces_inside(t.Value(), tool, result);
      // A cut never adds area. Where it did (by a quarter, on a hole of
      // Bottom.brep: a cylinder half cut by the sweep of a face tangent to
      // it), the faces it made are not to be trusted: left to the rays.
      if (current_area < 0) current_area = face_area_of(current);
      const double result_area =
          cut_area >= 0 && result.IsSame(cut) ? cut_area : face_area_of(result);
      if (result_area > current_area * (1 + 1e-3) + 1e-9 * size_ * size_)
        throw ExactFailure{"BRepAlgoAPI_Cut added area"};
      current_area = result_area;
      if (steps) steps->push_back({t.Value(), result_area});
    }
    if (kept && edges) {
      // The images of the outer edges that are still edges of the result.
      TopTools_IndexedMapOfShape present;
      TopExp::MapShapes(result, TopAbs_EDGE, present);
      TopTools_ListOfShape next;
      for (TopTools_ListOfShape::Iterator it(current_edges); it.More();
           it.Next()) {
        const TopTools_ListOfShape& images =
            was_split ? split.Modified(it.Value()) : op.Modified(it.Value());
        if (images.IsEmpty()) {
          if (present.Contains(it.Value())) next.Append(it.Value());
        } else {
          for (TopTools_ListOfShape::Iterator im(images); im.More(); im.Next())
            if (present.Contains(im.Value())) next.Append(im.Value());
        }
      }
      current_edges = next;
    }
    current = result;
    current_gap = -1;
    // Nothing left to cut: the later tools would be skipped by their boxes,
    // but would count against the budget in the give-up estimate below.
    if (!TopExp_Explorer(current, TopAbs_FACE).More() && of_faces) {
      if (kept && edges) *kept = current_edges;
      return current;
    }
    const auto now = Clock::now();
    if (trace_level() >= 2)
      std::fprintf(
          stderr, "  cut by tool %d: area %g volume %g, %.0f ms\n",
          tools.Extent() - left_tools,
          of_faces ? current_area : face_area_of(current), volume_of(current),
          std::chrono::duration<double, std::milli>(now - cut_start).count());
    check_deadline();
    // The tools still to come, at this run's mean cut, against the time
    // left: a face that cannot finish stops now, not at its deadline, and
    // leaves the time to the next faces. (Tools whose boxes miss what is
    // left cost nothing: the factor allows for them.)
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
  if (kept && edges) *kept = current_edges;
  return current;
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

namespace {

using brep_detail::Clock;

}  // namespace

struct ExactAnalyzer::Impl {
  brep_detail::ExactContext ctx;
  Clock::time_point part_deadline;
  Impl(const PartData& part, const Vec3& d, const ExactParams& p)
      : ctx(brep_shape(part), normalized(d), part.size(), p, &part),
        part_deadline(
            brep_detail::deadline_after(Clock::now(), p.part_timeout_s)) {}
};

ExactAnalyzer::ExactAnalyzer(const PartData& part, const Vec3& direction,
                             const ExactParams& params)
    : impl_(std::make_unique<Impl>(part, direction, params)) {}

ExactAnalyzer::~ExactAnalyzer() = default;

bool ExactAnalyzer::part_budget_spent() const {
  return Clock::now() > impl_->part_deadline;
}

ExactFaceResult ExactAnalyzer::face(FaceId id,
                                    const std::vector<FaceId>* /*hint*/,
                                    int rays_type) {
  const auto start = Clock::now();
  brep_detail::ExactContext& ctx = impl_->ctx;
  const ExactParams& params = ctx.params();
  ctx.set_deadline(
      std::min(impl_->part_deadline,
               brep_detail::deadline_after(start, params.face_timeout_s)));
  ExactFaceResult out;
  out.id = id;
  ctx.counters() = {};
  ctx.set_face(id);
  ctx.set_rays_type(rays_type);
  auto finish = [&]() {
    out.ms =
        std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    // A per-face profile for tuning the exact path (stderr, off by default).
    if (brep_detail::trace_level() >= 1)
      std::fprintf(
          stderr,
          "exact face %d: orientation %d, %zu pieces, %d sweeps, %d booleans "
          "(%.0f ms), splits %.0f ms, prisms %.0f ms, %.0f ms%s%s\n",
          id, static_cast<int>(out.orientation), ctx.piece_count(id),
          ctx.counters().tools, ctx.counters().booleans,
          ctx.counters().boolean_ms, ctx.counters().split_ms,
          ctx.counters().prism_ms, out.ms,
          out.timed_out ? " timed out"
          : out.failed  ? " failed: "
                        : "",
          out.failed ? out.error.c_str() : "");
    return out;
  };
  if (id < 1 || id > ctx.face_count()) {
    out.failed = true;
    out.error = "no face " + std::to_string(id);
    return finish();
  }
  // Once the part's budget is spent, not even the silhouette split (up to
  // 0.6 s a face on occt/Bottom.brep, and no deadline inside) is started.
  if (part_budget_spent()) {
    out.timed_out = true;
    return finish();
  }
  try {
    if (params.naive) {
      const double ms_keep = 0;
      (void)ms_keep;
      ExactFaceResult naive = brep_detail::naive_face_access(ctx, id);
      out = naive;
      out.id = id;
      return finish();
    }
    const std::vector<brep_detail::SilhouettePiece>& pieces = ctx.pieces(id);
    std::set<Orientation> orientations;
    double area = 0, free_area = 0;
    int n_full = 0, n_none = 0, n_known = 0, type = 1;
    bool any_type2 = false, any_perp_none = false, type_unknown = false,
         type_failed = false;
    bool wire_free = false, any_partial_directed = false;
    // A piece narrower on average than a sliver is none (a split along a
    // silhouette that runs on the face's seam leaves a strip of no width:
    // Bottom.brep face 313).
    auto counts = [&](const brep_detail::SilhouettePiece& p) {
      if (p.area <= 0) return false;
      GProp_GProps lp;
      BRepGProp::LinearProperties(p.face, lp);
      return p.area >
             0.5 * params.sliver_width_relative * ctx.size() * lp.Mass();
    };
    std::vector<char> counted(pieces.size());
    for (size_t k = 0; k < pieces.size(); ++k) counted[k] = counts(pieces[k]);
    // Regions: one per orientation of the positive and negative pieces
    // (classified together), one per perpendicular piece.
    std::vector<std::vector<size_t>> groups;
    for (Orientation o : {Orientation::kPositive, Orientation::kNegative}) {
      std::vector<size_t> ks;
      for (size_t k = 0; k < pieces.size(); ++k)
        if (pieces[k].orientation == o && counted[k]) ks.push_back(k);
      if (!ks.empty()) groups.push_back(ks);
    }
    for (size_t k = 0; k < pieces.size(); ++k)
      if (pieces[k].orientation == Orientation::kPerpendicular && counted[k])
        groups.push_back({k});
    for (const std::vector<size_t>& ks : groups) {
      const brep_detail::SilhouettePiece& p = pieces[ks.front()];
      RegionAccess r;
      r.orientation = p.orientation;
      r.area = p.area;
      if (p.orientation == Orientation::kPerpendicular) {
        brep_detail::classify_perpendicular_piece(ctx, id, ks.front(), r);
      } else {
        const int t = brep_detail::classify_directed_pieces(ctx, id, ks, r);
        if (t == 2) any_type2 = true;
        if (t == -1) type_unknown = true;
        if (t == -2) type_failed = true;
        if (r.access == Access::kPartiallyAccessible) {
          any_partial_directed = true;
          if (r.boundary == Boundary::kPartialOuterBoundaryAccessible)
            wire_free = true;
        }
      }
      if (r.access == Access::kFullyInaccessible &&
          p.orientation == Orientation::kPerpendicular)
        any_perp_none = true;
      r.element = region_element(r, r.free_plus_fraction >= 1 - 1e-6,
                                 r.free_minus_fraction >= 1 - 1e-6);
      orientations.insert(r.orientation);
      ++n_known;
      n_full += r.access == Access::kFullyAccessible;
      n_none += r.access == Access::kFullyInaccessible;
      area += r.area;
      free_area += r.area * r.accessible_fraction;
      out.regions.push_back(r);
    }
    // Silhouette lines and slivers of zero area do not make a face dual.
    if (orientations.empty()) {
      out.orientation = Orientation::kUnknown;
      out.access = Access::kUnknown;
      out.element = Element::kUnknown;
      return finish();
    }
    out.orientation =
        orientations.size() == 1 ? *orientations.begin() : Orientation::kDual;
    out.access = n_full == n_known   ? Access::kFullyAccessible
                 : n_none == n_known ? Access::kFullyInaccessible
                                     : Access::kPartiallyAccessible;
    out.accessible_fraction = area > 0 ? free_area / area : 0;
    if (out.access == Access::kFullyInaccessible) {
      type = any_type2 ? 2 : type_unknown || type_failed ? 0 : 1;
      out.inaccessible_type = any_perp_none ? 0 : type;
      out.type_timed_out = type_unknown && !any_type2;
      out.type_failed = type_failed && !type_unknown && !any_type2;
      out.type_from_rays = type == 1 && ctx.type_from_rays();
    }
    if (out.access == Access::kPartiallyAccessible &&
        out.orientation != Orientation::kPerpendicular) {
      // Regions that are fully accessible have a free outer wire too.
      bool free = wire_free;
      for (const RegionAccess& r : out.regions)
        if (r.orientation != Orientation::kPerpendicular &&
            r.access == Access::kFullyAccessible)
          free = true;
      if (any_partial_directed || free)
        out.boundary = free ? Boundary::kPartialOuterBoundaryAccessible
                            : Boundary::kOuterBoundaryInaccessible;
    }
    std::set<Element> elements;
    for (const RegionAccess& r : out.regions) elements.insert(r.element);
    out.element = elements.count(Element::kSideCore) ? Element::kSideCore
                  : elements.size() == 1             ? *elements.begin()
                                                     : Element::kCoreCavity;
    if (out.regions.size() == 1) {
      // One region: the face itself, as the fast path reports it.
      out.regions.front().boundary = out.boundary;
    }
  } catch (const brep_detail::ExactTimeout& t) {
    out = ExactFaceResult{};
    out.id = id;
    out.timed_out = true;
    if (t.gave_up) out.error = "gave up: its cuts would run past its budget";
  } catch (const brep_detail::ExactFailure& e) {
    out = ExactFaceResult{};
    out.id = id;
    out.failed = true;
    out.error = e.what;
  } catch (const Standard_Failure& e) {
    out = ExactFaceResult{};
    out.id = id;
    out.failed = true;
    out.error = std::string("OCCT: ") + e.GetMessageString();
  }
  return finish();
}

ExactFaceResult exact_face_access(const PartData& part, FaceId id,
                                  const Vec3& direction,
                                  const ExactParams& params,
                                  const std::vector<FaceId>* hint) {
  ExactAnalyzer analyzer(part, direction, params);
  return analyzer.face(id, hint);
}

}  // namespace demold
