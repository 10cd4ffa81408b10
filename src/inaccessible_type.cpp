#include "inaccessible_type.hpp"

#include <algorithm>
#include <cmath>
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

// Symmetric k-nearest-neighbour links between 2D points, through a uniform
// grid of about two points a cell (points across a perpendicular face's
// sweep fall on a line; the grid copes, its cells then being long thin).
std::vector<std::vector<uint32_t>> nearest_neighbours(
    const std::vector<std::pair<double, double>>& q, size_t k) {
  const size_t n = q.size();
  std::vector<std::vector<uint32_t>> nbr(n);
  if (k == 0) return nbr;
  double x0 = q[0].first, x1 = x0, y0 = q[0].second, y1 = y0;
  for (const auto& [x, y] : q) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  const double w = std::max(x1 - x0, 1e-12), h = std::max(y1 - y0, 1e-12);
  const double cells = std::max(1.0, n / 2.0);
  // Cells of aspect matching the extent, about `cells` of them.
  int gx = std::max(1, static_cast<int>(std::sqrt(cells * w / h)));
  int gy = std::max(1, static_cast<int>(cells / gx));
  gx = std::min(gx, static_cast<int>(n));
  gy = std::min(gy, static_cast<int>(n));
  auto cell_of = [&](size_t i) {
    const int cx =
        std::min(gx - 1, static_cast<int>((q[i].first - x0) / w * gx));
    const int cy =
        std::min(gy - 1, static_cast<int>((q[i].second - y0) / h * gy));
    return std::make_pair(cx, cy);
  };
  std::vector<std::vector<uint32_t>> grid(static_cast<size_t>(gx) * gy);
  for (size_t i = 0; i < n; ++i) {
    const auto [cx, cy] = cell_of(i);
    grid[static_cast<size_t>(cy) * gx + cx].push_back(static_cast<uint32_t>(i));
  }
  // Only split axes bound the distance to points beyond a ring.
  const double inf = std::numeric_limits<double>::infinity();
  const double step = std::min(gx > 1 ? w / gx : inf, gy > 1 ? h / gy : inf);
  std::vector<std::pair<double, uint32_t>> cand;
  for (size_t a = 0; a < n; ++a) {
    const auto [cx, cy] = cell_of(a);
    cand.clear();
    for (int ring = 0;; ++ring) {
      // Add the cells on this ring.
      for (int dy = -ring; dy <= ring; ++dy)
        for (int dx = -ring; dx <= ring; ++dx) {
          if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
          const int x = cx + dx, y = cy + dy;
          if (x < 0 || y < 0 || x >= gx || y >= gy) continue;
          for (uint32_t b : grid[static_cast<size_t>(y) * gx + x]) {
            if (b == a) continue;
            const double ddx = q[a].first - q[b].first,
                         ddy = q[a].second - q[b].second;
            cand.push_back({ddx * ddx + ddy * ddy, b});
          }
        }
      // Points beyond this ring are at least `ring` cells away.
      const double reach = ring * step;
      if (cand.size() >= k) {
        std::nth_element(cand.begin(), cand.begin() + static_cast<long>(k - 1),
                         cand.end());
        if (cand[k - 1].first <= reach * reach) break;
      }
      if (ring > gx && ring > gy) break;
    }
    const size_t take = std::min(k, cand.size());
    std::partial_sort(cand.begin(), cand.begin() + static_cast<long>(take),
                      cand.end());
    for (size_t j = 0; j < take; ++j) {
      nbr[a].push_back(cand[j].second);
      nbr[cand[j].second].push_back(static_cast<uint32_t>(a));
    }
  }
  return nbr;
}

// Whether a ray across from column a to column b, at coordinate `z` along
// d, meets the part before b.
bool blocked_across(const RayScene& scene, const Vec3& a, const Vec3& b,
                    const Vec3& d, double z) {
  const Vec3 pa = a + d * (z - dot(a, d)), pb = b + d * (z - dot(b, d));
  const Vec3 across = pb - pa;
  const double length = norm(across);
  if (length <= 0) return false;
  Ray r{pa, across * (1 / length)};
  r.t_far = static_cast<float>(length);
  return scene.intersect(r).hit();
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
  size_t n = columns.size();
  const Vec3 d = p.direction;
  const double inf = std::numeric_limits<double>::infinity();

  // Per column: free intervals sorted along d. Which interval holds the
  // origin ("start"), and whether the first/last reach -inf/+inf.
  std::vector<std::vector<Interval>> iv(n);
  std::vector<size_t> start(n);
  for (size_t c = 0; c < n; ++c) {
    std::vector<Interval> up =
        free_intervals(scene, mesh, columns[c].origin, d, p);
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
  // The face is fully inaccessible: a column that runs straight out of the
  // sweep is one whose sample the class did not count (a wire sample off
  // the face's edge, a sample held back), and no path of the face's own
  // free space. Linked in, it made the face type 2: over 54 exact reference
  // runs, exact found type 1 on 295 of the 309 positive and negative faces the
  // rays called type 2.
  {
    size_t kept = 0;
    for (size_t c = 0; c < n; ++c) {
      const Interval& a = iv[c][start[c]];
      if (a.hi == inf || (p.two_sided && a.lo == -inf)) continue;
      if (kept != c) {
        columns[kept] = columns[c];
        iv[kept] = std::move(iv[c]);
        start[kept] = start[c];
      }
      ++kept;
    }
    if (kept == 0) return 2;  // every column runs out: not cut off
    n = kept;
    columns.resize(n);
    iv.resize(n);
    start.resize(n);
  }

  // Lateral neighbours: nearest columns in the plane across d.
  const Vec3 helper = std::abs(d.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = normalized(cross(d, helper)), e2 = cross(d, e1);
  std::vector<std::pair<double, double>> q(n);
  for (size_t c = 0; c < n; ++c)
    q[c] = {dot(columns[c].origin, e1), dot(columns[c].origin, e2)};
  const std::vector<std::vector<uint32_t>> nbr =
      nearest_neighbours(q, std::min<size_t>(p.neighbours, n - 1));

  // Flood the free space from the intervals touching the face.
  std::vector<std::vector<char>> seen(n);
  for (size_t c = 0; c < n; ++c) seen[c].assign(iv[c].size(), 0);
  std::vector<std::pair<uint32_t, uint32_t>> stack;
  for (size_t c = 0; c < n; ++c) {
    seen[c][start[c]] = 1;
    stack.push_back(
        {static_cast<uint32_t>(c), static_cast<uint32_t>(start[c])});
  }
  bool reached_top = false, reached_bottom = false;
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
        const double lo = std::max(a.lo, b.lo), hi = std::min(a.hi, b.hi);
        if (hi - lo <= p.overlap) continue;
        // Past the face's own free space (an interval beyond material),
        // a wall along d between the columns, which no column's ray sees,
        // may part them: a ray across, at mid-overlap, must be free.
        if ((i != start[c] || j != start[o]) && p.lateral_check &&
            blocked_across(scene, columns[c].origin, columns[o].origin, d,
                           hi == inf    ? lo + 2 * p.overlap
                           : lo == -inf ? hi - 2 * p.overlap
                                        : 0.5 * (lo + hi)))
          continue;
        seen[o][j] = 1;
        stack.push_back({o, j});
      }
  }
  // Several bodies in Bswept − O (Eq. 2) if the face's free space misses an
  // end of the sweep.
  const bool split = !reached_top || (p.two_sided && !reached_bottom);
  return split ? 1 : 2;
}

}  // namespace demold
