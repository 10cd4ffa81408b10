#include "inaccessible_type.hpp"

#include <algorithm>
#include <limits>

#include "demold/rays.hpp"

namespace demold {
namespace {

struct Interval {
  double lo, hi;  // along the sweep direction, absolute coordinate
};

// Free intervals along one ray, from its origin (inside free space) onward:
// the first starts at the origin, the last runs to infinity if the ray
// escapes. Entering and leaving material is read from the facet normal, so a
// doubled hit on a shared edge does not flip the state.
std::vector<Interval> free_intervals(const RayScene& scene,
                                     const TaggedMesh& mesh, const Vec3& o,
                                     const Vec3& dir, const SweepParams& p) {
  const double base = dot(o, dir);
  std::vector<Interval> out;
  const double inf = std::numeric_limits<double>::infinity();
  bool in_material = false;
  double free_from = 0;
  float t_near = 0;
  for (int layer = 0; layer < p.max_layers; ++layer) {
    Ray r{o, dir};
    r.t_near = t_near;
    const RayHit h = scene.intersect(r);
    if (!h.hit()) break;
    const bool entering = dot(mesh.triangle_normal(h.triangle), dir) < 0;
    if (entering && !in_material) {
      out.push_back({base + free_from, base + h.t});
      in_material = true;
    } else if (!entering && in_material) {
      free_from = h.t;
      in_material = false;
    }
    t_near = h.t + static_cast<float>(p.step);
  }
  if (!in_material) out.push_back({base + free_from, inf});
  // A column cut short by max_layers ends in material: no path to infinity.
  return out;
}

}  // namespace

int inaccessible_type(const RayScene& scene, const TaggedMesh& mesh,
                      const std::vector<SweepColumn>& all_columns,
                      const SweepParams& p) {
  if (all_columns.empty()) return 1;
  std::vector<SweepColumn> columns;
  const size_t stride =
      (all_columns.size() + p.max_columns - 1) / p.max_columns;
  for (size_t i = 0; i < all_columns.size(); i += std::max<size_t>(1, stride))
    columns.push_back(all_columns[i]);
  const size_t n = columns.size();
  const Vec3 d = p.direction;

  // Per column: free intervals sorted along d. Which interval holds the
  // origin ("start"), and whether the first/last reach -inf/+inf.
  std::vector<std::vector<Interval>> iv(n);
  std::vector<size_t> start(n);
  for (size_t c = 0; c < n; ++c) {
    std::vector<Interval> up = free_intervals(scene, mesh, columns[c].origin, d, p);
    if (p.two_sided) {
      std::vector<Interval> down =
          free_intervals(scene, mesh, columns[c].origin, -d, p);
      // Down-ray coordinates are along -d: negate and merge the shared first
      // interval (both start at the origin).
      std::vector<Interval> col;
      for (size_t k = down.size(); k-- > 1;)
        col.push_back({-down[k].hi, -down[k].lo});
      col.push_back({-down[0].hi, up[0].hi});
      start[c] = col.size() - 1;
      for (size_t k = 1; k < up.size(); ++k) col.push_back(up[k]);
      iv[c] = std::move(col);
    } else {
      start[c] = 0;
      iv[c] = std::move(up);
    }
  }

  // Lateral neighbours: nearest columns in the plane across d.
  const Vec3 helper = std::abs(d.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = normalized(cross(d, helper)), e2 = cross(d, e1);
  std::vector<std::pair<double, double>> q(n);
  for (size_t c = 0; c < n; ++c)
    q[c] = {dot(columns[c].origin, e1), dot(columns[c].origin, e2)};
  std::vector<std::vector<uint32_t>> nbr(n);
  const size_t k = std::min<size_t>(p.neighbours, n - 1);
  std::vector<std::pair<double, uint32_t>> dist(n);
  for (size_t a = 0; a < n && k > 0; ++a) {
    for (size_t b = 0; b < n; ++b) {
      const double dx = q[a].first - q[b].first, dy = q[a].second - q[b].second;
      dist[b] = {b == a ? std::numeric_limits<double>::max() : dx * dx + dy * dy,
                 static_cast<uint32_t>(b)};
    }
    std::nth_element(dist.begin(), dist.begin() + static_cast<long>(k),
                     dist.end());
    for (size_t j = 0; j < k; ++j) {
      nbr[a].push_back(dist[j].second);
      nbr[dist[j].second].push_back(static_cast<uint32_t>(a));
    }
  }

  // Flood the free space from the intervals touching the face.
  std::vector<std::vector<char>> seen(n);
  for (size_t c = 0; c < n; ++c) seen[c].assign(iv[c].size(), 0);
  std::vector<std::pair<uint32_t, uint32_t>> stack;
  for (size_t c = 0; c < n; ++c) {
    seen[c][start[c]] = 1;
    stack.push_back({static_cast<uint32_t>(c), static_cast<uint32_t>(start[c])});
  }
  bool reached_top = false, reached_bottom = false;
  const double inf = std::numeric_limits<double>::infinity();
  while (!stack.empty()) {
    const auto [c, i] = stack.back();
    stack.pop_back();
    const Interval& a = iv[c][i];
    if (a.hi == inf) reached_top = true;
    if (a.lo == -inf) reached_bottom = true;
    for (uint32_t o : nbr[c])
      for (uint32_t j = 0; j < iv[o].size(); ++j) {
        if (seen[o][j]) continue;
        const Interval& b = iv[o][j];
        if (std::min(a.hi, b.hi) - std::max(a.lo, b.lo) > p.overlap) {
          seen[o][j] = 1;
          stack.push_back({o, j});
        }
      }
  }
  // Several bodies in Bswept − O (Eq. 2) if the face's free space misses an
  // end of the sweep.
  const bool split = !reached_top || (p.two_sided && !reached_bottom);
  return split ? 1 : 2;
}

}  // namespace demold
