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

/// A face's triangles as bounding spheres, to skip the far ones, sorted
/// by their centres' x: a search scans outward from the query's x and stops
/// where |dx| less the largest radius exceeds the nearest distance found,
/// which no farther triangle can beat (a large mesh patch has 10^6).
struct FaceTriangles {
  std::vector<uint32_t> ids;
  std::vector<Vec3> centre;
  std::vector<double> radius;
  std::vector<size_t> rank;  ///< place in the face's own triangle order
  double max_radius = 0;
};

FaceTriangles triangles_of(const PartData& part, const FaceData& face) {
  std::vector<uint32_t> ids;
  for (uint32_t t : face.triangles)
    if (t < part.mesh.triangle_count()) ids.push_back(t);
  std::vector<Vec3> centres(ids.size());
  for (size_t k = 0; k < ids.size(); ++k)
    centres[k] = part.mesh.triangle_centroid(ids[k]);
  std::vector<size_t> order(ids.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return centres[a].x < centres[b].x;
  });
  FaceTriangles out;
  for (size_t k : order) {
    const uint32_t t = ids[k];
    const Vec3& c = centres[k];
    double r = 0;
    for (uint32_t v : part.mesh.triangles[t])
      r = std::max(r, norm(part.mesh.vertices[v] - c));
    out.ids.push_back(t);
    out.centre.push_back(c);
    out.radius.push_back(r);
    out.rank.push_back(k);
    out.max_radius = std::max(out.max_radius, r);
  }
  return out;
}

/// Height of `x` above the face's mesh: along the normal of the triangle
/// nearest it, from its nearest point (positive on the outward side). Over
/// the face that is the distance; beyond its edge it is how far `x` rises
/// above the face's tangent plane, not how far away it lies: a neighbour
/// that continues a wall leaning out by 0.12 degree rises 0.01 mm over 5 mm
/// (wall_over_leaning_face_*, tests/hybrid/test_local_depth.cpp).
double height_above(const PartData& part, const FaceTriangles& tris,
                    const Vec3& x) {
  double best = std::numeric_limits<double>::infinity();
  double height = std::numeric_limits<double>::infinity();
  size_t best_rank = std::numeric_limits<size_t>::max();
  const size_t n = tris.ids.size();
  // Outward from x's place in the order: below it (lo) and above it (hi).
  size_t hi = static_cast<size_t>(
      std::lower_bound(tris.centre.begin(), tris.centre.end(), x,
                       [](const Vec3& c, const Vec3& p) { return c.x < p.x; }) -
      tris.centre.begin());
  size_t lo = hi;  // the next below is lo - 1
  while (lo > 0 || hi < n) {
    const double gap_lo = lo > 0 ? x.x - tris.centre[lo - 1].x
                                 : std::numeric_limits<double>::infinity();
    const double gap_hi = hi < n ? tris.centre[hi].x - x.x
                                 : std::numeric_limits<double>::infinity();
    const bool take_lo = gap_lo <= gap_hi;
    // Strict: a triangle as near as the best is still looked at, so that
    // ties go to the first in the face's order, whatever the scan's order.
    if (std::min(gap_lo, gap_hi) - tris.max_radius > best) break;
    const size_t k = take_lo ? --lo : hi++;
    if (norm(x - tris.centre[k]) - tris.radius[k] > best) continue;
    const uint32_t t = tris.ids[k];
    const auto& tr = part.mesh.triangles[t];
    const Vec3 q = closest_on_triangle(x, part.mesh.vertices[tr[0]],
                                       part.mesh.vertices[tr[1]],
                                       part.mesh.vertices[tr[2]]);
    const double d = norm(x - q);
    if (d < best || (d == best && tris.rank[k] < best_rank)) {
      best = d;
      best_rank = tris.rank[k];
      height = dot(x - q, part.mesh.triangle_normal(t));
    }
  }
  return height;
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
          const double h = height_above(part, tris, x);
          if (h > level) depth = std::min(depth, h);
        }
      }
    }
  }
  return depth;
}

}  // namespace demold
