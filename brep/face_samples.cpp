// Where accessibility is probed on each face: interior samples spread by area
// and a ring of samples just inside the outer wire, all on the exact surface
// with exact outward normals. Everything is deterministic (no random numbers)
// so that two runs give the same report.
//
// Interior: systematic sampling over the cumulative areas of the face's mesh
// triangles picks the triangle of each sample; inside it, the R2
// low-discrepancy sequence (Roberts 2018, built on the plastic number) mapped
// to barycentric coordinates with the square-root trick places the point.
// The barycentric coordinates are applied in UV and the exact surface is
// evaluated there.
//
// Outer wire: the wire's discretisation on the face's triangulation
// (PolygonOnTriangulation) gives boundary segments; samples are spaced evenly
// by length along them and moved a little into the face, towards the third
// vertex of the triangle on the segment, so that their rays do not graze the
// neighbouring face.
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "brep/stages.hpp"
#include "demold/sampling.hpp"

namespace demold {
namespace brep_detail {
namespace {

/// A point of a face given in UV and, as a fallback, on the mesh.
struct MeshPoint {
  double u, v;
  Vec3 on_mesh;
};

/// Sample at `at`, on the exact surface when it can be evaluated there,
/// otherwise on the mesh with the facet normal.
FaceSample make_sample(const OutwardSurface& surface, const MeshPoint& at,
                       const TaggedMesh& mesh, uint32_t triangle) {
  FaceSample sample;
  sample.triangle = triangle;
  if (!surface.evaluate(at.u, at.v, sample.point, sample.normal)) {
    sample.point = at.on_mesh;
    sample.normal = mesh.triangle_normal(triangle);
  }
  return sample;
}

void add_interior_samples(const FaceData& data, const FaceMesh& face_mesh,
                          const OutwardSurface& surface, const TaggedMesh& mesh,
                          int count, std::vector<FaceSample>& out) {
  const size_t n = data.triangles.size();
  if (n == 0 || count <= 0) return;
  // Cumulative areas; a face whose triangles all have zero area is sampled
  // by triangle count instead.
  std::vector<double> cumulative(n);
  double total = 0;
  for (size_t j = 0; j < n; ++j) {
    total += mesh.triangle_area(data.triangles[j]);
    cumulative[j] = total;
  }
  if (!(total > 0)) {
    for (size_t j = 0; j < n; ++j) cumulative[j] = static_cast<double>(j + 1);
    total = static_cast<double>(n);
  }

  size_t j = 0;
  const double weight = data.area / count;
  for (int k = 0; k < count; ++k) {
    // Positions increase with k, so one forward scan finds every triangle.
    const double target = (k + 0.5) / count * total;
    while (j + 1 < n && cumulative[j] < target) ++j;
    const uint32_t t = data.triangles[j];
    const auto& corners = mesh.triangles[t];

    const std::array<double, 3> bary = r2_barycentric(k);
    MeshPoint at{0, 0, {}};
    for (int c = 0; c < 3; ++c) {
      const gp_Pnt2d& uv = face_mesh.uv[corners[c] - face_mesh.first_vertex];
      at.u += bary[c] * uv.X();
      at.v += bary[c] * uv.Y();
      at.on_mesh += bary[c] * mesh.vertices[corners[c]];
    }
    FaceSample sample = make_sample(surface, at, mesh, t);
    sample.weight = weight;
    out.push_back(sample);
  }
}

/// For each node of a triangulation (0-based), the triangles using it, in
/// compressed rows: triangles of node i are ids[offsets[i] .. offsets[i+1]).
struct NodeTriangles {
  std::vector<uint32_t> offsets, ids;

  explicit NodeTriangles(const Poly_Triangulation& triangulation) {
    const int nodes = triangulation.NbNodes();
    const int triangles = triangulation.NbTriangles();
    // Count the triangles of 0-based node k into offsets[k + 1] (node
    // numbers are 1-based, so that is offsets[node]), then accumulate.
    offsets.assign(nodes + 1, 0);
    for (int j = 1; j <= triangles; ++j) {
      int a, b, c;
      triangulation.Triangle(j).Get(a, b, c);
      ++offsets[a];
      ++offsets[b];
      ++offsets[c];
    }
    for (int i = 1; i <= nodes; ++i) offsets[i] += offsets[i - 1];
    ids.resize(offsets[nodes]);
    std::vector<uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (int j = 1; j <= triangles; ++j) {
      int a, b, c;
      triangulation.Triangle(j).Get(a, b, c);
      ids[fill[a - 1]++] = j;
      ids[fill[b - 1]++] = j;
      ids[fill[c - 1]++] = j;
    }
  }
};

/// A piece of the outer wire between two consecutive nodes of its
/// discretisation, with the triangle on it (everything 0-based in the face's
/// triangulation, triangle as an index into TaggedMesh).
struct BoundarySegment {
  uint32_t a, b, third;
  uint32_t triangle;
  double length;
};

/// The outer wire's segments, in wire order. `missing` counts the edges
/// that have no discretisation on this triangulation.
std::vector<BoundarySegment> outer_wire_segments(const TopoDS_Face& face,
                                                 const FaceMesh& face_mesh,
                                                 const TaggedMesh& mesh,
                                                 int& boundary_edges,
                                                 int& missing) {
  std::vector<BoundarySegment> segments;
  const TopoDS_Wire wire = BRepTools::OuterWire(face);
  if (wire.IsNull()) return segments;
  const Poly_Triangulation& triangulation = *face_mesh.triangulation;
  const NodeTriangles node_triangles(triangulation);

  for (TopExp_Explorer it(wire, TopAbs_EDGE); it.More(); it.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(it.Current());
    // A seam is not a boundary of the face, a degenerated edge has no
    // length.
    if (BRep_Tool::Degenerated(edge) || BRep_Tool::IsClosed(edge, face))
      continue;
    ++boundary_edges;
    const Handle(Poly_PolygonOnTriangulation)& polygon =
        BRep_Tool::PolygonOnTriangulation(edge, face_mesh.triangulation,
                                          face_mesh.location);
    if (polygon.IsNull() || polygon->NbNodes() < 2) {
      ++missing;
      continue;
    }
    // Not always 1-based: BRepMesh's arrays keep the bounds it built them
    // with.
    const TColStd_Array1OfInteger& nodes = polygon->Nodes();
    for (int i = nodes.Lower(); i < nodes.Upper(); ++i) {
      const int a = nodes(i), b = nodes(i + 1);
      if (a == b || a < 1 || b < 1 || a > triangulation.NbNodes() ||
          b > triangulation.NbNodes())
        continue;
      // The triangle having both a and b.
      for (uint32_t r = node_triangles.offsets[a - 1];
           r < node_triangles.offsets[a]; ++r) {
        const int j = static_cast<int>(node_triangles.ids[r]);
        int n[3];
        triangulation.Triangle(j).Get(n[0], n[1], n[2]);
        if (n[0] != b && n[1] != b && n[2] != b) continue;
        const int third = n[0] != a && n[0] != b
                              ? n[0]
                              : (n[1] != a && n[1] != b ? n[1] : n[2]);
        const uint32_t va = face_mesh.first_vertex + a - 1;
        const uint32_t vb = face_mesh.first_vertex + b - 1;
        const double length = norm(mesh.vertices[vb] - mesh.vertices[va]);
        if (length > 0)
          segments.push_back({static_cast<uint32_t>(a - 1),
                              static_cast<uint32_t>(b - 1),
                              static_cast<uint32_t>(third - 1),
                              face_mesh.first_triangle + j - 1, length});
        break;
      }
    }
  }
  return segments;
}

/// Returns the number of wire samples added (each followed by its strip
/// twin where its triangle is deep enough); sets `missing_edges` to the
/// boundary edges that had no discretisation, `wire_length` to the length
/// of the edges sampled.
int add_wire_samples(const TopoDS_Face& face, const FaceMesh& face_mesh,
                     const OutwardSurface& surface, const TaggedMesh& mesh,
                     int count, double inset, double strip_inset,
                     int& boundary_edges, int& missing_edges,
                     double& wire_length, std::vector<FaceSample>& out) {
  const std::vector<BoundarySegment> segments =
      outer_wire_segments(face, face_mesh, mesh, boundary_edges, missing_edges);
  double total = 0;
  for (const BoundarySegment& s : segments) total += s.length;
  wire_length = total;
  if (segments.empty() || !(total > 0) || count <= 0) return 0;

  int added = 0;
  size_t i = 0;
  double start = 0;  // wire length before segment i
  for (int k = 0; k < count; ++k) {
    const double target = (k + 0.5) / count * total;
    while (i + 1 < segments.size() && start + segments[i].length < target)
      start += segments[i++].length;
    const BoundarySegment& s = segments[i];
    const double along = std::clamp((target - start) / s.length, 0.0, 1.0);

    const uint32_t first = face_mesh.first_vertex;
    const Vec3& pa = mesh.vertices[first + s.a];
    const Vec3& pb = mesh.vertices[first + s.b];
    const Vec3& pc = mesh.vertices[first + s.third];
    const gp_Pnt2d& ua = face_mesh.uv[s.a];
    const gp_Pnt2d& ub = face_mesh.uv[s.b];
    const gp_Pnt2d& uc = face_mesh.uv[s.third];

    const Vec3 on_wire = pa + along * (pb - pa);
    const double to_third = norm(pc - on_wire);
    if (!(to_third > 0)) continue;
    const double u_wire = ua.X() + along * (ub.X() - ua.X());
    const double v_wire = ua.Y() + along * (ub.Y() - ua.Y());
    // The sample `depth` mm from the wire towards the third vertex.
    auto sample_at = [&](double depth) {
      const double m = depth / to_third;
      const MeshPoint at{u_wire + m * (uc.X() - u_wire),
                         v_wire + m * (uc.Y() - v_wire),
                         on_wire + m * (pc - on_wire)};
      FaceSample sample = make_sample(surface, at, mesh, s.triangle);
      sample.weight = 0;
      sample.inset = depth;
      return sample;
    };
    // Capped by the triangle so that the sample stays inside it.
    FaceSample sample = sample_at(std::min(inset, 0.25 * to_third));
    sample.on_outer_wire = true;
    out.push_back(sample);
    ++added;
    // Its twin, deeper along the same line, in the same triangle.
    const double deep = std::min(strip_inset, 0.75 * to_third);
    if (deep >= 3 * sample.inset) {
      FaceSample twin = sample_at(deep);
      twin.strip_twin = true;
      out.push_back(twin);
    }
  }
  return added;
}

}  // namespace

void compute_face_samples(const SolidTopology& topology,
                          const std::vector<FaceMesh>& meshes,
                          const SurfaceList& surfaces, const LoadParams& params,
                          PartData& part) {
  double total_area = 0;
  for (const FaceData& data : part.faces) total_area += data.area;
  const double inset = params.wire_inset_relative * part.size();
  const double strip_inset = params.strip_inset_relative * part.size();
  const int wire_count =
      std::max(params.min_wire_samples, params.wire_samples_per_face);

  for (FaceId id = 1; id <= topology.faces.Extent(); ++id) {
    FaceData& data = part.faces[id - 1];
    const FaceMesh& face_mesh = meshes[id - 1];
    if (face_mesh.triangulation.IsNull()) continue;  // warned when meshing
    const OutwardSurface& surface = *surfaces[id - 1];
    const int count = interior_sample_count(data.area, total_area, params);
    data.samples.reserve(count + wire_count);
    add_interior_samples(data, face_mesh, surface, part.mesh, count,
                         data.samples);

    int boundary_edges = 0, missing_edges = 0, added = 0;
    try {
      added =
          add_wire_samples(topology.face(id), face_mesh, surface, part.mesh,
                           wire_count, inset, strip_inset, boundary_edges,
                           missing_edges, data.outer_wire_length, data.samples);
    } catch (const Standard_Failure& failure) {
      part.warnings.push_back(
          "face " + std::to_string(id) +
          ": outer-wire sampling failed: " + failure.GetMessageString());
      continue;
    }
    // A face bounded only by seams and degenerated edges (a full sphere)
    // has no outer wire to sample: nothing to warn about.
    if (added == 0 && boundary_edges > 0)
      part.warnings.push_back(
          "face " + std::to_string(id) + ": no outer-wire samples (" +
          std::to_string(missing_edges) + " of " +
          std::to_string(boundary_edges) +
          " boundary edges have no discretisation on the face's mesh)");
  }
}

}  // namespace brep_detail
}  // namespace demold
