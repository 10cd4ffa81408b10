// Plain data describing one solid after loading and tessellation: the tagged
// mesh, per-face samples with exact normals, and the face adjacency graph.
// Produced by the brep layer, consumed by rays and recognition. No OCCT types.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "demold/geometry.hpp"

namespace demold {

/// 1-based index of a face in TopExp::MapShapes(solid, TopAbs_FACE) order.
/// 0 means "no face". The same id is used in meshes, reports and tests.
using FaceId = int32_t;
/// 1-based index of an edge in TopExp::MapShapes(solid, TopAbs_EDGE) order.
using EdgeId = int32_t;
/// 1-based index of a vertex in TopExp::MapShapes(solid, TopAbs_VERTEX) order.
using VertexId = int32_t;

enum class SurfaceType {
  kPlane,
  kCylinder,
  kCone,
  kSphere,
  kTorus,
  kBezier,
  kBSpline,
  kRevolution,
  kExtrusion,
  kOffset,
  kOther,
  /// A patch of a mesh input that fits no analytic surface (mesh inputs
  /// only: their patches are otherwise plane, cylinder, cone or sphere).
  kMesh
};
/// "plane", "cylinder", ... as written in reports.
inline const char* surface_type_name(SurfaceType t) {
  switch (t) {
    case SurfaceType::kPlane:
      return "plane";
    case SurfaceType::kCylinder:
      return "cylinder";
    case SurfaceType::kCone:
      return "cone";
    case SurfaceType::kSphere:
      return "sphere";
    case SurfaceType::kTorus:
      return "torus";
    case SurfaceType::kBezier:
      return "bezier";
    case SurfaceType::kBSpline:
      return "bspline";
    case SurfaceType::kRevolution:
      return "revolution";
    case SurfaceType::kExtrusion:
      return "extrusion";
    case SurfaceType::kOffset:
      return "offset";
    case SurfaceType::kMesh:
      return "mesh";
    case SurfaceType::kOther:
      break;
  }
  return "other";
}

/// Triangle soup of a solid where every triangle carries its B-rep face id.
/// Triangles are wound so that their geometric normal points out of the
/// material. The triangles of one face share vertex indices; faces do not
/// share vertices (positions on a shared edge coincide). Sphere poles and
/// cone apexes can give zero-area triangles.
struct TaggedMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<FaceId> triangle_face;  ///< one per triangle

  size_t triangle_count() const { return triangles.size(); }
  /// Unit outward normal of triangle `t` (zero for a degenerate one).
  Vec3 triangle_normal(size_t t) const {
    const auto& tr = triangles[t];
    return normalized(cross(vertices[tr[1]] - vertices[tr[0]],
                            vertices[tr[2]] - vertices[tr[0]]));
  }
  double triangle_area(size_t t) const {
    const auto& tr = triangles[t];
    return 0.5 * norm(cross(vertices[tr[1]] - vertices[tr[0]],
                            vertices[tr[2]] - vertices[tr[0]]));
  }
  Vec3 triangle_centroid(size_t t) const {
    const auto& tr = triangles[t];
    return (vertices[tr[0]] + vertices[tr[1]] + vertices[tr[2]]) / 3.0;
  }
};

/// A point on a face where accessibility is probed.
struct FaceSample {
  Vec3 point;   ///< on the exact surface
  Vec3 normal;  ///< unit outward normal of the exact surface at `point`
  uint32_t triangle = 0;  ///< mesh triangle the sample lies in (same face)
  double weight = 0;      ///< area it stands for, mm^2 (0 for wire samples)
  bool on_outer_wire = false;  ///< sampled (just inside) the outer wire
  /// A wire sample's twin, moved deeper into the face (LoadParams::
  /// strip_inset_relative) along the same line: whether the strip along the
  /// wire that its wire sample finds blocked (or free) is wider than the
  /// twin's inset. Weighs no area; not a wire sample (on_outer_wire false).
  bool strip_twin = false;
  double inset = 0;  ///< how far a wire sample or twin lies inside, mm
  /// Neither on the wire nor a twin: a sample that stands for area.
  bool interior() const { return !on_outer_wire && !strip_twin; }
};

/// The analytic surface fitted to a patch of a mesh input (mesh/): what a
/// B-rep face knows from its geometry, a mesh patch learns by fitting.
struct SurfaceFit {
  /// Plane: a point on it; sphere: the centre; cylinder: a point on the
  /// axis; cone: the apex.
  Vec3 origin;
  /// Plane: the unit outward normal; cylinder and cone: the unit axis (a
  /// cone's points away from its apex); sphere: zero.
  Vec3 axis;
  double radius = 0;          ///< cylinder, sphere, mm (cone, plane: 0)
  double half_angle_deg = 0;  ///< cone: between the axis and the surface
  double max_residual = 0;    ///< largest vertex distance to the fit, mm
};

/// What the brep layer knows about one face.
struct FaceData {
  FaceId id = 0;
  SurfaceType surface = SurfaceType::kOther;
  /// Mesh inputs: whether `fit` holds the fitted surface (plane, cylinder,
  /// cone or sphere); B-rep faces leave it false.
  bool fitted = false;
  SurfaceFit fit;
  double area = 0;  ///< exact area, mm^2
  BBox bbox;
  std::vector<uint32_t> triangles;     ///< indices into TaggedMesh::triangles
  std::vector<Vec3> triangle_normals;  ///< exact normal at each triangle's
                                       ///< centroid (parallel to `triangles`)
  std::vector<FaceSample> samples;     ///< interior samples, then wire samples
                                       ///< (each followed by its strip twin,
                                       ///< if it has one)
  double outer_wire_length = 0;        ///< of the sampled outer wire, mm
};

/// The exact surface normal at the centroid of face.triangles[k]
/// (FaceData::triangle_normals), or the facet's own where the face has none.
inline Vec3 exact_normal_at(const TaggedMesh& mesh, const FaceData& face,
                            size_t k) {
  return k < face.triangle_normals.size()
             ? face.triangle_normals[k]
             : mesh.triangle_normal(face.triangles[k]);
}

/// Table 2 of the paper: the dihedral angle on the material side.
enum class Convexity { kConvex, kConcave, kTangent };
inline const char* convexity_name(Convexity c) {
  switch (c) {
    case Convexity::kConvex:
      return "convex";
    case Convexity::kConcave:
      return "concave";
    case Convexity::kTangent:
      break;
  }
  return "tangent";
}

/// An edge of the solid shared by two faces.
struct GraphEdge {
  EdgeId id = 0;
  FaceId face_a = 0, face_b = 0;  ///< face_a < face_b
  VertexId v1 = 0, v2 = 0;        ///< end vertices (equal for a closed edge)
  Convexity convexity = Convexity::kTangent;
  double angle_deg = 180;  ///< material-side dihedral angle, degrees
  /// Points along the edge, first at v1 (the curve's first parameter), last
  /// at v2: 2 for a line, more for curves (a short polyline for loops,
  /// Appendix B release directions and strokes). Empty when the edge could
  /// not be evaluated.
  std::vector<Vec3> polyline;
  /// Unit outward normals of face_a and face_b at each polyline point
  /// (parallel to `polyline`; zero where the surface has no normal).
  std::vector<Vec3> normals_a, normals_b;
  /// Exact length of the edge's curve, mm (0 when it could not be
  /// evaluated: use the polyline's).
  double length = 0;
  /// The edge's tolerance in the file (BRep_Tool::Tolerance), mm: how far
  /// its faces may stand off its curve.
  double tolerance = 0;
};

/// Attributed face adjacency graph (Analysis Situs style): nodes are faces,
/// arcs are shared edges with their convexity.
struct FaceGraph {
  int32_t face_count = 0;
  std::vector<GraphEdge> edges;
  /// For each face id (index 0 unused), the indices into `edges` touching it.
  std::vector<std::vector<uint32_t>> incident;

  /// Face ids adjacent to `f` (each once, ascending).
  std::vector<FaceId> neighbours(FaceId f) const {
    std::vector<FaceId> out;
    if (f <= 0 || static_cast<size_t>(f) >= incident.size()) return out;
    for (uint32_t e : incident[f]) {
      const GraphEdge& g = edges[e];
      out.push_back(g.face_a == f ? g.face_b : g.face_a);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  /// Connected components of the subgraph on `faces` (arcs between members
  /// only), each ascending, ordered by their smallest face.
  std::vector<std::vector<FaceId>> components(std::vector<FaceId> faces) const {
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    std::vector<char> left(incident.size(), 0);
    for (FaceId f : faces)
      if (f > 0 && static_cast<size_t>(f) < incident.size()) left[f] = 1;
    std::vector<std::vector<FaceId>> out;
    for (FaceId start : faces) {
      if (start <= 0 || static_cast<size_t>(start) >= left.size() ||
          !left[start])
        continue;
      left[start] = 0;
      std::vector<FaceId> comp, stack{start};
      while (!stack.empty()) {
        const FaceId f = stack.back();
        stack.pop_back();
        comp.push_back(f);
        for (uint32_t e : incident[f]) {
          const FaceId g =
              edges[e].face_a == f ? edges[e].face_b : edges[e].face_a;
          if (left[g]) {
            left[g] = 0;
            stack.push_back(g);
          }
        }
      }
      std::sort(comp.begin(), comp.end());
      out.push_back(std::move(comp));
    }
    return out;
  }
  bool adjacent(FaceId a, FaceId b) const {
    if (a <= 0 || static_cast<size_t>(a) >= incident.size()) return false;
    for (uint32_t e : incident[a]) {
      const GraphEdge& g = edges[e];
      if ((g.face_a == a && g.face_b == b) || (g.face_a == b && g.face_b == a))
        return true;
    }
    return false;
  }
};

/// The B-rep solid behind a PartData, opaque outside brep/ (which defines it
/// around a TopoDS_Shape): the exact path sweeps and booleans its faces.
struct BrepSolid;

/// One solid, ready for accessibility analysis.
struct PartData {
  int32_t solid_index = 0;  ///< 1-based index of the solid in the file
  BBox bbox;
  double deflection = 0;  ///< linear deflection actually used, mm
  TaggedMesh mesh;
  std::vector<FaceData> faces;  ///< faces[i].id == i + 1
  FaceGraph graph;
  /// Vertex positions, index VertexId - 1 (MapShapes order); GraphEdge::v1
  /// and v2 index it. May be empty for procedural test data.
  std::vector<Vec3> vertex_points;
  std::vector<std::string> warnings;  ///< healing and meshing warnings
  /// The solid these data were made from, the same one whose MapShapes
  /// order gives the face ids. Null for procedural test data.
  std::shared_ptr<const BrepSolid> solid;

  double size() const { return bbox.diagonal(); }
  /// size(), or 1 mm for a part of no extent: a length scale never zero.
  double scale() const { return size() > 0 ? size() : 1.0; }
  /// `deflection`, or 1e-3 of scale() when it is unknown (not meshed).
  double deflection_or_default() const {
    return deflection > 0 ? deflection : 1e-3 * scale();
  }
  const FaceData& face(FaceId id) const { return faces.at(id - 1); }
};

}  // namespace demold
