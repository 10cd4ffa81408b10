// The attributed face adjacency graph: one arc per edge shared by two
// different faces, classified convex, concave or tangent by the dihedral
// angle on the material side (Table 2 of Bassi, Reddy & Bedi 2010).
//
// At a point of the edge, with n1, n2 the outward normals of the two faces
// and T1 the edge tangent oriented as the edge runs in face 1, b1 = n1 x T1
// points from the edge into face 1 (a face's material lies on the left of
// its oriented edges seen from outside). The edge is convex when face 2's
// outward normal points away from face 1 (b1 . n2 < 0), concave otherwise;
// the symmetric term b2 . n1 is added for robustness. The angle between the
// normals gives the dihedral angle: 180 - angle when convex, 180 + angle
// when concave. Three points (1/4, 1/2, 3/4 of the edge) vote, so that an
// edge that is tangent at one end only is still classified by its sharp
// part.
#include <BRepAdaptor_Curve.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <Geom2d_Curve.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Vertex.hxx>
#include <algorithm>
#include <cmath>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>
#include <string>
#include <vector>

#include "brep/stages.hpp"

namespace demold {
namespace brep_detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// One occurrence of an edge in a face, with the orientation it has there.
struct EdgeUse {
  FaceId face;
  TopoDS_Edge edge;
};

/// What one point of the edge says about the dihedral angle.
struct Vote {
  bool valid = false;
  double angle_deg = 0;  ///< between the outward normals, 0..180
  double side = 0;       ///< < 0 convex, > 0 concave
};

/// UV of the edge's point at parameter `t` on `face`, from the edge's pcurve
/// or, when it has none, by projecting `point` on the surface.
bool uv_on_face(const TopoDS_Edge& edge, const TopoDS_Face& face, double t,
                const gp_Pnt& point, double& u, double& v) {
  double first = 0, last = 0;
  const Handle(Geom2d_Curve) pcurve =
      BRep_Tool::CurveOnSurface(edge, face, first, last);
  if (!pcurve.IsNull()) {
    const gp_Pnt2d uv = pcurve->Value(t);
    u = uv.X();
    v = uv.Y();
    return true;
  }
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
  if (surface.IsNull()) return false;
  ShapeAnalysis_Surface analysis(surface);
  const gp_Pnt2d uv = analysis.ValueOfUV(point, BRep_Tool::Tolerance(edge));
  u = uv.X();
  v = uv.Y();
  return true;
}

Vote vote_at(const BRepAdaptor_Curve& curve, double t, const EdgeUse& use1,
             const EdgeUse& use2, const SolidTopology& topology,
             const SurfaceList& surfaces) {
  Vote vote;
  gp_Pnt point;
  gp_Vec derivative;
  curve.D1(t, point, derivative);
  const double speed = derivative.Magnitude();
  if (!(speed > 0)) return vote;
  const Vec3 tangent = to_vec3(derivative.XYZ()) / speed;

  Vec3 normal[2], inward[2];
  const EdgeUse* uses[2] = {&use1, &use2};
  for (int i = 0; i < 2; ++i) {
    const TopoDS_Face face = topology.face(uses[i]->face);
    double u = 0, v = 0;
    if (!uv_on_face(uses[i]->edge, face, t, point, u, v)) return vote;
    const OutwardSurface& surface = *surfaces[uses[i]->face - 1];
    Vec3 on_surface;
    if (!surface.evaluate(u, v, on_surface, normal[i])) return vote;
    const Vec3 along =
        uses[i]->edge.Orientation() == TopAbs_REVERSED ? -tangent : tangent;
    inward[i] = cross(normal[i], along);
    if (surface.mirrored()) inward[i] = -inward[i];
  }
  vote.valid = true;
  vote.angle_deg =
      std::atan2(norm(cross(normal[0], normal[1])), dot(normal[0], normal[1])) *
      180.0 / kPi;
  vote.side = dot(inward[0], normal[1]) + dot(inward[1], normal[0]);
  return vote;
}

/// Classifies the edge shared by `use1` and `use2` into `arc`. Returns false
/// when no point of the edge could be evaluated.
bool classify(const TopoDS_Edge& edge, const EdgeUse& use1, const EdgeUse& use2,
              const SolidTopology& topology, const SurfaceList& surfaces,
              double tangent_angle_deg, GraphEdge& arc) {
  const BRepAdaptor_Curve curve(edge);
  const double first = curve.FirstParameter(), last = curve.LastParameter();
  int convex = 0, concave = 0, tangent = 0;
  double convex_angle = 0, concave_angle = 0;
  double sharpest_convex = -1, sharpest_concave = -1;
  for (double fraction : {0.5, 0.25, 0.75}) {
    const Vote vote = vote_at(curve, first + fraction * (last - first), use1,
                              use2, topology, surfaces);
    if (!vote.valid) continue;
    if (vote.angle_deg < tangent_angle_deg) {
      ++tangent;
    } else if (vote.side < 0) {
      ++convex;
      convex_angle += vote.angle_deg;
      sharpest_convex = std::max(sharpest_convex, vote.angle_deg);
    } else {
      ++concave;
      concave_angle += vote.angle_deg;
      sharpest_concave = std::max(sharpest_concave, vote.angle_deg);
    }
  }
  if (convex + concave + tangent == 0) return false;
  if (convex + concave == 0) {
    arc.convexity = Convexity::kTangent;
    arc.angle_deg = 180;
  } else if (convex > concave ||
             (convex == concave && sharpest_convex >= sharpest_concave)) {
    arc.convexity = Convexity::kConvex;
    arc.angle_deg = 180 - convex_angle / convex;
  } else {
    arc.convexity = Convexity::kConcave;
    arc.angle_deg = 180 + concave_angle / concave;
  }
  return true;
}

/// Fills arc.polyline with points from the curve's first to its last
/// parameter, and the outward normals of both faces there.
void sample_edge(const TopoDS_Edge& edge, const EdgeUse& use_a,
                 const EdgeUse& use_b, const SolidTopology& topology,
                 const SurfaceList& surfaces, GraphEdge& arc) {
  const BRepAdaptor_Curve curve(edge);
  const double first = curve.FirstParameter(), last = curve.LastParameter();
  const int segments = curve.GetType() == GeomAbs_Line ? 1 : 16;
  const EdgeUse* uses[2] = {&use_a, &use_b};
  std::vector<Vec3>* normals[2] = {&arc.normals_a, &arc.normals_b};
  for (int k = 0; k <= segments; ++k) {
    const double t = first + (last - first) * k / segments;
    const gp_Pnt point = curve.Value(t);
    arc.polyline.push_back(to_vec3(point.XYZ()));
    for (int i = 0; i < 2; ++i) {
      Vec3 n{}, on_surface;
      double u = 0, v = 0;
      const TopoDS_Face face = topology.face(uses[i]->face);
      if (!uv_on_face(uses[i]->edge, face, t, point, u, v) ||
          !surfaces[uses[i]->face - 1]->evaluate(u, v, on_surface, n))
        n = {};
      normals[i]->push_back(n);
    }
  }
}

}  // namespace

FaceGraph build_face_graph(const SolidTopology& topology,
                           const SurfaceList& surfaces,
                           const LoadParams& params,
                           std::vector<std::string>& warnings) {
  FaceGraph graph;
  graph.face_count = topology.faces.Extent();
  graph.incident.resize(graph.face_count + 1);

  // Every occurrence of every edge in a face, by edge id: one pass over the
  // faces instead of a search per edge.
  std::vector<std::vector<EdgeUse>> uses(topology.edges.Extent() + 1);
  for (FaceId f = 1; f <= graph.face_count; ++f)
    for (TopExp_Explorer it(topology.face(f), TopAbs_EDGE); it.More();
         it.Next()) {
      const int e = topology.edges.FindIndex(it.Current());
      if (e > 0) uses[e].push_back({f, TopoDS::Edge(it.Current())});
    }

  int non_manifold = 0, unclassified = 0;
  for (EdgeId e = 1; e <= topology.edges.Extent(); ++e) {
    const TopoDS_Edge edge = TopoDS::Edge(topology.edges(e));
    if (BRep_Tool::Degenerated(edge)) continue;
    const std::vector<EdgeUse>& on = uses[e];
    // Free edges (one use) and seams (two uses in one face) join nothing.
    if (on.size() < 2 || (on.size() == 2 && on[0].face == on[1].face)) continue;
    if (on.size() > 2) {
      ++non_manifold;
      continue;
    }
    const bool in_order = on[0].face < on[1].face;
    const EdgeUse& use_a = in_order ? on[0] : on[1];
    const EdgeUse& use_b = in_order ? on[1] : on[0];

    GraphEdge arc;
    arc.id = e;
    arc.face_a = use_a.face;
    arc.face_b = use_b.face;
    arc.v1 = topology.vertices.FindIndex(TopExp::FirstVertex(edge));
    arc.v2 = topology.vertices.FindIndex(TopExp::LastVertex(edge));
    bool classified = false;
    try {
      classified = classify(edge, use_a, use_b, topology, surfaces,
                            params.tangent_angle_deg, arc);
    } catch (const Standard_Failure&) {
      classified = false;
    }
    arc.tolerance = BRep_Tool::Tolerance(edge);
    try {
      arc.length = GCPnts_AbscissaPoint::Length(BRepAdaptor_Curve(edge));
    } catch (const Standard_Failure&) {
      arc.length = 0;
    }
    try {
      sample_edge(edge, use_a, use_b, topology, surfaces, arc);
    } catch (const Standard_Failure&) {
      arc.polyline.clear();
      arc.normals_a.clear();
      arc.normals_b.clear();
    }
    if (!classified) {
      ++unclassified;
      arc.convexity = Convexity::kTangent;
      arc.angle_deg = 180;
    }
    const uint32_t index = static_cast<uint32_t>(graph.edges.size());
    graph.edges.push_back(arc);
    graph.incident[arc.face_a].push_back(index);
    graph.incident[arc.face_b].push_back(index);
  }
  if (non_manifold > 0)
    warnings.push_back(std::to_string(non_manifold) +
                       " non-manifold edge(s) (shared by more than two face "
                       "occurrences) left out of the face graph");
  if (unclassified > 0)
    warnings.push_back(std::to_string(unclassified) +
                       " edge(s) could not be evaluated; marked tangent");
  return graph;
}

}  // namespace brep_detail
}  // namespace demold
