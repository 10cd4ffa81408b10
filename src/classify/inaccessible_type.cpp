#include "inaccessible_type.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "demold/rays.hpp"

namespace demold {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
  double lo, hi;  // along the tracer's direction, absolute coordinate
};

// One column's ray through the layers of material, one hit at a time, and
// the free intervals it found so far: the first starts at the origin (in
// free space), the last runs to infinity if the ray escapes. Entering and
// leaving material is read from the facet normal, so a doubled hit on a
// shared edge does not flip the state. Traced only as far as the flood
// needs (most sweeps of a fully inaccessible face are settled by the first
// layer), the intervals are those of a trace through every layer.
struct Tracer {
  Vec3 origin, dir;
  double base = 0;  // dot(origin, dir)
  double step = 0;  // how far past a hit the next ray starts
  int max_layers = 0;
  float t_near = 0;
  double free_from = 0;
  bool in_material = false;
  bool done = false;
  int layers = 0;
  std::vector<Interval> out;

  Tracer(const Vec3& o, const Vec3& d, const SweepParams& p)
      : origin(o),
        dir(d),
        base(dot(o, d)),
        step(p.step),
        max_layers(p.max_layers) {
    if (max_layers <= 0) finish();
  }

  Ray next_ray() const {
    Ray r{origin, dir};
    r.t_near = t_near;
    return r;
  }

  void advance(const RayHit& h, const TaggedMesh& mesh) {
    if (!h.hit()) {
      finish();
      return;
    }
    const bool entering = dot(mesh.triangle_normal(h.triangle), dir) < 0;
    if (entering && !in_material) {
      out.push_back({base + free_from, base + h.t});
      in_material = true;
    } else if (!entering && in_material) {
      free_from = h.t;
      in_material = false;
    }
    t_near = h.t + static_cast<float>(step);
    ++layers;
    // Cut short by max_layers in material, the column has no known path to
    // infinity. In free space it is traced on to the next material it
    // enters: an interval cut short there, taken as escaping, lets the flood
    // out through a ray along a row of many pins, and a type 1 face comes
    // out type 2.
    if (layers >= max_layers && in_material) done = true;
    if (layers >= 2 * max_layers) cut_short();
  }

  // The ray escaped: the last free interval runs to infinity.
  void finish() {
    if (!in_material) out.push_back({base + free_from, kInf});
    done = true;
  }

  // Past every limit, still in free space (hits that enter nothing): the
  // last interval ends where the trace stopped.
  void cut_short() {
    if (!in_material) out.push_back({base + free_from, base + t_near});
    done = true;
  }

  // Whether every interval that starts before coordinate `upto` is known.
  bool known_to(double upto) const {
    return done || (in_material && base + t_near >= upto);
  }

  // Traces on, one ray at a time, until known_to(upto).
  void extend(const RayScene& scene, const TaggedMesh& mesh, double upto) {
    while (!known_to(upto)) advance(scene.intersect(next_ray()), mesh);
  }
};

// Traces every tracer in `tracers` until its first interval is known: one
// bundle of rays per layer, all at once.
void trace_first_intervals(const RayScene& scene, const TaggedMesh& mesh,
                           std::vector<Tracer>& tracers) {
  std::vector<size_t> active, next;
  for (size_t i = 0; i < tracers.size(); ++i)
    if (tracers[i].out.empty()) active.push_back(i);
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  while (!active.empty()) {
    rays.clear();
    for (size_t i : active) rays.push_back(tracers[i].next_ray());
    scene.intersect(rays, hits);
    next.clear();
    for (size_t k = 0; k < active.size(); ++k) {
      Tracer& t = tracers[active[k]];
      t.advance(hits[k], mesh);
      if (t.out.empty()) next.push_back(active[k]);
    }
    active.swap(next);
  }
}

// The columns a job uses: evenly thinned to max_columns.
std::vector<SweepColumn> thinned(const std::vector<SweepColumn>& all,
                                 int max_columns) {
  std::vector<SweepColumn> columns;
  const size_t cap = static_cast<size_t>(std::max(1, max_columns));
  const size_t stride = std::max<size_t>(1, (all.size() + cap - 1) / cap);
  for (size_t i = 0; i < all.size(); i += stride) columns.push_back(all[i]);
  return columns;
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

// One sweep's columns, each an up tracer (along d) and, for a two-sided
// sweep, a down one (along -d). An interval is named by its column, side
// (0 up, 1 down) and index on that side; the start, (c, 0, 0), holds the
// origin (for a two-sided sweep, the first intervals of both sides merged).
class Sweep {
 public:
  Sweep(const RayScene& scene, const TaggedMesh& mesh,
        std::vector<SweepColumn> columns, Tracer* up, Tracer* down,
        const SweepParams& p)
      : scene_(scene), mesh_(mesh), p_(p), columns_(std::move(columns)) {
    const size_t n = columns_.size();
    for (size_t c = 0; c < n; ++c)
      sides_.push_back({&up[c], p.two_sided ? &down[c] : nullptr});
  }

  int type() {
    size_t n = columns_.size();
    if (n == 0) return 0;
    // The face is fully inaccessible: a column that runs straight out of
    // the sweep is one whose sample the class did not count (a wire sample
    // off the face's edge, a sample held back), and no path of the face's
    // own free space. Linked in, it makes a type 1 face type 2
    // (tests/classify/test_inaccessible_type.cpp,
    // AColumnThatRunsOutIsNoPathOfTheFace).
    size_t kept = 0;
    for (size_t c = 0; c < n; ++c) {
      const Interval a = start(c);
      if (a.hi == kInf || (p_.two_sided && a.lo == -kInf)) continue;
      columns_[kept] = columns_[c];
      sides_[kept] = sides_[c];
      ++kept;
    }
    // Every column runs out: none is a path of the face's free space, and
    // the sweep says nothing of the type. That is the case of a dual face's
    // silhouette strip, whose few samples the rays find free, when hybrid's
    // lines block every free sample of a partial face (type_if_blocked).
    // Taken as type 2, it made 21 of 22 such faces over the 54 reference
    // runs type 2, each then sent to the sweeps for Eq. 2, and exact found
    // all 21 type 1.
    if (kept == 0) return 0;
    n = kept;
    columns_.resize(n);
    sides_.resize(n);

    // Lateral neighbours: nearest columns in the plane across d.
    const Vec3 d = p_.direction;
    const auto [e1, e2] = axes_across(d);
    std::vector<std::pair<double, double>> q(n);
    for (size_t c = 0; c < n; ++c)
      q[c] = {dot(columns_[c].origin, e1), dot(columns_[c].origin, e2)};
    const std::vector<std::vector<uint32_t>> nbr =
        nearest_neighbours(q, std::min<size_t>(p_.neighbours, n - 1));

    // Flood the free space from the intervals touching the face.
    seen_.assign(n, {});
    std::vector<Node> stack;
    for (size_t c = 0; c < n; ++c) {
      mark({static_cast<uint32_t>(c), 0, 0});
      stack.push_back({static_cast<uint32_t>(c), 0, 0});
    }
    bool reached_top = false, reached_bottom = false;
    while (!stack.empty()) {
      const Node at = stack.back();
      stack.pop_back();
      const Interval a = interval(at);
      if (a.hi == kInf) reached_top = true;
      if (a.lo == -kInf) reached_bottom = true;
      // Settled: the face's free space reaches both ends.
      if (reached_top && (reached_bottom || !p_.two_sided)) return 2;
      for (uint32_t o : nbr[at.column]) {
        // Every interval of column o that can overlap a, traced.
        sides_[o][0]->extend(scene_, mesh_, a.hi);
        if (p_.two_sided) sides_[o][1]->extend(scene_, mesh_, -a.lo);
        for (uint8_t side = 0; side < (p_.two_sided ? 2 : 1); ++side) {
          auto visit = [&](uint32_t k) {
            const Node other{o, side, k};
            if (seen(other)) return;
            const Interval b = interval(other);
            const double lo = std::max(a.lo, b.lo), hi = std::min(a.hi, b.hi);
            if (hi - lo <= p_.overlap) return;
            // Past the face's own free space (an interval beyond material),
            // a wall along d between the columns, which no column's ray
            // sees, may part them: a ray across, at mid-overlap, must be
            // free.
            if ((at.index != 0 || k != 0) && p_.lateral_check &&
                blocked_across(scene_, columns_[at.column].origin,
                               columns_[o].origin, d,
                               hi == kInf    ? lo + 2 * p_.overlap
                               : lo == -kInf ? hi - 2 * p_.overlap
                                             : 0.5 * (lo + hi)))
              return;
            mark(other);
            stack.push_back(other);
          };
          if (side == 0) visit(0);  // the start
          // Past the start, a side's intervals run away from the face (up
          // along d, down against it, each in its own coordinate): those
          // that can overlap a run from the first that ends past it (by
          // bisection) to the last that starts before its other end.
          const std::vector<Interval>& out = sides_[o][side]->out;
          const double near = side == 0 ? a.lo : -a.hi;
          const double far = side == 0 ? a.hi : -a.lo;
          auto k = std::partition_point(
              out.begin() + 1, out.end(),
              [&](const Interval& i) { return i.hi <= near; });
          for (; k != out.end() && k->lo < far; ++k)
            visit(static_cast<uint32_t>(k - out.begin()));
        }
      }
    }
    // Several bodies in Bswept − O (Eq. 2) if the face's free space misses
    // an end of the sweep.
    const bool split = !reached_top || (p_.two_sided && !reached_bottom);
    return split ? 1 : 2;
  }

 private:
  struct Node {
    uint32_t column;
    uint8_t side;    // 0 up, 1 down
    uint32_t index;  // on that side; (0, 0) is the start
  };

  // The start interval of column c, along d.
  Interval start(size_t c) const {
    const Interval up = sides_[c][0]->out[0];
    if (!p_.two_sided) return up;
    return {-sides_[c][1]->out[0].hi, up.hi};
  }

  // An interval along d.
  Interval interval(const Node& n) const {
    if (n.index == 0) return start(n.column);
    const Interval& i = sides_[n.column][n.side]->out[n.index];
    return n.side == 0 ? i : Interval{-i.hi, -i.lo};
  }

  std::vector<char>& seen_side(const Node& n) {
    return seen_[n.column][n.side];
  }
  bool seen(const Node& n) {
    const std::vector<char>& s = seen_side(n);
    return n.index < s.size() && s[n.index];
  }
  void mark(const Node& n) {
    std::vector<char>& s = seen_side(n);
    if (s.size() <= n.index) s.resize(n.index + 1, 0);
    s[n.index] = 1;
  }

  const RayScene& scene_;
  const TaggedMesh& mesh_;
  const SweepParams& p_;
  std::vector<SweepColumn> columns_;
  std::vector<std::array<Tracer*, 2>> sides_;
  std::vector<std::array<std::vector<char>, 2>> seen_;
};

}  // namespace

void keep_columns_over_face(const RayScene& scene,
                            std::vector<SweepColumn>& columns,
                            const Vec3& direction, FaceId face) {
  std::vector<Ray> back;
  back.reserve(columns.size());
  for (const SweepColumn& c : columns) back.push_back({c.origin, -direction});
  std::vector<RayHit> hits;
  scene.intersect(back, hits);
  std::vector<SweepColumn> kept;
  for (size_t c = 0; c < columns.size(); ++c)
    if (hits[c].face == face) kept.push_back(columns[c]);
  if (!kept.empty()) columns = std::move(kept);
}

void inset_wire_columns(std::vector<SweepColumn>& columns,
                        const std::vector<bool>& wire, const Vec3& direction,
                        double by) {
  const Vec3 d = normalized(direction);
  std::vector<Vec3> inner;
  for (size_t c = 0; c < columns.size(); ++c)
    if (!wire[c]) inner.push_back(columns[c].origin);
  if (inner.empty()) return;
  for (size_t c = 0; c < columns.size(); ++c) {
    if (!wire[c]) continue;
    const Vec3 o = columns[c].origin;
    double best = std::numeric_limits<double>::infinity();
    Vec3 toward{0, 0, 0};
    for (const Vec3& q : inner) {
      Vec3 v = q - o;
      v = v - d * dot(v, d);  // across d only
      const double len = std::sqrt(dot(v, v));
      if (len < best) {
        best = len;
        toward = v;
      }
    }
    if (best > 0)
      columns[c].origin = o + toward * (std::min(by, 0.5 * best) / best);
  }
}

// Through a uniform grid of about four points a cell (points across a
// perpendicular face's sweep fall on a line; the grid copes, its cells then
// being long thin). Exact: a point's rings of cells are searched until its
// k-th nearest is nearer than any cell farther out. With four points a
// cell the first ring mostly holds the k = 8 nearest, and each point keeps
// its k best so far in a small sorted array. (The search it replaced, two
// points a cell and an nth_element per ring, gave the same links in about
// twice the time; tests/classify/test_inaccessible_type.cpp,
// NearestNeighbours, pins the links.)
std::vector<std::vector<uint32_t>> nearest_neighbours(
    const std::vector<std::pair<double, double>>& q, size_t k) {
  const size_t n = q.size();
  std::vector<std::vector<uint32_t>> nbr(n);
  if (k == 0 || n < 2) return nbr;
  double x0 = q[0].first, x1 = x0, y0 = q[0].second, y1 = y0;
  for (const auto& [x, y] : q) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  const double w = std::max(x1 - x0, 1e-12), h = std::max(y1 - y0, 1e-12);
  const double cells = std::max(1.0, n / 4.0);
  // Cells of aspect matching the extent, about `cells` of them.
  int gx = std::max(1, static_cast<int>(std::sqrt(cells * w / h)));
  int gy = std::max(1, static_cast<int>(cells / gx));
  gx = std::min(gx, static_cast<int>(n));
  gy = std::min(gy, static_cast<int>(n));
  std::vector<uint32_t> cell(n);
  for (size_t i = 0; i < n; ++i) {
    const int cx =
        std::min(gx - 1, static_cast<int>((q[i].first - x0) / w * gx));
    const int cy =
        std::min(gy - 1, static_cast<int>((q[i].second - y0) / h * gy));
    cell[i] = static_cast<uint32_t>(cy) * gx + cx;
  }
  // The points of each cell, contiguous (counting sort).
  std::vector<uint32_t> begin(static_cast<size_t>(gx) * gy + 1, 0), points(n);
  for (size_t i = 0; i < n; ++i) ++begin[cell[i] + 1];
  for (size_t c = 1; c < begin.size(); ++c) begin[c] += begin[c - 1];
  {
    std::vector<uint32_t> at(begin.begin(), begin.end() - 1);
    for (size_t i = 0; i < n; ++i) points[at[cell[i]]++] = uint32_t(i);
  }
  for (auto& v : nbr) v.reserve(2 * k);
  // Only split axes bound the distance to points beyond a ring.
  const double inf = std::numeric_limits<double>::infinity();
  const double step = std::min(gx > 1 ? w / gx : inf, gy > 1 ? h / gy : inf);
  // The k best so far, ascending by (squared distance, index).
  std::vector<std::pair<double, uint32_t>> best(k);
  for (size_t a = 0; a < n; ++a) {
    const int cx = static_cast<int>(cell[a] % gx);
    const int cy = static_cast<int>(cell[a] / gx);
    size_t found = 0;
    for (int ring = 0;; ++ring) {
      for (int y = std::max(0, cy - ring); y <= std::min(gy - 1, cy + ring);
           ++y) {
        // On the ring's top and bottom rows every cell, else its two ends.
        const bool full = y == cy - ring || y == cy + ring;
        const int xstep = full || ring == 0 ? 1 : 2 * ring;
        for (int x = cx - ring; x <= cx + ring; x += xstep) {
          if (x < 0 || x >= gx) continue;
          const size_t c = static_cast<size_t>(y) * gx + x;
          for (uint32_t i = begin[c]; i < begin[c + 1]; ++i) {
            const uint32_t b = points[i];
            if (b == a) continue;
            const double ddx = q[a].first - q[b].first,
                         ddy = q[a].second - q[b].second;
            const std::pair<double, uint32_t> cand{ddx * ddx + ddy * ddy, b};
            if (found == k && !(cand < best[k - 1])) continue;
            size_t j = found < k ? found++ : k - 1;
            for (; j > 0 && cand < best[j - 1]; --j) best[j] = best[j - 1];
            best[j] = cand;
          }
        }
      }
      // Points beyond this ring are at least `ring` cells away.
      const double reach = ring * step;
      if (found == k && best[k - 1].first <= reach * reach) break;
      if (ring > gx && ring > gy) break;
    }
    for (size_t j = 0; j < found; ++j) {
      nbr[a].push_back(best[j].second);
      nbr[best[j].second].push_back(static_cast<uint32_t>(a));
    }
  }
  return nbr;
}

std::vector<int> inaccessible_types(const RayScene& scene,
                                    const TaggedMesh& mesh,
                                    const std::vector<SweepJob>& jobs) {
  // The first interval of every column, of every job, traced together.
  std::vector<std::vector<SweepColumn>> columns(jobs.size());
  std::vector<size_t> first(jobs.size() + 1, 0);
  std::vector<Tracer> tracers;
  size_t count = 0;
  for (const SweepJob& job : jobs)
    count += job.columns.size() * (job.params.two_sided ? 2 : 1);
  tracers.reserve(count);  // (at most: thinning drops some)
  for (size_t j = 0; j < jobs.size(); ++j) {
    const SweepParams& p = jobs[j].params;
    columns[j] = thinned(jobs[j].columns, p.max_columns);
    first[j] = tracers.size();
    for (const SweepColumn& c : columns[j])
      tracers.emplace_back(c.origin, p.direction, p);
    if (p.two_sided)
      for (const SweepColumn& c : columns[j])
        tracers.emplace_back(c.origin, -p.direction, p);
  }
  first[jobs.size()] = tracers.size();
  trace_first_intervals(scene, mesh, tracers);
  // The floods trace on, each in its own columns: in parallel.
  std::vector<int> types(jobs.size(), 1);
  tbb::parallel_for(size_t{0}, jobs.size(), [&](size_t j) {
    const SweepParams& p = jobs[j].params;
    Tracer* up = tracers.data() + first[j];
    Tracer* down = p.two_sided ? up + columns[j].size() : nullptr;
    Sweep sweep(scene, mesh, std::move(columns[j]), up, down, p);
    types[j] = sweep.type();
  });
  return types;
}

int inaccessible_type(const RayScene& scene, const TaggedMesh& mesh,
                      const std::vector<SweepColumn>& columns,
                      const SweepParams& params) {
  return inaccessible_types(scene, mesh, {SweepJob{columns, params}})[0];
}

}  // namespace demold
