// local_depth (include/demold/local_depth.hpp): plain C++ on the face graph
// and the mesh, shared by the rays, hybrid's lines and the exact path.
#include "demold/local_depth.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace demold {
namespace {

/// The point of triangle abc nearest p (Ericson, Real-Time Collision
/// Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                         const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/// A face's triangles as bounding spheres, to skip the far ones.
struct FaceTriangles {
  std::vector<uint32_t> ids;
  std::vector<Vec3> centre;
  std::vector<double> radius;
};

FaceTriangles triangles_of(const PartData& part, const FaceData& face) {
  FaceTriangles out;
  for (uint32_t t : face.triangles) {
    if (t >= part.mesh.triangle_count()) continue;
    const auto& tr = part.mesh.triangles[t];
    const Vec3 c = part.mesh.triangle_centroid(t);
    double r = 0;
    for (uint32_t v : tr) r = std::max(r, norm(part.mesh.vertices[v] - c));
    out.ids.push_back(t);
    out.centre.push_back(c);
    out.radius.push_back(r);
  }
  return out;
}

/// Signed distance of `x` from the face's mesh: the distance to its nearest
/// point, positive when `x` lies on the outward side of that triangle.
double height_above(const PartData& part, const FaceTriangles& tris,
                    const Vec3& x) {
  double best = std::numeric_limits<double>::infinity();
  double sign = 1;
  for (size_t k = 0; k < tris.ids.size(); ++k) {
    if (norm(x - tris.centre[k]) - tris.radius[k] >= best) continue;
    const uint32_t t = tris.ids[k];
    const auto& tr = part.mesh.triangles[t];
    const Vec3 q = closest_on_triangle(x, part.mesh.vertices[tr[0]],
                                       part.mesh.vertices[tr[1]],
                                       part.mesh.vertices[tr[2]]);
    const double d = norm(x - q);
    if (d < best) {
      best = d;
      sign = dot(x - q, part.mesh.triangle_normal(t)) >= 0 ? 1.0 : -1.0;
    }
  }
  return sign * best;
}

/// Distance from `x` to the box `b` (0 inside).
double box_distance(const BBox& b, const Vec3& x) {
  const double dx = std::max({b.lo.x - x.x, 0.0, x.x - b.hi.x});
  const double dy = std::max({b.lo.y - x.y, 0.0, x.y - b.hi.y});
  const double dz = std::max({b.lo.z - x.z, 0.0, x.z - b.hi.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

double local_depth(const PartData& part, FaceId id) {
  const double none = std::numeric_limits<double>::infinity();
  const FaceGraph& g = part.graph;
  if (id <= 0 || static_cast<size_t>(id) > part.faces.size() ||
      static_cast<size_t>(id) >= g.incident.size())
    return none;
  const FaceData& face = part.faces[static_cast<size_t>(id - 1)];
  if (face.triangles.empty()) return none;
  std::set<VertexId> own_vertices;
  for (uint32_t e : g.incident[id]) {
    own_vertices.insert(g.edges[e].v1);
    own_vertices.insert(g.edges[e].v2);
  }
  // Heights below this are the face's own level (a neighbour's edge that
  // lies in its plane), not a feature.
  const double level = 1e-7 * part.scale();
  double depth = none;
  std::set<uint32_t> seen;
  const FaceTriangles tris = triangles_of(part, face);
  // The box of the face's mesh: heights are measured from the mesh.
  BBox box;
  for (uint32_t t : tris.ids)
    for (uint32_t v : part.mesh.triangles[t]) box.add(part.mesh.vertices[v]);
  for (FaceId next : g.neighbours(id)) {
    if (next == id || static_cast<size_t>(next) >= g.incident.size()) continue;
    for (uint32_t e : g.incident[next]) {
      const GraphEdge& far = g.edges[e];
      if (far.face_a == id || far.face_b == id || !seen.insert(e).second ||
          own_vertices.count(far.v1) || own_vertices.count(far.v2))
        continue;
      // Lines come as their two ends: the middle of a flat over a neck is
      // where it comes nearest.
      const std::vector<Vec3>& pl = far.polyline;
      const int split = pl.size() == 2 ? 16 : 1;
      for (size_t k = 0; k + 1 < pl.size() || (k == 0 && pl.size() == 1); ++k) {
        for (int s = 0; s <= split; ++s) {
          if (pl.size() == 1 && s > 0) break;
          const Vec3 x = pl.size() == 1 ? pl[0]
                                        : pl[k] + (pl[k + 1] - pl[k]) *
                                                      (double(s) / split);
          // No point farther from the face than the depth so far can lower
          // it.
          if (box_distance(box, x) >= depth) continue;
          const double h = height_above(part, tris, x);
          if (h > level) depth = std::min(depth, h);
        }
      }
    }
  }
  return depth;
}

}  // namespace demold
