// Dual faces split at their silhouettes along d (paper Fig. 3).
//  - Planes: one piece.
//  - Cylinders, cones, spheres, and tori whose axis is parallel to d: the
//    silhouette lies in one plane (the plane through the axis normal to d's
//    component across it; the plane through the apex holding both silhouette
//    generators; the plane through the centre normal to d; the equatorial
//    plane), so the face is split exactly by that plane.
//  - Every other surface: recursive bisection along iso-parametric lines of
//    the pieces whose normals still take both signs, down to kMaxDepth; a
//    piece left straddling is labelled by its majority and flagged.
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepLib.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Line.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <cmath>
#include <gp_Pln.hxx>

#include "exact_detail.hpp"
#include "stages.hpp"

namespace demold {
namespace brep_detail {
namespace {

constexpr int kMaxDepth = 9;
constexpr int kGrid = 7;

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

void bisect(const TopoDS_Face& face, const gp_Dir& d, double sin_band,
            double fuzzy, int depth, std::vector<SilhouettePiece>& out) {
  double lo = 0, hi = 0;
  const bool sampled = normal_dot_range(face, d, kGrid, lo, hi);
  SilhouettePiece piece;
  piece.face = face;
  piece.area = face_area_of(face);
  if (!sampled) {
    piece.orientation = Orientation::kPerpendicular;  // a sliver
    out.push_back(piece);
    return;
  }
  Orientation o = orientation_of(lo, hi, sin_band);
  if (o != Orientation::kDual) {
    piece.orientation = o;
    out.push_back(piece);
    return;
  }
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
    // only, a torus fillet of occt/Bottom.brep whose silhouette starts just
    // past u = 0 never got its cut at the second one, mid-face.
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
          bisect(h, d, sin_band, fuzzy, depth + 1, out);
        return;
      }
    }
  }
  piece.straddles = true;
  piece.orientation =
      (lo + hi) >= 0 ? Orientation::kPositive : Orientation::kNegative;
  out.push_back(piece);
}

}  // namespace

bool normal_dot_range(const TopoDS_Face& face, const gp_Dir& d, int grid,
                      double& lo, double& hi) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  const OutwardSurface surface(face);
  BRepTopAdaptor_FClass2d classifier(face, 1e-9);
  lo = 1e300;
  hi = -1e300;
  bool any = false;
  for (int i = 0; i < grid; ++i) {
    for (int j = 0; j < grid; ++j) {
      const double u = u0 + (u1 - u0) * (i + 0.5) / grid;
      const double v = v0 + (v1 - v0) * (j + 0.5) / grid;
      if (classifier.Perform(gp_Pnt2d(u, v)) != TopAbs_IN) continue;
      Vec3 p, n;
      if (!surface.evaluate(u, v, p, n)) continue;
      const double c = n.x * d.X() + n.y * d.Y() + n.z * d.Z();
      lo = std::min(lo, c);
      hi = std::max(hi, c);
      any = true;
    }
  }
  // And the nodes of the face's mesh, on its edges too: a strip past the
  // silhouette narrower than the grid's spacing holds some (a hole's face of
  // Power_Jack_PTH.step, face 92 along +z, reaches 0.07 mm below its axis:
  // taken for negative, its strip facing +z was swept down through the
  // part's material, and the face came out 6 % free where every OCCT line
  // from it is blocked).
  TopLoc_Location loc;
  const Handle(Poly_Triangulation) mesh = BRep_Tool::Triangulation(face, loc);
  if (!mesh.IsNull() && mesh->HasUVNodes()) {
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
    // point need be found in it (a grid missed every point of a ring 0.06
    // mm wide on Power_Jack_PTH.step, face 122, which came out
    // perpendicular and free instead of facing face 124).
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
  if (normal_dot_range(face, d, kGrid + 4, lo, hi)) {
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
  bisect(face, d, sin_band, fuzzy, 0, out);
  return out;
}

}  // namespace brep_detail
}  // namespace demold
