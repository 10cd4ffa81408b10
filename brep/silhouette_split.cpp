// Dual faces split at their silhouettes along d (paper Fig. 3).
//  - Planes: one piece.
//  - Cylinders, cones, spheres, and tori whose axis is parallel to d: the
//    silhouette lies in one plane (the plane through the axis normal to d's
//    component across it; the plane through the apex holding both silhouette
//    generators; the plane through the centre normal to d; the equatorial
//    plane), so the face is split exactly by that plane.
//  - Every other surface: one split along the silhouette curves that
//    silhouette_contours finds in the face's UV box; then, as where those
//    fail, recursive bisection along iso-parametric lines of the pieces whose
//    normals still take both signs, down to kMaxDepth; a piece left
//    straddling is labelled by its majority and flagged.
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepLib.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom2dAPI_Interpolate.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Line.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TColgp_HArray1OfPnt2d.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <cmath>
#include <gp_Pln.hxx>

#include "exact_detail.hpp"
#include "stages.hpp"

namespace demold {
namespace brep_detail {
namespace {

constexpr int kMaxDepth = 9;
// n.d samples per side of a piece's UV box. A piece has no mesh nodes to
// add: a coarser grid labels a piece positive of which a part faces the
// other way.
constexpr int kGrid = 15;
constexpr int kFaceGrid = 11;      // on a whole face (with its mesh nodes)
constexpr int kContourCells = 32;  // grid of silhouette_contours, per side
constexpr size_t kFewPieces = 6;   // of a bisection, before the contours
// Cuts deep of that bisection before the contours: a piece still dual three
// cuts down is most often a curved silhouette being stair-stepped: giving
// up there for the contours leaves the area of each orientation the same
// and splits far fewer times (tests/brep/test_silhouette.cpp,
// BSplineBumpIsCutAlongItsSilhouetteCurve).
constexpr int kFewDepth = 3;

Orientation orientation_of(double lo, double hi, double sin_band) {
  if (lo > sin_band) return Orientation::kPositive;
  if (hi < -sin_band) return Orientation::kNegative;
  if (lo >= -sin_band && hi <= sin_band) return Orientation::kPerpendicular;
  // Mixed within tolerance of one side: a piece whose other sign never leaves
  // the perpendicular band is of the first kind.
  if (lo >= -sin_band) return Orientation::kPositive;
  if (hi <= sin_band) return Orientation::kNegative;
  return Orientation::kDual;
}

std::vector<TopoDS_Face> split_by(const TopoDS_Face& face,
                                  const TopoDS_Shape& tool, double fuzzy) {
  BRepAlgoAPI_Splitter splitter;
  TopTools_ListOfShape args, tools;
  args.Append(face);
  tools.Append(tool);
  splitter.SetArguments(args);
  splitter.SetTools(tools);
  splitter.SetRunParallel(false);
  splitter.SetNonDestructive(true);
  if (fuzzy > 0) splitter.SetFuzzyValue(fuzzy);
  splitter.Build();
  std::vector<TopoDS_Face> out;
  if (splitter.HasErrors()) return {face};
  for (TopExp_Explorer ex(splitter.Shape(), TopAbs_FACE); ex.More(); ex.Next())
    out.push_back(TopoDS::Face(ex.Current()));
  if (out.empty()) out.push_back(face);
  return out;
}

TopoDS_Face plane_face(const gp_Pnt& origin, const gp_Dir& normal,
                       double half) {
  return BRepBuilderAPI_MakeFace(gp_Pln(origin, normal), -half, half, -half,
                                 half);
}

// The plane holding the silhouette of an analytic surface, if it has one
// and the face may cross it. `none` is set when the surface has no
// silhouette at all along d.
std::optional<gp_Pln> silhouette_plane(const BRepAdaptor_Surface& s,
                                       const gp_Dir& d, bool& none) {
  none = false;
  constexpr double kEps = 1e-12;
  switch (s.GetType()) {
    case GeomAbs_Cylinder: {
      const gp_Ax1 axis = s.Cylinder().Axis();
      const gp_Vec a(axis.Direction());
      const gp_Vec dv(d);
      const gp_Vec perp = dv - a * (dv * a);
      if (perp.Magnitude() < kEps) return std::nullopt;  // all perpendicular
      return gp_Pln(axis.Location(), gp_Dir(perp));
    }
    case GeomAbs_Cone: {
      const gp_Cone cone = s.Cone();
      const gp_Vec a(cone.Axis().Direction());
      const gp_Vec dv(d);
      const gp_Vec perp = dv - a * (dv * a);
      const double alpha = cone.SemiAngle();
      if (perp.Magnitude() < kEps) {
        none = true;  // d along the axis: every normal on one side
        return std::nullopt;
      }
      const double c = std::tan(alpha) * (dv * a) / perp.Magnitude();
      if (std::abs(c) >= 1) {
        none = true;
        return std::nullopt;
      }
      const gp_Vec e1 = perp.Normalized();
      const gp_Vec n = e1 * std::cos(alpha) - a * (std::sin(alpha) * c);
      return gp_Pln(cone.Apex(), gp_Dir(n));
    }
    case GeomAbs_Sphere:
      return gp_Pln(s.Sphere().Location(), d);
    case GeomAbs_Torus: {
      const gp_Ax1 axis = s.Torus().Axis();
      if (axis.Direction().IsParallel(d, 1e-9))
        return gp_Pln(axis.Location(), axis.Direction());
      return std::nullopt;
    }
    default:
      return std::nullopt;
  }
}

// An edge along the iso-line u = value (iso_u) or v = value of `face`'s
// surface, across the face's UV box (with margin).
TopoDS_Edge iso_edge(const TopoDS_Face& face, bool iso_u, double value,
                     double lo, double hi) {
  TopLoc_Location loc;
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(face, loc);
  // A margin past the face's box, except across a periodic direction (where
  // the line would overlap itself).
  BRepAdaptor_Surface s(face);
  const bool periodic = iso_u ? s.IsVPeriodic() : s.IsUPeriodic();
  const double margin = periodic ? 0.0 : 1e-3 * (hi - lo);
  // Never past the surface's own domain (a B-spline does not extend).
  if (!periodic) {
    const double first = iso_u ? s.FirstVParameter() : s.FirstUParameter();
    const double last = iso_u ? s.LastVParameter() : s.LastUParameter();
    lo = std::max(lo - margin, first) + margin;
    hi = std::min(hi + margin, last) - margin;
  }
  Handle(Geom2d_Line) line =
      iso_u ? new Geom2d_Line(gp_Pnt2d(value, 0), gp_Dir2d(0, 1))
            : new Geom2d_Line(gp_Pnt2d(0, value), gp_Dir2d(1, 0));
  TopoDS_Edge e =
      BRepBuilderAPI_MakeEdge(line, surface, lo - margin, hi + margin);
  BRepLib::BuildCurves3d(e);
  return TopoDS::Edge(e.Located(loc));
}

// Appends the pieces of `face`, each with its area by `area_of`. With a
// `limit` (> 0), gives up (returns false) once `out` would hold more than
// `limit` pieces, a piece is still dual kFewDepth cuts down, or a piece
// still straddles at the depth limit.
bool bisect(const TopoDS_Face& face, const gp_Dir& d, double sin_band,
            double fuzzy, int depth, std::vector<SilhouettePiece>& out,
            size_t limit = 0,
            double (*area_of)(const TopoDS_Shape&) = face_area_of) {
  double lo = 0, hi = 0;
  const bool sampled = normal_dot_range(face, d, kGrid, lo, hi);
  // The area is measured on the pieces kept only: a B-spline face's area
  // costs as much as its split, and pieces split again would pay it twice.
  SilhouettePiece piece;
  piece.face = face;
  auto keep = [&](Orientation o, bool straddles) {
    piece.orientation = o;
    piece.straddles = straddles;
    piece.area = area_of(face);
    out.push_back(piece);
    return limit == 0 || (out.size() <= limit && !straddles);
  };
  if (!sampled) return keep(Orientation::kPerpendicular, false);  // a sliver
  const Orientation o = orientation_of(lo, hi, sin_band);
  if (o != Orientation::kDual) return keep(o, false);
  if (limit > 0 && (out.size() + 2 > limit || depth >= kFewDepth)) return false;
  if (depth < kMaxDepth) {
    double u0, u1, v0, v1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    // Cut where n.d changes sign along the middle line of one parameter
    // (the silhouette itself when it is an iso-line), else across the
    // longer side in 3D at its middle.
    BRepAdaptor_Surface s(face);
    double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
    const double du = s.Value(u0, vm).Distance(s.Value(u1, vm));
    const double dv = s.Value(um, v0).Distance(s.Value(um, v1));
    bool iso_u = du >= dv;
    const OutwardSurface outward(face);
    auto dot_at = [&](double u, double v) {
      Vec3 p, n;
      if (!outward.evaluate(u, v, p, n)) return 0.0;
      return n.x * d.X() + n.y * d.Y() + n.z * d.Z();
    };
    // Zero of n.d on [a, b] along one parameter, the other fixed: of the
    // sign changes the scan sees, the one nearest the middle, and none near
    // the ends (slivers would use up the depth). Taking the first change
    // only, a torus fillet whose silhouette starts just past u = 0 never
    // gets its cut at the second one, mid-face
    // (TorusFilletAcrossItsAxisInFewPieces, tests/brep/test_silhouette.cpp).
    auto crossing = [&](bool along_u, double a, double b, double fixed,
                        double& at) {
      constexpr int kScan = 16;
      const double mid = 0.5 * (a + b);
      bool found = false;
      double prev = along_u ? dot_at(a, fixed) : dot_at(fixed, a);
      for (int i = 1; i <= kScan; ++i) {
        const double x = a + (b - a) * i / kScan;
        const double cur = along_u ? dot_at(x, fixed) : dot_at(fixed, x);
        if ((prev < 0) != (cur < 0)) {
          double lo_x = a + (b - a) * (i - 1) / kScan, hi_x = x;
          for (int it = 0; it < 40; ++it) {
            const double m = 0.5 * (lo_x + hi_x);
            const double dm = along_u ? dot_at(m, fixed) : dot_at(fixed, m);
            if ((dm < 0) == (prev < 0))
              lo_x = m;
            else
              hi_x = m;
          }
          const double z = 0.5 * (lo_x + hi_x);
          if (z > a + 0.2 * (b - a) && z < b - 0.2 * (b - a) &&
              (!found || std::abs(z - mid) < std::abs(at - mid))) {
            at = z;
            found = true;
          }
        }
        prev = cur;
      }
      return found;
    };
    // Cuts to try in turn: at a crossing, then the middles.
    std::vector<std::pair<bool, double>> cuts;
    double at = 0;
    if (crossing(true, u0, u1, vm, at)) cuts.push_back({true, at});
    if (crossing(false, v0, v1, um, at)) cuts.push_back({false, at});
    cuts.push_back({iso_u, iso_u ? um : vm});
    cuts.push_back({!iso_u, iso_u ? vm : um});
    for (const auto& [cut_u, value] : cuts) {
      const TopoDS_Edge cut = cut_u ? iso_edge(face, true, value, v0, v1)
                                    : iso_edge(face, false, value, u0, u1);
      const std::vector<TopoDS_Face> halves = split_by(face, cut, fuzzy);
      if (halves.size() > 1) {
        for (const TopoDS_Face& h : halves)
          if (!bisect(h, d, sin_band, fuzzy, depth + 1, out, limit, area_of))
            return false;
        return true;
      }
    }
  }
  return keep((lo + hi) >= 0 ? Orientation::kPositive : Orientation::kNegative,
              true);
}

// An edge on `face`'s surface along a silhouette curve: a cubic through its
// points (periodic for a loop), the ends of an open one carried half a grid
// cell on, past the face's UV box where the surface goes on, so that the
// split meets the face's boundary across it. Null where OCCT fails.
TopoDS_Edge contour_edge(const TopoDS_Face& face, const UvPolyline& line,
                         double u0, double u1, double v0, double v1) {
  const BRepAdaptor_Surface s(face);
  const double du = (u1 - u0) / kContourCells, dv = (v1 - v0) / kContourCells;
  const double tiny = 1e-9 * (std::abs(u1 - u0) + std::abs(v1 - v0));
  auto clamp = [&](gp_Pnt2d p) {
    if (!s.IsUPeriodic())
      p.SetX(
          std::min(std::max(p.X(), s.FirstUParameter()), s.LastUParameter()));
    if (!s.IsVPeriodic())
      p.SetY(
          std::min(std::max(p.Y(), s.FirstVParameter()), s.LastVParameter()));
    return p;
  };
  std::vector<gp_Pnt2d> pts;
  auto add = [&](const gp_Pnt2d& p) {
    if (pts.empty() || pts.back().Distance(p) > tiny) pts.push_back(p);
  };
  auto beyond = [&](const gp_Pnt2d& end, const gp_Pnt2d& inner) {
    // On along the last segment, by half a cell in UV.
    const double x = end.X() - inner.X(), y = end.Y() - inner.Y();
    const double len = std::hypot(x / du, y / dv);
    if (len <= 0) return end;
    return clamp(gp_Pnt2d(end.X() + 0.5 * x / len, end.Y() + 0.5 * y / len));
  };
  const std::vector<gp_Pnt2d>& p = line.points;
  if (!line.closed) add(beyond(p.front(), p[1]));
  for (const gp_Pnt2d& q : p) add(q);
  if (!line.closed) add(beyond(p.back(), p[p.size() - 2]));
  if (line.closed && pts.size() > 1 && pts.front().Distance(pts.back()) <= tiny)
    pts.pop_back();
  if (pts.size() < (line.closed ? 3u : 2u)) return {};
  Handle(TColgp_HArray1OfPnt2d) arr =
      new TColgp_HArray1OfPnt2d(1, static_cast<int>(pts.size()));
  for (size_t k = 0; k < pts.size(); ++k)
    arr->SetValue(static_cast<int>(k) + 1, pts[k]);
  Geom2dAPI_Interpolate interpolate(arr, line.closed, tiny);
  interpolate.Perform();
  if (!interpolate.IsDone()) return {};
  const Handle(Geom2d_BSplineCurve) curve = interpolate.Curve();
  TopLoc_Location loc;
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(face, loc);
  BRepBuilderAPI_MakeEdge make(curve, surface, curve->FirstParameter(),
                               curve->LastParameter());
  if (!make.IsDone()) return {};
  TopoDS_Edge e = make.Edge();
  BRepLib::BuildCurves3d(e);
  return TopoDS::Edge(e.Located(loc));
}

// Splits `face` along its silhouette curves in one split, then each part as
// bisect does (a part still straddling is bisected). False, with nothing
// added to `out`, where no curve split the face.
bool split_at_contours(const TopoDS_Face& face, const gp_Dir& d,
                       double sin_band, double fuzzy,
                       std::vector<SilhouettePiece>& out) {
  std::vector<SilhouettePiece> pieces;
  try {
    double u0, u1, v0, v1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    BRep_Builder builder;
    TopoDS_Compound tools;
    builder.MakeCompound(tools);
    int edges = 0;
    for (const UvPolyline& line : silhouette_contours(face, d, kContourCells)) {
      // Sign flips within the band (along an edge on a vertical wall) are
      // no silhouette to cut at.
      if (line.swing <= sin_band) continue;
      const TopoDS_Edge e = contour_edge(face, line, u0, u1, v0, v1);
      if (e.IsNull()) continue;
      builder.Add(tools, e);
      ++edges;
    }
    if (edges == 0) return false;
    const std::vector<TopoDS_Face> parts = split_by(face, tools, fuzzy);
    if (parts.size() < 2) return false;
    // Areas by the adaptive integration: OCCT's default one is off by up to
    // 0.3 % on faces bounded by these curves (a torus across its axis:
    // 1184.63 mm2 in all for 1184.35); sweeps are bounded by their pieces'
    // areas to 0.1 %.
    for (const TopoDS_Face& part : parts)
      bisect(part, d, sin_band, fuzzy, 0, pieces, 0, face_area_precise);
    // The pieces must cover the face: a split can lose one (a B-spline face
    // much of which lies within the band). Both areas by the adaptive
    // integration: the default one is off by up to 0.15 % on B-spline
    // faces.
    double covered = 0;
    for (const SilhouettePiece& p : pieces) covered += p.area;
    const double area = face_area_precise(face);
    if (std::abs(covered - area) > 1e-4 * area) return false;
  } catch (const Standard_Failure&) {
    return false;
  }
  out.insert(out.end(), pieces.begin(), pieces.end());
  return true;
}

}  // namespace

void for_each_inner_grid_point(
    const TopoDS_Face& face, int grid,
    const std::function<void(double, double, const Vec3&, const Vec3&,
                             const OutwardSurface&)>& visit) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  const OutwardSurface surface(face);
  BRepTopAdaptor_FClass2d classifier(face, 1e-9);
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      const double u = u0 + (u1 - u0) * (i + 0.5) / grid;
      const double v = v0 + (v1 - v0) * (j + 0.5) / grid;
      if (classifier.Perform(gp_Pnt2d(u, v)) != TopAbs_IN) continue;
      Vec3 p, n;
      if (surface.evaluate(u, v, p, n)) visit(u, v, p, n, surface);
    }
}

bool normal_dot_range(const TopoDS_Face& face, const gp_Dir& d, int grid,
                      double& lo, double& hi) {
  lo = 1e300;
  hi = -1e300;
  bool any = false;
  for_each_inner_grid_point(
      face, grid,
      [&](double, double, const Vec3&, const Vec3& n, const OutwardSurface&) {
        const double c = n.x * d.X() + n.y * d.Y() + n.z * d.Z();
        lo = std::min(lo, c);
        hi = std::max(hi, c);
        any = true;
      });
  // And the nodes of the face's mesh, on its edges too: a strip past the
  // silhouette narrower than the grid's spacing holds some (a hole's face
  // that reaches a little below its axis, taken for negative, has its strip
  // facing +d swept down through the part's material, and comes out free
  // where every OCCT line from it is blocked: tests/brep/
  // test_silhouette.cpp, StripsPastTheSilhouetteNarrowerThanTheGrid).
  TopLoc_Location loc;
  const Handle(Poly_Triangulation) mesh = BRep_Tool::Triangulation(face, loc);
  if (!mesh.IsNull() && mesh->HasUVNodes()) {
    const OutwardSurface surface(face);
    for (int i = 1; i <= mesh->NbNodes(); ++i) {
      const gp_Pnt2d uv = mesh->UVNode(i);
      Vec3 p, n;
      if (!surface.evaluate(uv.X(), uv.Y(), p, n)) continue;
      const double c = n.x * d.X() + n.y * d.Y() + n.z * d.Z();
      lo = std::min(lo, c);
      hi = std::max(hi, c);
      any = true;
    }
  }
  return any;
}

std::vector<SilhouettePiece> silhouette_split(const TopoDS_Face& face,
                                              const gp_Dir& d, double sin_band,
                                              double fuzzy) {
  std::vector<SilhouettePiece> out;
  const BRepAdaptor_Surface s(face);
  if (s.GetType() == GeomAbs_Plane) {
    SilhouettePiece p;
    p.face = face;
    p.area = face_area_of(face);
    // A plane's normal is the same everywhere, inside the face or not: no
    // point need be found in it (a grid can miss every point of a thin ring:
    // tests/brep/test_silhouette.cpp, ThinPlanarRingKeepsItsSide).
    double u0, u1, v0, v1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    Vec3 at, n;
    const double c =
        OutwardSurface(face).evaluate(0.5 * (u0 + u1), 0.5 * (v0 + v1), at, n)
            ? n.x * d.X() + n.y * d.Y() + n.z * d.Z()
            : 0.0;
    p.orientation = orientation_of(c, c, sin_band);
    out.push_back(p);
    return out;
  }
  double lo, hi;
  if (normal_dot_range(face, d, kFaceGrid, lo, hi)) {
    const Orientation o = orientation_of(lo, hi, sin_band);
    bool none = false;
    const std::optional<gp_Pln> plane = silhouette_plane(s, d, none);
    if (o != Orientation::kDual || none) {
      SilhouettePiece p;
      p.face = face;
      p.area = face_area_of(face);
      p.orientation = o == Orientation::kDual
                          ? ((lo + hi) >= 0 ? Orientation::kPositive
                                            : Orientation::kNegative)
                          : o;
      out.push_back(p);
      return out;
    }
    if (plane) {
      Bnd_Box box;
      double u0, u1, v0, v1;
      BRepTools::UVBounds(face, u0, u1, v0, v1);
      // Large enough to cross the whole face.
      const double half =
          10.0 * (s.Value(u0, v0).Distance(s.Value(u1, v1)) +
                  s.Value(u0, v0).Distance(plane->Location()) + 1.0);
      const std::vector<TopoDS_Face> parts = split_by(
          face, plane_face(plane->Location(), plane->Axis().Direction(), half),
          fuzzy);
      for (const TopoDS_Face& f : parts) {
        SilhouettePiece p;
        p.face = f;
        p.area = face_area_of(f);
        double a, b;
        if (!normal_dot_range(f, d, kGrid, a, b)) {
          p.orientation = Orientation::kPerpendicular;
        } else {
          p.orientation = orientation_of(a, b, sin_band);
          if (p.orientation == Orientation::kDual) {
            // The exact split did not separate (a degenerate case):
            // continue numerically on this piece.
            bisect(f, d, sin_band, fuzzy, 0, out);
            continue;
          }
        }
        out.push_back(p);
      }
      return out;
    }
  }
  // A few iso-line cuts first: where the silhouette runs along or near
  // iso-lines (a torus seen across its axis), they split it exactly and
  // cheaply. Beyond a few pieces the bisection only stair-steps along a
  // curved silhouette (tens of pieces for a B-spline fillet), and labels
  // each step by its majority: the
  // silhouette's own curve is cut instead.
  std::vector<SilhouettePiece> few;
  if (bisect(face, d, sin_band, fuzzy, 0, few, kFewPieces)) return few;
  if (!split_at_contours(face, d, sin_band, fuzzy, out))
    bisect(face, d, sin_band, fuzzy, 0, out);
  return out;
}

}  // namespace brep_detail
}  // namespace demold
