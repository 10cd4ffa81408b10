// Exact lines against a B-rep solid: what the part does to the line
// origin + t dir, t in (start, end), on its exact surfaces (IntCurvesFace).
// Used by exact_line_verdicts (hybrid's confirm_by_lines, exact_lines.cpp)
// and by the exact path's offset-body pieces (exact_perpendicular.cpp).
#pragma once

#include <IntCurveSurface_TransitionOnCurve.hxx>
#include <IntCurvesFace_Intersector.hxx>
#include <IntCurvesFace_ShapeIntersector.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>
#include <algorithm>
#include <gp_Lin.hxx>
#include <memory>
#include <vector>

#include "demold/geometry.hpp"
#include "demold/part.hpp"

namespace demold {

/// What the part does to one line.
enum class LineMeets {
  kNothing,   ///< meets no face: free
  kCrossing,  ///< crosses a face at a point inside it, not tangentially
  kTouch,     ///< only touches (tangent, on an edge), or OCCT gave no answer
};

/// Casts lines against one solid, loading OCCT's intersectors once (the
/// whole solid's on first need, 10-60 ms on the real parts; each face's
/// when it is a hint). Not thread-safe. `solid` must outlive the caster.
class LineCaster {
 public:
  LineCaster(const TopoDS_Shape& solid, double start, double end)
      : solid_(solid), start_(start), end_(end) {
    TopExp::MapShapes(solid, TopAbs_FACE, faces_);
    per_face_.resize(static_cast<size_t>(faces_.Extent()) + 1);
  }

  /// `hint`: a face id (0: none) tried first, since a crossing of any face
  /// settles the line. `skip`: a face id (0: none) the line ignores (a
  /// perpendicular face's own, which the exact path takes as ruled along d),
  /// and past which it is not followed: where the face curves or leans into
  /// the line, what lies behind it is the face's own shadow, which the exact
  /// path does not count. Throws Standard_Failure from OCCT.
  LineMeets cast(const Vec3& origin, const Vec3& dir, FaceId hint = 0,
                 FaceId skip = 0) {
    const gp_Lin line(gp_Pnt(origin.x, origin.y, origin.z),
                      gp_Dir(dir.x, dir.y, dir.z));
    const bool skips = skip >= 1 && skip <= faces_.Extent();
    if (skips) hint = 0;  // a crossing counts only before the face's own
    if (hint >= 1 && hint <= faces_.Extent()) {
      auto& x = per_face_[static_cast<size_t>(hint)];
      if (!x)
        x = std::make_unique<IntCurvesFace_Intersector>(
            TopoDS::Face(faces_(hint)), kTolerance);
      x->Perform(line, start_, end_);
      if (x->IsDone())
        for (int k = 1; k <= x->NbPnt(); ++k)
          if (crossing(x->State(k), x->Transition(k)))
            return LineMeets::kCrossing;
    }
    if (!whole_) {
      whole_ = std::make_unique<IntCurvesFace_ShapeIntersector>();
      whole_->Load(solid_, kTolerance);
    }
    whole_->Perform(line, start_, end_);
    if (!whole_->IsDone()) return LineMeets::kTouch;
    double own = end_;  // where the line first meets the skipped face
    if (skips)
      for (int k = 1; k <= whole_->NbPnt(); ++k)
        if (whole_->Face(k).IsSame(faces_(skip)))
          own = std::min(own, whole_->WParameter(k));
    bool touch = false;
    for (int k = 1; k <= whole_->NbPnt(); ++k) {
      if (skips && (whole_->WParameter(k) >= own ||
                    whole_->Face(k).IsSame(faces_(skip))))
        continue;
      if (crossing(whole_->State(k), whole_->Transition(k)))
        return LineMeets::kCrossing;
      touch = true;
    }
    return touch ? LineMeets::kTouch : LineMeets::kNothing;
  }

 private:
  static constexpr double kTolerance = 1e-7;
  static bool crossing(TopAbs_State state,
                       IntCurveSurface_TransitionOnCurve transition) {
    return state == TopAbs_IN && transition != IntCurveSurface_Tangent;
  }

  const TopoDS_Shape& solid_;
  double start_, end_;
  TopTools_IndexedMapOfShape faces_;
  std::vector<std::unique_ptr<IntCurvesFace_Intersector>> per_face_;
  std::unique_ptr<IntCurvesFace_ShapeIntersector> whole_;
};

}  // namespace demold
