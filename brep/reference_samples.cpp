// The reference's points on a face (docs/design/reference.md): a jittered
// grid in the face's UV box, proportioned to its 3D extents so that each
// point stands for about the same area, each weighted by the area it stands
// for, and kept only inside the face and clear of its edges by a margin
// that exceeds the tolerance bands around it. Tests: tests/brep/
// test_reference_samples.cpp.
#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Vertex.hxx>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "brep/reference_detail.hpp"

namespace demold::reference_detail {
namespace {

// Polylines of the edges of a face, for the distance of a point to them.
struct EdgePolylines {
  std::vector<std::vector<gp_Pnt>> lines;
  /// The face's vertices with their tolerances: a point also keeps
  /// margin_tolerances x its tolerance from each.
  std::vector<std::pair<gp_Pnt, double>> vertices;
};

EdgePolylines edge_polylines(const TopoDS_Face& face, double chord) {
  EdgePolylines out;
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(face, TopAbs_EDGE, edges);
  for (int i = 1; i <= edges.Extent(); ++i) {
    const TopoDS_Edge& edge = TopoDS::Edge(edges(i));
    std::vector<gp_Pnt> line;
    if (BRep_Tool::Degenerated(edge) || !BRep_Tool::IsGeometric(edge)) {
      // A pole: its vertex is the whole boundary there.
      TopoDS_Vertex a, b;
      TopExp::Vertices(edge, a, b);
      if (!a.IsNull()) line.push_back(BRep_Tool::Pnt(a));
    } else {
      try {
        BRepAdaptor_Curve curve(edge);
        GCPnts_TangentialDeflection points(curve, 0.05, chord, 4);
        for (int k = 1; k <= points.NbPoints(); ++k)
          line.push_back(points.Value(k));
      } catch (const Standard_Failure&) {
        TopoDS_Vertex a, b;
        TopExp::Vertices(edge, a, b);
        if (!a.IsNull()) line.push_back(BRep_Tool::Pnt(a));
        if (!b.IsNull()) line.push_back(BRep_Tool::Pnt(b));
      }
    }
    if (!line.empty()) out.lines.push_back(std::move(line));
  }
  TopTools_IndexedMapOfShape vertices;
  TopExp::MapShapes(face, TopAbs_VERTEX, vertices);
  for (int i = 1; i <= vertices.Extent(); ++i) {
    const TopoDS_Vertex& v = TopoDS::Vertex(vertices(i));
    out.vertices.push_back({BRep_Tool::Pnt(v), BRep_Tool::Tolerance(v)});
  }
  return out;
}

double segment_distance(const gp_Pnt& p, const gp_Pnt& a, const gp_Pnt& b) {
  const gp_XYZ ab = b.XYZ() - a.XYZ(), ap = p.XYZ() - a.XYZ();
  const double len2 = ab.SquareModulus();
  double t = len2 > 0 ? ap.Dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (ap - ab * t).Modulus();
}

double distance_to(const EdgePolylines& edges, const gp_Pnt& p) {
  double best = 1e300;
  for (const std::vector<gp_Pnt>& line : edges.lines) {
    if (line.size() == 1) best = std::min(best, p.Distance(line[0]));
    for (size_t k = 1; k < line.size(); ++k)
      best = std::min(best, segment_distance(p, line[k - 1], line[k]));
  }
  return best;
}

// A small deterministic generator (splitmix64) for the jitter.
double unit_random(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

// 3D length of the iso-line v = const (or u = const) across the UV box,
// averaged over three iso-lines, for the grid's proportions.
double iso_length(const BRepAdaptor_Surface& s, double u0, double u1, double v0,
                  double v1, bool along_u) {
  double total = 0;
  for (int line = 1; line <= 3; ++line) {
    const double w = line / 4.0;
    gp_Pnt prev;
    for (int k = 0; k <= 8; ++k) {
      const double t = k / 8.0;
      const gp_Pnt p = along_u
                           ? s.Value(u0 + t * (u1 - u0), v0 + w * (v1 - v0))
                           : s.Value(u0 + w * (u1 - u0), v0 + t * (v1 - v0));
      if (k > 0) total += prev.Distance(p);
      prev = p;
    }
  }
  return total / 3.0;
}

bool outward_normal(const BRepAdaptor_Surface& s, bool flip, double u, double v,
                    gp_Pnt& p, gp_Dir& n, double& jacobian) {
  gp_Vec du, dv;
  s.D1(u, v, p, du, dv);
  const gp_Vec c = du.Crossed(dv);
  jacobian = c.Magnitude();
  if (jacobian <= 1e-300) return false;
  n = gp_Dir(flip ? -c : c);
  return true;
}

// One pass over an nu x nv grid: the kept points.
std::vector<SamplePoint> grid_pass(const TopoDS_Face& face,
                                   const BRepAdaptor_Surface& s,
                                   const BRepTopAdaptor_FClass2d& inside,
                                   const EdgePolylines& edges, bool flip,
                                   const double uv[4], int nu, int nv,
                                   double margin, double vertex_factor,
                                   unsigned seed) {
  (void)face;
  std::vector<SamplePoint> out;
  const double cu = (uv[1] - uv[0]) / nu, cv = (uv[3] - uv[2]) / nv;
  uint64_t state = 0x5DEECE66Dull * (seed + 1) + static_cast<uint64_t>(nu);
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const double u = uv[0] + (i + unit_random(state)) * cu;
      const double v = uv[2] + (j + unit_random(state)) * cv;
      if (inside.Perform(gp_Pnt2d(u, v)) != TopAbs_IN) continue;
      SamplePoint sp;
      double jacobian = 0;
      if (!outward_normal(s, flip, u, v, sp.point, sp.normal, jacobian))
        continue;
      if (distance_to(edges, sp.point) < margin) continue;
      bool near_vertex = false;
      for (const auto& [vp, vtol] : edges.vertices)
        near_vertex |= sp.point.Distance(vp) < vertex_factor * vtol;
      if (near_vertex) continue;
      sp.weight = jacobian * cu * cv;
      out.push_back(sp);
    }
  }
  return out;
}

}  // namespace

double local_tolerance(
    const TopoDS_Face& face,
    const TopTools_IndexedDataMapOfShapeListOfShape& edge_faces) {
  TopTools_IndexedMapOfShape around;
  around.Add(face);
  for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next()) {
    const int index = edge_faces.FindIndex(e.Current());
    if (index == 0) continue;
    for (const TopoDS_Shape& f : edge_faces(index)) around.Add(f);
  }
  double tolerance = BRep_Tool::Tolerance(face);
  for (int i = 1; i <= around.Extent(); ++i)
    for (TopExp_Explorer e(around(i), TopAbs_EDGE); e.More(); e.Next())
      tolerance =
          std::max(tolerance, BRep_Tool::Tolerance(TopoDS::Edge(e.Current())));
  return tolerance;
}

double distance_to_edges(const TopoDS_Face& face, const gp_Pnt& p,
                         double chord) {
  return distance_to(edge_polylines(face, chord), p);
}

FaceSamples sample_face(const TopoDS_Face& face, unsigned seed,
                        double tolerance, const ReferenceParams& params,
                        int wanted) {
  if (wanted <= 0) wanted = params.samples_per_face;
  FaceSamples out;
  out.tolerance = tolerance;
  GProp_GProps props;
  BRepGProp::SurfaceProperties(face, props);
  out.area = props.Mass();
  if (!(out.area > 0)) return out;
  // The square root of the area, not the box: a strip 0.04 mm wide and
  // 20 mm long is narrow, and its margin must be too.
  out.size = std::sqrt(out.area);
  double margin = std::max(params.margin_tolerances * tolerance,
                           params.margin_relative * out.size);
  out.start_offset = std::min(std::max(params.start_tolerances * tolerance,
                                       params.start_relative * out.size),
                              0.5 * margin);
  try {
    BRepAdaptor_Surface s(face);
    const bool flip = (face.Orientation() == TopAbs_REVERSED) !=
                      face.Location().Transformation().IsNegative();
    double uv[4];
    BRepTools::UVBounds(face, uv[0], uv[1], uv[2], uv[3]);
    if (!(uv[1] > uv[0]) || !(uv[3] > uv[2])) return out;
    const BRepTopAdaptor_FClass2d inside(face, 1e-9);
    const EdgePolylines edges = edge_polylines(face, 0.05 * margin);
    // Cells proportioned to the 3D extents: about `aim` of them over the
    // box, at least one along each side.
    const double lu =
        std::max(iso_length(s, uv[0], uv[1], uv[2], uv[3], true), 1e-12);
    const double lv =
        std::max(iso_length(s, uv[0], uv[1], uv[2], uv[3], false), 1e-12);
    const int aim = std::max(1, wanted);
    const double cell = std::sqrt(lu * lv / aim);
    int nu = std::clamp(static_cast<int>(std::ceil(lu / cell)), 1, 4 * aim);
    int nv = std::clamp(static_cast<int>(std::ceil(lv / cell)), 1, 4 * aim);
    // Two margins: the given one, then (for faces narrower than twice it)
    // the tolerance bands alone.
    for (int attempt = 0; attempt < 2 && out.points.empty(); ++attempt) {
      int gu = nu, gv = nv;
      for (int r = 0; r <= params.max_refinements; ++r) {
        out.points = grid_pass(face, s, inside, edges, flip, uv, gu, gv, margin,
                               params.margin_tolerances, seed);
        if (4 * static_cast<int>(out.points.size()) >= aim) break;
        gu *= 2;
        gv *= 2;
      }
      out.margin = margin;
      if (out.points.empty()) {
        margin = std::max(params.margin_tolerances * tolerance, 1e-9);
        out.start_offset =
            std::min(params.start_tolerances * tolerance, 0.5 * margin);
      }
    }
  } catch (const Standard_Failure&) {
    out.points.clear();
  }
  // Thin the kept points back to the aim, evenly, when a refined grid
  // overshot it (the weights then stand for the dropped neighbours).
  const size_t aim = static_cast<size_t>(std::max(1, wanted));
  if (out.points.size() > 2 * aim) {
    std::vector<SamplePoint> kept;
    const size_t n = out.points.size();
    double total = 0, kept_total = 0;
    for (const SamplePoint& p : out.points) total += p.weight;
    for (size_t k = 0; k < aim; ++k) kept.push_back(out.points[k * n / aim]);
    for (const SamplePoint& p : kept) kept_total += p.weight;
    for (SamplePoint& p : kept) p.weight *= total / kept_total;
    out.points = std::move(kept);
  }
  return out;
}

}  // namespace demold::reference_detail
