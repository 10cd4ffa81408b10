// The face graph of a patched mesh, as the brep layer's (brep/face_graph.cpp)
// for B-rep faces: one arc per chain of mesh edges between the same two
// patches, cut at corners (vertices where three or more patches meet, or on
// a hole). A closed chain (a circle between a cylinder and a plane) starts
// and ends at one vertex of its own, as a closed B-rep edge does.
//
// Convexity by the facets on either side of every mesh edge of the chain,
// weighted by length: the edge is convex when the far corner of one facet
// lies below the other facet's plane. The dihedral angle on the material
// side is 180 - angle between the normals when convex, 180 + angle when
// concave; below LoadParams::tangent_angle_deg the arc is tangent.
#include <algorithm>
#include <cmath>

#include "mesh/mesh_detail.hpp"

namespace demold::mesh_detail {
namespace {

/// Most points of an arc's polyline (evenly by index, ends kept).
constexpr size_t kMaxPolyline = 33;

Vec3 facet_normal(const TriMesh& mesh, TriMesh::FaceHandle f) {
  const auto [a, b, c] = facet_corners(mesh, f);
  return normalized(cross(b - a, c - a));
}

/// The outward normal of patch `id` at vertex `v`: the fitted surface's, or
/// the facet normal of a triangle of the patch around v.
Vec3 patch_normal_at(const TriMesh& mesh, const std::vector<int32_t>& patch,
                     const std::vector<PatchFit>& fits, int32_t id,
                     TriMesh::VertexHandle v) {
  const Vec3 p = to_vec3(mesh.point(v));
  const PatchFit& fit = fits[id - 1];
  if (fit.type != SurfaceType::kMesh) {
    const Vec3 n = fit_normal(fit, p);
    if (norm(n) > 0.5) return n;
  }
  for (auto f : mesh.vf_range(v))
    if (patch[f.idx()] == id) return facet_normal(mesh, f);
  return {};
}

}  // namespace

void build_patch_graph(const TriMesh& mesh, const std::vector<int32_t>& patch,
                       const std::vector<PatchFit>& fits,
                       const LoadParams& load, PartData& part) {
  const int32_t count = static_cast<int32_t>(fits.size());
  FaceGraph& graph = part.graph;
  graph.face_count = count;
  graph.incident.assign(count + 1, {});
  auto border = [&](TriMesh::EdgeHandle e) {
    const auto h = mesh.halfedge_handle(e, 0);
    const auto f = mesh.face_handle(h);
    const auto g = mesh.opposite_face_handle(h);
    return f.is_valid() && g.is_valid() && patch[f.idx()] != patch[g.idx()];
  };
  // Corners: where three or more patches meet, a hole's rim, or a vertex
  // with other than two border edges.
  const size_t nv = mesh.n_vertices();
  std::vector<char> corner(nv, 0), on_border(nv, 0);
  // Only the vertices of border edges can be corners.
  for (auto e : mesh.edges())
    if (border(e)) {
      const auto h = mesh.halfedge_handle(e, 0);
      on_border[mesh.from_vertex_handle(h).idx()] = 1;
      on_border[mesh.to_vertex_handle(h).idx()] = 1;
    }
  for (auto v : mesh.vertices()) {
    if (!on_border[v.idx()]) continue;
    int borders = 0;
    for (auto e : mesh.ve_range(v)) borders += border(e);
    int32_t seen[3] = {0, 0, 0};
    int distinct = 0;
    for (auto f : mesh.vf_range(v)) {
      const int32_t p = patch[f.idx()];
      if (std::find(seen, seen + std::min(distinct, 3), p) ==
          seen + std::min(distinct, 3)) {
        if (distinct < 3) seen[distinct] = p;
        ++distinct;
      }
    }
    corner[v.idx()] = distinct >= 3 || borders != 2 || mesh.is_boundary(v);
  }
  std::vector<VertexId> vertex_id(nv, 0);
  auto id_of = [&](TriMesh::VertexHandle v) {
    if (!vertex_id[v.idx()]) {
      part.vertex_points.push_back(to_vec3(mesh.point(v)));
      vertex_id[v.idx()] = static_cast<VertexId>(part.vertex_points.size());
    }
    return vertex_id[v.idx()];
  };
  std::vector<char> done(mesh.n_edges(), 0);

  // Walks the chain that leaves `v0` along halfedge `h0` to the next corner
  // (or back to v0) and adds its arc.
  auto add_chain = [&](TriMesh::HalfedgeHandle h0) {
    const auto f0 = mesh.face_handle(h0);
    const auto g0 = mesh.opposite_face_handle(h0);
    const int32_t pa = patch[f0.idx()], pb = patch[g0.idx()];
    std::vector<TriMesh::HalfedgeHandle> chain;
    auto h = h0;
    const auto v0 = mesh.from_vertex_handle(h0);
    while (true) {
      done[mesh.edge_handle(h).idx()] = 1;
      chain.push_back(h);
      const auto v = mesh.to_vertex_handle(h);
      if (corner[v.idx()] || v == v0) break;
      // The border goes on out of v with patch pa on its left.
      TriMesh::HalfedgeHandle next;
      for (auto g : mesh.voh_range(v)) {
        const auto e = mesh.edge_handle(g);
        if (done[e.idx()] || !border(e)) continue;
        if (patch[mesh.face_handle(g).idx()] == pa &&
            patch[mesh.opposite_face_handle(g).idx()] == pb)
          next = g;
      }
      if (!next.is_valid()) break;
      h = next;
    }
    GraphEdge arc;
    arc.id = static_cast<EdgeId>(graph.edges.size() + 1);
    arc.face_a = std::min(pa, pb);
    arc.face_b = std::max(pa, pb);
    std::vector<TriMesh::VertexHandle> points{v0};
    for (auto c : chain) points.push_back(mesh.to_vertex_handle(c));
    arc.v1 = id_of(points.front());
    arc.v2 = points.back() == v0 ? arc.v1 : id_of(points.back());
    const size_t n = points.size();
    const size_t keep = std::min(n, kMaxPolyline);
    for (size_t k = 0; k < keep; ++k) {
      const auto v = points[keep == 1 ? 0 : k * (n - 1) / (keep - 1)];
      arc.polyline.push_back(to_vec3(mesh.point(v)));
      arc.normals_a.push_back(
          patch_normal_at(mesh, patch, fits, arc.face_a, v));
      arc.normals_b.push_back(
          patch_normal_at(mesh, patch, fits, arc.face_b, v));
    }
    double convex = 0, concave = 0, angle_sum = 0, length_sum = 0;
    for (auto c : chain) {
      const auto f = mesh.face_handle(c);
      const auto g = mesh.opposite_face_handle(c);
      const Vec3 nf = facet_normal(mesh, f), ng = facet_normal(mesh, g);
      const Vec3 a = to_vec3(mesh.point(mesh.from_vertex_handle(c)));
      const Vec3 b = to_vec3(mesh.point(mesh.to_vertex_handle(c)));
      const Vec3 far = to_vec3(mesh.point(mesh.to_vertex_handle(
          mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(c)))));
      const double length = norm(b - a);
      const double angle =
          std::acos(std::clamp(dot(nf, ng), -1.0, 1.0)) * 180.0 / M_PI;
      (dot(nf, far - a) < 0 ? convex : concave) += length;
      angle_sum += angle * length;
      length_sum += length;
    }
    const double angle = length_sum > 0 ? angle_sum / length_sum : 0;
    if (angle < load.tangent_angle_deg) {
      arc.convexity = Convexity::kTangent;
      arc.angle_deg = 180;
    } else if (convex >= concave) {
      arc.convexity = Convexity::kConvex;
      arc.angle_deg = 180 - angle;
    } else {
      arc.convexity = Convexity::kConcave;
      arc.angle_deg = 180 + angle;
    }
    const uint32_t index = static_cast<uint32_t>(graph.edges.size());
    graph.incident[arc.face_a].push_back(index);
    graph.incident[arc.face_b].push_back(index);
    graph.edges.push_back(std::move(arc));
  };

  // Open chains from their corners, then the closed ones left.
  for (int pass = 0; pass < 2; ++pass)
    for (auto e : mesh.edges()) {
      if (done[e.idx()] || !border(e)) continue;
      auto h = mesh.halfedge_handle(e, 0);
      if (pass == 0 && !corner[mesh.from_vertex_handle(h).idx()]) {
        if (!corner[mesh.to_vertex_handle(h).idx()]) continue;
        h = mesh.opposite_halfedge_handle(h);
      }
      add_chain(h);
    }
}

}  // namespace demold::mesh_detail
