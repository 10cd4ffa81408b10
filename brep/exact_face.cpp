// The exact path's part-level cache (silhouette pieces, their sweeps and
// boxes) and ExactAnalyzer, which classifies one face from its pieces under
// the face and part time budgets. See include/demold/exact.hpp; the booleans
// are in exact_cut.cpp.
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
        // (they can empty a face that nothing lies under). The sweep of a
        // mended copy of the piece is valid. Mended on a copy: ShapeFix
        // changes tolerances in place, and the piece shares its edges with
        // the part, whose later cuts a fix in place can break.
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
  // Once the part's budget is spent, not even the silhouette split (which
  // has no deadline inside) is started.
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
    // silhouette that runs on the face's seam leaves a strip of no width).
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
