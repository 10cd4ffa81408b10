// Exact lines from doubtful samples (include/demold/exact.hpp, ExactLines).
// A ray's verdict is only as good as the facets it meets: within a few
// deflections of its start, along a facet it grazes, or from inside a
// neighbour's chordal band, the tessellation decides it. The same line cast
// against the exact surfaces does not depend on the mesh, and costs a
// fraction of a millisecond where a face's sweeps and booleans cost tens to
// thousands.
#include <BRepClass_FaceClassifier.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Surface.hxx>
#include <IntCurveSurface_TransitionOnCurve.hxx>
#include <IntCurvesFace_Intersector.hxx>
#include <IntCurvesFace_ShapeIntersector.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <gp_Lin.hxx>
#include <memory>
#include <stdexcept>
#include <vector>

#include "brep/prepare.hpp"
#include "demold/exact.hpp"

namespace demold {

struct ExactLines::Impl {
  Impl(const PartData& part, const LineParams& params)
      : solid(brep_shape(part)),
        start(params.start_relative * part.size()),
        end(10 * part.size()),
        perpendicular_offset(params.perpendicular_offset_relative *
                             part.size()),
        max_projection(params.max_projection_relative * part.size()) {
    TopExp::MapShapes(solid, TopAbs_FACE, faces);
    per_face.resize(static_cast<size_t>(faces.Extent()) + 1);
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
    if (!skips && hint >= 1 && hint <= faces.Extent()) {
      auto& x = per_face[static_cast<size_t>(hint)];
      if (!x)
        x = std::make_unique<IntCurvesFace_Intersector>(
            TopoDS::Face(faces(hint)), kTolerance);
      x->Perform(line, start, end);
      if (x->IsDone())
        for (int k = 1; k <= x->NbPnt(); ++k)
          if (crossing(x->State(k), x->Transition(k)))
            return LineVerdict::kBlocked;
    }
    if (!whole) {
      whole = std::make_unique<IntCurvesFace_ShapeIntersector>();
      whole->Load(solid, kTolerance);
    }
    whole->Perform(line, start, end);
    if (!whole->IsDone()) return LineVerdict::kUnsure;
    double own = end;  // where the line first meets the skipped face
    if (skips)
      for (int k = 1; k <= whole->NbPnt(); ++k)
        if (whole->Face(k).IsSame(faces(skip)))
          own = std::min(own, whole->WParameter(k));
    bool touch = false;
    for (int k = 1; k <= whole->NbPnt(); ++k) {
      if (skips &&
          (whole->WParameter(k) >= own || whole->Face(k).IsSame(faces(skip))))
        continue;
      if (crossing(whole->State(k), whole->Transition(k)))
        return LineVerdict::kBlocked;
      touch = true;  // tangent, or on an edge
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
    GeomLProp_SLProps props(surface, u, v, 1, kTolerance);
    if (!props.IsNormalDefined()) return false;
    gp_Dir n = props.Normal();
    if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
    const gp_Pnt q = nearest.NearestPoint();
    on = {q.X(), q.Y(), q.Z()};
    normal = {n.X(), n.Y(), n.Z()};
    return true;
  }

  static constexpr double kTolerance = 1e-7;
  const TopoDS_Shape& solid;
  double start, end, perpendicular_offset, max_projection;
  TopTools_IndexedMapOfShape faces;
  // OCCT's intersectors, loaded on first need: the whole solid's (10-60 ms
  // on the real parts) and each hint face's.
  std::vector<std::unique_ptr<IntCurvesFace_Intersector>> per_face;
  std::unique_ptr<IntCurvesFace_ShapeIntersector> whole;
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
    // face and faces the line's way (sparkfun/Tactal_Switch_THRU along
    // +x: of 16 faces whose lines did not all agree, 14 failed only
    // there).
    if (!s.exact_point && (!impl_->project(s.face, s.point, point, normal) ||
                           (!s.both_ways && dot(normal, s.direction) <= 0)))
      return LineVerdict::kUnsure;
    const Vec3 origin =
        s.both_ways ? point + normal * impl_->perpendicular_offset : point;
    // As the exact path's offset body, a perpendicular face's lines ignore
    // the face itself.
    const FaceId skip = s.both_ways ? s.face : 0;
    const LineVerdict a = impl_->cast(origin, s.direction, s.hit[0], skip);
    if (!s.both_ways || a == LineVerdict::kFree) return a;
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
