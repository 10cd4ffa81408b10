// find_parting_line: the pieces where a face the core forms meets one the
// cavity forms (B-rep edges, whole or cut where a dual neighbour's n.d
// changes sign), the silhouettes of dual faces split between the halves
// (marched over the mesh), joined end to end into loops (docs/design/
// parting-line.md). Pinned by the plain box (one planar loop) and the
// stepped bottom (one loop, not planar) of datasets/parts_mold.cpp.
#include "demold/parting_line.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

namespace demold {
namespace {

struct Piece {
  EdgeId edge = 0;  ///< 0: a silhouette
  FaceId face = 0;  ///< the silhouette's face
  std::vector<Vec3> points;
  double length = 0;
  /// Points off the exact curve by up to a deflection (mesh silhouettes,
  /// cuts interpolated along an edge's polyline).
  bool approximate = false;
  double tolerance = 0;
  /// How far each end (front, back) may lie from the curve it meets: the
  /// polyline segment a cut falls in (its chord stands off the arc), else 0.
  double slack[2] = {0, 0};
};

double polyline_length(const std::vector<Vec3>& p) {
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i) l += norm(p[i] - p[i - 1]);
  return l;
}

/// The half of side `s` at a point with normal n (n.d for a split face).
int half_at(const FaceSide& s, double nd) {
  return s.split ? (nd >= 0 ? 1 : -1) : s.half;
}

/// Pieces of one graph edge: its runs where the faces on its two sides
/// belong to opposite halves.
void edge_pieces(const GraphEdge& e, const FaceSide& sa, const FaceSide& sb,
                 const Vec3& d, std::vector<Piece>& out) {
  const size_t n = e.polyline.size();
  if (n < 2) return;
  if ((!sa.split && sa.half == 0) || (!sb.split && sb.half == 0)) return;
  if (!sa.split && !sb.split && sa.half == sb.half) return;
  auto nd = [&](const std::vector<Vec3>& ns, size_t k) {
    return k < ns.size() ? dot(ns[k], d) : 0.0;
  };
  std::vector<double> fa(n), fb(n);
  std::vector<char> parting(n);
  for (size_t k = 0; k < n; ++k) {
    fa[k] = nd(e.normals_a, k);
    fb[k] = nd(e.normals_b, k);
    parting[k] = half_at(sa, fa[k]) * half_at(sb, fb[k]) == -1;
  }
  const double total = polyline_length(e.polyline);
  const double scale = e.length > 0 && total > 0 ? e.length / total : 1.0;
  // Where a split face's n.d crosses zero between points k and k + 1.
  auto cut = [&](size_t k) {
    double t = 0.5;
    const std::vector<double>& f =
        sa.split && half_at(sa, fa[k]) != half_at(sa, fa[k + 1]) ? fa : fb;
    if (f[k] != f[k + 1]) t = std::clamp(f[k] / (f[k] - f[k + 1]), 0.0, 1.0);
    return e.polyline[k] + (e.polyline[k + 1] - e.polyline[k]) * t;
  };
  Piece cur;
  bool open = false, whole = true;
  auto segment = [&](size_t k) {
    return norm(e.polyline[k + 1] - e.polyline[k]);
  };
  auto close = [&]() {
    if (open && cur.points.size() >= 2) {
      cur.edge = e.id;
      cur.length = polyline_length(cur.points) * scale;
      cur.approximate = !whole;
      cur.tolerance = e.tolerance;
      out.push_back(cur);
    }
    cur = Piece();
    open = false;
  };
  for (size_t k = 0; k < n; ++k) {
    if (parting[k]) {
      if (!open) {
        open = true;
        if (k > 0) {
          cur.points.push_back(cut(k - 1));
          cur.slack[0] = segment(k - 1);
          whole = false;
        }
      }
      cur.points.push_back(e.polyline[k]);
    } else if (open) {
      cur.points.push_back(cut(k - 1));
      cur.slack[1] = segment(k - 1);
      whole = false;
      close();
    }
  }
  close();
}

/// The silhouette of a split face on its mesh, by marching triangles: n.d
/// at each mesh vertex is the mean of the exact n.d at the centroids of its
/// triangles in the face; each triangle whose vertices take both signs holds
/// a segment between the zeros of n.d, interpolated along two of its edges.
/// Segments chain through the mesh edges they share.
void silhouette_pieces(const PartData& part, const FaceData& face,
                       const Vec3& d, std::vector<Piece>& out) {
  const TaggedMesh& mesh = part.mesh;
  const size_t nt = face.triangles.size();
  std::map<uint32_t, std::pair<double, int>> at_vertex;  // sum, count
  for (size_t k = 0; k < nt; ++k) {
    const double f = dot(exact_normal_at(mesh, face, k), d);
    for (uint32_t v : mesh.triangles[face.triangles[k]]) {
      at_vertex[v].first += f;
      ++at_vertex[v].second;
    }
  }
  auto fv = [&](uint32_t v) {
    const auto& [sum, count] = at_vertex[v];
    return sum / count;
  };
  using Key = std::pair<uint32_t, uint32_t>;
  auto key = [](uint32_t a, uint32_t b) {
    return Key{std::min(a, b), std::max(a, b)};
  };
  std::map<Key, Vec3> zero;  // where n.d crosses zero on a mesh edge
  std::map<Key, std::vector<Key>> next;
  for (size_t k = 0; k < nt; ++k) {
    const auto& tr = mesh.triangles[face.triangles[k]];
    std::vector<Key> crossing;
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = tr[i], b = tr[(i + 1) % 3];
      const double fa = fv(a), fb = fv(b);
      if ((fa >= 0) == (fb >= 0)) continue;
      const Key e = key(a, b);
      if (!zero.count(e)) {
        const double t = fa / (fa - fb);
        zero[e] = mesh.vertices[a] + (mesh.vertices[b] - mesh.vertices[a]) * t;
      }
      crossing.push_back(e);
    }
    if (crossing.size() != 2) continue;
    next[crossing[0]].push_back(crossing[1]);
    next[crossing[1]].push_back(crossing[0]);
  }
  std::map<std::pair<Key, Key>, bool> used;
  auto walk = [&](const Key& start) {
    Piece p;
    p.face = face.id;
    p.approximate = true;
    p.points.push_back(zero[start]);
    Key v = start;
    for (;;) {
      bool moved = false;
      for (const Key& w : next[v]) {
        const auto link = std::make_pair(std::min(v, w), std::max(v, w));
        if (used[link]) continue;
        used[link] = true;
        p.points.push_back(zero[w]);
        v = w;
        moved = true;
        break;
      }
      if (!moved || v == start) break;
    }
    if (p.points.size() >= 2) {
      p.length = polyline_length(p.points);
      out.push_back(std::move(p));
    }
  };
  for (const auto& [e, ws] : next)  // chains first, from their ends
    if (ws.size() == 1) walk(e);
  for (const auto& [e, ws] : next) walk(e);  // then closed curves
}

/// Plane through `pts` (least squares): whether every point lies within
/// `tol` of it, and the plane.
bool fit_plane(const std::vector<Vec3>& pts, double tol, const Vec3& d,
               Vec3& normal, double& offset) {
  if (pts.size() < 3) return false;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Vec3& p : pts) c += Eigen::Vector3d(p.x, p.y, p.z);
  c /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) {
    const Eigen::Vector3d q = Eigen::Vector3d(p.x, p.y, p.z) - c;
    cov += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d n = es.eigenvectors().col(0);
  normal = normalized(Vec3{n.x(), n.y(), n.z()});
  if (dot(normal, d) < 0) normal = -normal;
  const Vec3 centre{c.x(), c.y(), c.z()};
  offset = dot(normal, centre);
  for (const Vec3& p : pts)
    if (std::abs(dot(normal, p) - offset) > tol) return false;
  return true;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::vector<FaceSide> parting_sides(const AccessResult& access) {
  std::vector<FaceSide> out(access.faces.size());
  for (size_t i = 0; i < access.faces.size(); ++i) {
    const FaceAccess& f = access.faces[i];
    FaceSide& s = out[i];
    switch (f.element) {
      case Element::kCavity:
        s.half = 1;
        break;
      case Element::kCore:
        s.half = -1;
        break;
      case Element::kCoreCavity: {
        bool plus = false, minus = false;
        for (const RegionAccess& r : f.regions) {
          plus |= r.orientation == Orientation::kPositive &&
                  r.element == Element::kCavity;
          minus |= r.orientation == Orientation::kNegative &&
                   r.element == Element::kCore;
        }
        s.split = plus && minus;
        s.half = 1;
        break;
      }
      default:
        s.half = 0;
    }
  }
  return out;
}

PartingLine find_parting_line(const PartData& part, const AccessResult& access,
                              const PartingParams& params) {
  PartingLine line;
  const Vec3 d = normalized(access.direction);
  const std::vector<FaceSide> sides = parting_sides(access);
  if (sides.size() < part.faces.size()) return line;
  std::vector<Piece> pieces;
  for (const GraphEdge& e : part.graph.edges)
    edge_pieces(e, sides[e.face_a - 1], sides[e.face_b - 1], d, pieces);
  for (const FaceData& face : part.faces)
    if (sides[face.id - 1].split) silhouette_pieces(part, face, d, pieces);
  if (pieces.empty()) return line;

  // Ends within the join distance are one node.
  const double defl = part.deflection_or_default();
  const double join =
      std::max(params.join_deflections * defl, 1e-6 * part.scale());
  const size_t m = pieces.size();
  std::vector<Vec3> ends(2 * m);
  for (size_t i = 0; i < m; ++i) {
    ends[2 * i] = pieces[i].points.front();
    ends[2 * i + 1] = pieces[i].points.back();
  }
  std::vector<int> parent(2 * m);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<size_t> order(2 * m);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return ends[a].x < ends[b].x; });
  for (size_t a = 0; a < order.size(); ++a)
    for (size_t b = a + 1;
         b < order.size() && ends[order[b]].x - ends[order[a]].x <= join; ++b)
      if (norm(ends[order[a]] - ends[order[b]]) <= join)
        parent[find_root(parent, int(order[a]))] =
            find_root(parent, int(order[b]));
  // Then ends left alone (a node of one end) pair with the nearest other
  // such end within the slack of a cut: a chord of an edge's polyline
  // stands off the arc where a silhouette meets it.
  {
    std::map<int, std::vector<size_t>> members;
    for (size_t i = 0; i < 2 * m; ++i)
      members[find_root(parent, int(i))].push_back(i);
    std::vector<size_t> alone;
    for (const auto& [root, es] : members)
      if (es.size() == 1) alone.push_back(es[0]);
    std::vector<std::tuple<double, size_t, size_t>> pairs;
    for (size_t a = 0; a < alone.size(); ++a)
      for (size_t b = a + 1; b < alone.size(); ++b) {
        const size_t ea = alone[a], eb = alone[b];
        if (ea / 2 == eb / 2) continue;
        const double dist = norm(ends[ea] - ends[eb]);
        const double slack = std::max(
            {join, pieces[ea / 2].slack[ea % 2], pieces[eb / 2].slack[eb % 2]});
        if (dist <= slack) pairs.emplace_back(dist, ea, eb);
      }
    std::sort(pairs.begin(), pairs.end());
    std::vector<char> paired(2 * m, 0);
    for (const auto& [dist, ea, eb] : pairs) {
      if (paired[ea] || paired[eb]) continue;
      paired[ea] = paired[eb] = 1;
      parent[find_root(parent, int(ea))] = find_root(parent, int(eb));
    }
  }
  std::vector<int> node(2 * m);
  for (size_t i = 0; i < 2 * m; ++i) node[i] = find_root(parent, int(i));
  std::map<int, std::vector<size_t>> at_node;  // node -> piece ends
  for (size_t i = 0; i < 2 * m; ++i) at_node[node[i]].push_back(i);

  std::vector<char> used(m, 0);
  auto walk = [&](size_t first_end) {
    PartingLoop loop;
    std::vector<size_t> members;
    size_t end = first_end;  // entering piece end/2 through `end`
    const int start = node[end];
    for (;;) {
      const size_t p = end / 2;
      used[p] = 1;
      members.push_back(p);
      const Piece& pc = pieces[p];
      std::vector<Vec3> pts = pc.points;
      if (end % 2 == 1) std::reverse(pts.begin(), pts.end());
      loop.points.insert(loop.points.end(),
                         pts.begin() + (loop.points.empty() ? 0 : 1),
                         pts.end());
      const int here = node[end ^ 1];
      if (here == start) {
        loop.closed = true;
        break;
      }
      size_t next_end = SIZE_MAX;
      for (size_t e : at_node[here])
        if (!used[e / 2]) {
          next_end = e;
          break;
        }
      if (next_end == SIZE_MAX) break;
      end = next_end;
    }
    bool approximate = false;
    double tol = 0;
    for (size_t p : members) {
      const Piece& pc = pieces[p];
      loop.length += pc.length;
      if (pc.edge) loop.edges.push_back(pc.edge);
      if (pc.face) loop.silhouette_faces.push_back(pc.face);
      approximate |= pc.approximate;
      tol = std::max(tol, pc.tolerance);
    }
    for (auto* v : {&loop.edges, &loop.silhouette_faces}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    tol += 1e-6 * part.scale();
    if (approximate) tol = std::max(tol, params.planar_deflections * defl);
    loop.planar =
        fit_plane(loop.points, tol, d, loop.plane_normal, loop.plane_offset);
    line.loops.push_back(std::move(loop));
  };
  // Open chains from their ends first, then the closed loops.
  for (const auto& [n, es] : at_node)
    if (es.size() % 2 == 1)
      for (size_t e : es)
        if (!used[e / 2]) walk(e);
  for (size_t p = 0; p < m; ++p)
    if (!used[p]) walk(2 * p);
  std::stable_sort(line.loops.begin(), line.loops.end(),
                   [](const PartingLoop& a, const PartingLoop& b) {
                     if (a.closed != b.closed) return a.closed;
                     return a.length > b.length;
                   });
  for (const PartingLoop& l : line.loops) {
    line.closed_loops += l.closed;
    line.planar_loops += l.closed && l.planar;
  }
  return line;
}

}  // namespace demold
