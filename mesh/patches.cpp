// Smooth patches of a mesh: region growing from the lowest unassigned
// triangle over every edge whose dihedral angle (between the two facet
// normals) is at most the threshold. A patch is a face of the part: a B-rep
// face's facets meet at a few degrees, its sharp edges at tens.
// Degenerate triangles (no normal) join a neighbour's patch but do not carry
// it further, so that a sliver cannot bridge two faces.
#include <cmath>
#include <vector>

#include "mesh/mesh_detail.hpp"

namespace demold::mesh_detail {

std::vector<int32_t> grow_patches(const TriMesh& mesh, double max_angle_deg,
                                  int32_t& patch_count) {
  const size_t n = mesh.n_faces();
  const double cos_max = std::cos(max_angle_deg * M_PI / 180.0);
  std::vector<Vec3> normal(n);
  for (auto f : mesh.faces()) {
    const auto [a, b, c] = facet_corners(mesh, f);
    normal[f.idx()] = normalized(cross(b - a, c - a));
  }
  auto degenerate = [&](int f) { return norm(normal[f]) < 0.5; };
  std::vector<int32_t> patch(n, 0);
  patch_count = 0;
  std::vector<int> stack;
  for (int pass = 0; pass < 2; ++pass) {
    for (auto seed : mesh.faces()) {
      // First pass: seeds with a normal; second: degenerate triangles no
      // patch reached, each on its own.
      if (patch[seed.idx()] || (pass == 0 && degenerate(seed.idx()))) continue;
      const int32_t id = ++patch_count;
      patch[seed.idx()] = id;
      stack.assign(1, seed.idx());
      while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        if (degenerate(f)) continue;
        for (auto h : mesh.fh_range(mesh.face_handle(f))) {
          const auto g = mesh.opposite_face_handle(h);
          if (!g.is_valid() || patch[g.idx()]) continue;
          if (!degenerate(g.idx()) && dot(normal[f], normal[g.idx()]) < cos_max)
            continue;
          patch[g.idx()] = id;
          stack.push_back(g.idx());
        }
      }
    }
  }
  return patch;
}

}  // namespace demold::mesh_detail
