// Exact lines from doubtful samples (include/demold/exact.hpp, ExactLines).
// A ray's verdict is only as good as the facets it meets: within a few
// deflections of its start, along a facet it grazes, or from inside a
// neighbour's chordal band, the tessellation decides it. The same line cast
// against the exact surfaces does not depend on the mesh, and costs a
// fraction of a millisecond where a face's sweeps and booleans cost tens to
// thousands.
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_Surface.hxx>
#include <IntCurveSurface_TransitionOnCurve.hxx>
#include <IntCurvesFace_Intersector.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <cmath>
#include <gp_Lin.hxx>
#include <gp_Pln.hxx>
#include <memory>
#include <stdexcept>
#include <vector>

#include "brep/prepare.hpp"
#include "brep/stages.hpp"
#include "demold/exact.hpp"
#include "demold/local_depth.hpp"

namespace demold {

struct ExactLines::Impl {
  Impl(const PartData& part, const LineParams& params)
      : part(part),
        solid(brep_shape(part)),
        start(params.start_relative * part.size()),
        end(10 * part.size()),
        perpendicular_offset(params.perpendicular_offset_relative *
                             part.size()),
        max_projection(params.max_projection_relative * part.size()) {
    TopExp::MapShapes(solid, TopAbs_FACE, faces);
    const size_t n = static_cast<size_t>(faces.Extent()) + 1;
    per_face.resize(n);
    reach.resize(n);
    offsets.assign(n, -1.0);
    for (int i = 1; i <= faces.Extent(); ++i) {
      const TopoDS_Face& face = TopoDS::Face(faces(i));
      // The boxes of the exact geometry and of the triangulation, and a
      // deflection more: neither alone encloses every face (a line can meet
      // a torus a few nm outside its geometric box, and a triangulation
      // lies inside a curved surface by the deflection).
      Reach& r = reach[static_cast<size_t>(i)];
      r.slack = 10 * (kTolerance + BRep_Tool::Tolerance(face));
      BRepBndLib::Add(face, r.box, false);
      BRepBndLib::Add(face, r.box, true);
      r.box.Enlarge(part.deflection_or_default() + r.slack);
      const BRepAdaptor_Surface surface(face, false);
      if (surface.GetType() == GeomAbs_Plane) {
        r.is_plane = true;
        r.plane = surface.Plane();
      }
    }
  }

  // The faces a line cannot meet within (start, until), whatever their
  // outline: outside their box, or planes it runs parallel to (off them)
  // or crosses outside the range. Most planes of a part lie along d or
  // behind the line's start, and OCCT's classification of the crossing
  // point in a plane's wires (dear on a long outline) is most of a free
  // line's cost.
  bool cannot_meet(int i, const gp_Lin& line, double until) const {
    const Reach& p = reach[static_cast<size_t>(i)];
    if (p.box.IsOut(line)) return true;
    if (!p.is_plane) return false;
    const gp_Dir& n = p.plane.Axis().Direction();
    const double along = line.Direction().Dot(n);
    const double off = gp_Vec(p.plane.Location(), line.Location()).Dot(n);
    if (std::abs(along) < 1e-12) return std::abs(off) > p.slack;
    const double t = -off / along;
    const double beyond = p.slack / std::abs(along);
    return t < start - beyond || t > until + beyond;
  }

  IntCurvesFace_Intersector& face_at(int i) {
    auto& x = per_face[static_cast<size_t>(i)];
    if (!x)
      x = std::make_unique<IntCurvesFace_Intersector>(TopoDS::Face(faces(i)),
                                                      kTolerance);
    return *x;
  }

  static bool crossing(TopAbs_State state,
                       IntCurveSurface_TransitionOnCurve transition) {
    return state == TopAbs_IN && transition != IntCurveSurface_Tangent;
  }

  // The line origin + t dir, t in (start, end). `hint` (0: none) is tried
  // first, since a crossing of any face settles the line. `skip` (0: none)
  // is ignored, and the line is not followed past it: where a
  // perpendicular face curves or leans into its own line, what lies behind
  // it is its own shadow, which the exact path (taking it as ruled along d)
  // does not count.
  LineVerdict cast(const Vec3& origin, const Vec3& dir, FaceId hint,
                   FaceId skip) {
    const gp_Lin line(gp_Pnt(origin.x, origin.y, origin.z),
                      gp_Dir(dir.x, dir.y, dir.z));
    const bool skips = skip >= 1 && skip <= faces.Extent();
    bool touch = false;  // tangent, or on an edge
    int tried = 0;       // the hint, when its points are known
    if (!skips && hint >= 1 && hint <= faces.Extent()) {
      IntCurvesFace_Intersector& x = face_at(hint);
      x.Perform(line, start, end);
      if (x.IsDone()) {
        for (int k = 1; k <= x.NbPnt(); ++k) {
          if (crossing(x.State(k), x.Transition(k)))
            return LineVerdict::kBlocked;
          touch = true;
        }
        tried = hint;
      }
    }
    // Where the line first meets the skipped face: it is not followed
    // farther.
    double own = end;
    if (skips && !cannot_meet(skip, line, end)) {
      IntCurvesFace_Intersector& x = face_at(skip);
      x.Perform(line, start, end);
      if (!x.IsDone()) return LineVerdict::kUnsure;
      for (int k = 1; k <= x.NbPnt(); ++k) own = std::min(own, x.WParameter(k));
    }
    for (int i = 1; i <= faces.Extent(); ++i) {
      if (i == skip || i == tried || cannot_meet(i, line, own)) continue;
      IntCurvesFace_Intersector& x = face_at(i);
      x.Perform(line, start, own);
      if (!x.IsDone()) return LineVerdict::kUnsure;
      for (int k = 1; k <= x.NbPnt(); ++k) {
        if (skips && x.WParameter(k) >= own) continue;
        if (crossing(x.State(k), x.Transition(k))) return LineVerdict::kBlocked;
        touch = true;
      }
    }
    return touch ? LineVerdict::kUnsure : LineVerdict::kFree;
  }

  // The point of face `id`'s exact surface nearest `p`, if it lies inside
  // the face within max_projection of p, and its outward normal there.
  bool project(FaceId id, const Vec3& p, Vec3& on, Vec3& normal) const {
    if (id < 1 || id > faces.Extent()) return false;
    const TopoDS_Face& face = TopoDS::Face(faces(id));
    const Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
    if (surface.IsNull()) return false;
    double u0, u1, v0, v1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    GeomAPI_ProjectPointOnSurf nearest(gp_Pnt(p.x, p.y, p.z), surface, u0, u1,
                                       v0, v1);
    if (!nearest.IsDone() || nearest.NbPoints() == 0 ||
        nearest.LowerDistance() > max_projection)
      return false;
    double u, v;
    nearest.LowerDistanceParameters(u, v);
    BRepClass_FaceClassifier inside(face, gp_Pnt2d(u, v),
                                    BRep_Tool::Tolerance(face));
    if (inside.State() != TopAbs_IN) return false;
    // Outward, also on a mirrored instance.
    return brep_detail::OutwardSurface(face).evaluate(u, v, on, normal);
  }

  // Where a face can meet a line: its box, and for a plane its equation,
  // both `slack` (ten tolerances) wider.
  struct Reach {
    Bnd_Box box;
    double slack = 0;
    bool is_plane = false;
    gp_Pln plane;
  };

  /// The start of a perpendicular face's lines off it: as the exact path's
  /// mid-surface (perpendicular_thickness), perpendicular_offset but no
  /// farther out than kDepthShare x the face's local depth, nor nearer than
  /// twice its edges' tolerance. Computed on first need.
  double offset_of(FaceId id) {
    if (static_cast<size_t>(id) >= offsets.size()) return perpendicular_offset;
    double& o = offsets[static_cast<size_t>(id)];
    if (o < 0) {
      double band = 0;
      for (TopExp_Explorer ex(faces(id), TopAbs_EDGE); ex.More(); ex.Next())
        band = std::max(band, BRep_Tool::Tolerance(TopoDS::Edge(ex.Current())));
      o = std::min(perpendicular_offset,
                   std::max(offset_within_depth(perpendicular_offset,
                                                local_depth(part, id)),
                            2 * band));
    }
    return o;
  }

  static constexpr double kTolerance = 1e-7;
  const PartData& part;
  const TopoDS_Shape& solid;
  double start, end, perpendicular_offset, max_projection;
  TopTools_IndexedMapOfShape faces;
  // Each face's OCCT intersector, loaded on first need. One per face, not
  // IntCurvesFace_ShapeIntersector on the whole solid: the same verdicts
  // (tests/hybrid/test_exact_lines.cpp,
  // VerdictsAreThoseOfTheWholeSolidsIntersector) in a fraction of the time,
  // as planes the line cannot meet are left out before OCCT classifies a
  // point in their wires.
  std::vector<std::unique_ptr<IntCurvesFace_Intersector>> per_face;
  std::vector<Reach> reach;     // per face id
  std::vector<double> offsets;  // per face id, -1 until offset_of
};

ExactLines::ExactLines(const PartData& part, const LineParams& params) {
  if (!part.solid)
    throw std::invalid_argument("exact lines need the part's B-rep solid");
  impl_ = std::make_unique<Impl>(part, params);
}

ExactLines::~ExactLines() = default;

LineVerdict ExactLines::verdict(const DoubtfulSample& s) {
  Vec3 point = s.point, normal = s.normal;
  try {
    // A mesh point (the centroid standing in for a region no sample
    // reached) lies off a curved surface by up to the deflection: its line
    // starts from its foot on the exact surface, if that is inside the
    // face and faces the line's way (tests/hybrid/test_exact_lines.cpp,
    // AMeshPointOffACurvedFaceStartsOnItsFoot). A shadow probe whose foot
    // falls outside the face tries its fallback, by its polygon's centroid.
    if (!s.exact_point && !impl_->project(s.face, s.point, point, normal) &&
        !(s.has_fallback && impl_->project(s.face, s.fallback, point, normal)))
      return LineVerdict::kUnsure;
    bool both_ways = s.both_ways;
    Vec3 direction = s.direction;
    FaceId hint = s.hit[0];
    if (both_ways && s.by_normal) {
      // Along the side the exact normal faces, as on a directed piece.
      const double nd = dot(normal, s.direction);
      if (nd != 0) {
        both_ways = false;
        if (nd < 0) {
          direction = s.direction * -1.0;
          hint = s.hit[1];
        }
      }
    }
    // A mesh point whose foot lies on the piece the exact path sweeps the
    // other way is decided that way (DoubtfulSample::by_normal).
    if (!s.exact_point && !both_ways && s.by_normal &&
        dot(normal, direction) < 0) {
      direction = direction * -1.0;
      hint = s.hit[1];
    }
    if (!s.exact_point && !both_ways && dot(normal, direction) <= 0)
      return LineVerdict::kUnsure;
    const Vec3 origin =
        both_ways ? point + normal * impl_->offset_of(s.face) : point;
    // As the exact path's offset body, a perpendicular face's lines ignore
    // the face itself.
    const FaceId skip = both_ways ? s.face : 0;
    const LineVerdict a = impl_->cast(origin, direction, hint, skip);
    if (!both_ways || a == LineVerdict::kFree) return a;
    const LineVerdict b =
        impl_->cast(origin, s.direction * -1.0, s.hit[1], skip);
    if (b == LineVerdict::kFree) return b;
    return a == LineVerdict::kBlocked && b == LineVerdict::kBlocked
               ? LineVerdict::kBlocked
               : LineVerdict::kUnsure;
  } catch (const Standard_Failure&) {
    return LineVerdict::kUnsure;
  }
}

}  // namespace demold
