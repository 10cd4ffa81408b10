// Dual faces split at their silhouettes (paper §3.1, Fig. 3): each face's
// triangles are labelled by the orientation of the exact normal at their
// centroid, and connected triangles of one label form a region.
#include <numeric>

#include "demold/accessibility.hpp"

namespace demold {
namespace {

Orientation orientation_of(double cos_angle, double sin_band) {
  if (cos_angle > sin_band) return Orientation::kPositive;
  if (cos_angle < -sin_band) return Orientation::kNegative;
  return Orientation::kPerpendicular;
}

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) {
    std::iota(parent.begin(), parent.end(), 0u);
  }
  uint32_t find(uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

}  // namespace

std::vector<std::vector<RegionAccess>> split_regions(
    const PartData& part, const Vec3& direction, const AccessParams& params) {
  const double sin_band =
      std::sin(params.perpendicular_band_deg * M_PI / 180.0);
  std::vector<std::vector<RegionAccess>> out(part.faces.size());
  for (size_t fi = 0; fi < part.faces.size(); ++fi) {
    const FaceData& face = part.faces[fi];
    const size_t n = face.triangles.size();
    if (n == 0) continue;
    std::vector<Orientation> label(n);
    double mesh_area = 0;
    for (size_t k = 0; k < n; ++k) {
      const Vec3 nrm = exact_normal_at(part.mesh, face, k);
      label[k] = orientation_of(dot(nrm, direction), sin_band);
      mesh_area += part.mesh.triangle_area(face.triangles[k]);
    }
    // Triangles of one face share vertex indices (one Poly_Triangulation per
    // face), so connectivity through a shared vertex of the same label is
    // enough; regions meeting only at a vertex merge, which is harmless.
    UnionFind uf(n);
    std::vector<std::vector<uint32_t>> at_vertex;
    std::vector<std::pair<uint32_t, uint32_t>> vt;  // (vertex, local tri)
    vt.reserve(3 * n);
    for (size_t k = 0; k < n; ++k)
      for (uint32_t v : part.mesh.triangles[face.triangles[k]])
        vt.emplace_back(v, static_cast<uint32_t>(k));
    std::sort(vt.begin(), vt.end());
    for (size_t i = 1; i < vt.size(); ++i)
      if (vt[i].first == vt[i - 1].first &&
          label[vt[i].second] == label[vt[i - 1].second])
        uf.unite(vt[i].second, vt[i - 1].second);
    std::vector<int> region_of_root(n, -1);
    const double scale = mesh_area > 0 ? face.area / mesh_area : 1.0;
    for (size_t k = 0; k < n; ++k) {
      const uint32_t root = uf.find(static_cast<uint32_t>(k));
      if (region_of_root[root] < 0) {
        region_of_root[root] = static_cast<int>(out[fi].size());
        RegionAccess r;
        r.orientation = label[k];
        out[fi].push_back(r);
      }
      RegionAccess& r = out[fi][region_of_root[root]];
      r.triangles.push_back(face.triangles[k]);
      r.area += part.mesh.triangle_area(face.triangles[k]) * scale;
    }
  }
  return out;
}

}  // namespace demold
