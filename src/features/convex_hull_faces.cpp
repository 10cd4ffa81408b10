// Appendix A: the part faces shared by its convex hull. A face lies on the
// hull when, at points of its outer boundary (and, beyond the paper, at a
// few interior samples, so that curved faces are tested too), every vertex
// of the part is on or behind the face's tangent plane. The part's points
// are its B-rep vertices and a stride of its mesh vertices (edges of curved
// faces have few B-rep vertices).
#include <algorithm>

#include "features_internal.hpp"

namespace demold::features_detail {

std::vector<char> convex_hull_faces(const Context& ctx) {
  const PartData& part = ctx.part;
  const size_t n = part.faces.size();
  std::vector<char> hull(n, 0);
  std::vector<Vec3> points = part.vertex_points;
  const size_t mv = part.mesh.vertices.size();
  const size_t stride = std::max<size_t>(1, mv / 6000);
  for (size_t i = 0; i < mv; i += stride)
    points.push_back(part.mesh.vertices[i]);
  // Extreme points first: most faces fail on one of them at once.
  const Vec3 c = (part.bbox.lo + part.bbox.hi) * 0.5;
  std::sort(points.begin(), points.end(), [&](const Vec3& a, const Vec3& b) {
    return norm(a - c) > norm(b - c);
  });
  const double tol = std::max(ctx.params.hull_tolerance_relative * ctx.size,
                              2.0 * ctx.deflection);

  // Tangent planes to test, per face.
  std::vector<std::vector<std::pair<Vec3, Vec3>>> planes(n);
  for (const GraphEdge& e : part.graph.edges) {
    for (size_t k = 0; k < e.polyline.size(); ++k) {
      if (k < e.normals_a.size() && norm(e.normals_a[k]) > 0.5)
        planes[e.face_a - 1].push_back({e.polyline[k], e.normals_a[k]});
      if (k < e.normals_b.size() && norm(e.normals_b[k]) > 0.5)
        planes[e.face_b - 1].push_back({e.polyline[k], e.normals_b[k]});
    }
  }
  for (size_t f = 0; f < n; ++f) {
    const auto& samples = part.faces[f].samples;
    const size_t step = std::max<size_t>(1, samples.size() / 16);
    for (size_t i = 0; i < samples.size(); i += step)
      planes[f].push_back({samples[i].point, samples[i].normal});
  }
  for (size_t f = 0; f < n; ++f) {
    if (planes[f].empty()) continue;
    bool on = true;
    for (const auto& [p, nrm] : planes[f]) {
      for (const Vec3& q : points)
        if (dot(nrm, q - p) > tol) {
          on = false;
          break;
        }
      if (!on) break;
    }
    hull[f] = on;
  }
  return hull;
}

}  // namespace demold::features_detail
