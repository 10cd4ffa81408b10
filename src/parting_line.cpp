// find_parting_line: the pieces where a face the core forms meets one the
// cavity forms (B-rep edges, whole or cut where a dual neighbour's n.d
// changes sign), the silhouettes of dual faces split between the halves
// (traced on the mesh), joined end to end into loops (docs/design/
// parting-line.md). Pinned by the plain box (one planar loop) and the
// stepped bottom (one loop, not planar) of datasets/parts_mold.cpp.
#include "demold/parting_line.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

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
          whole = false;
        }
      }
      cur.points.push_back(e.polyline[k]);
    } else if (open) {
      cur.points.push_back(cut(k - 1));
      whole = false;
      close();
    }
  }
  close();
}

/// The silhouette of a split face on its mesh: the mesh edges between
/// triangles facing +d and -d (by the exact normals at their centroids),
/// each moved to where n.d, interpolated between the two centroids,
/// crosses zero; chained through shared vertices.
void silhouette_pieces(const PartData& part, const FaceData& face,
                       const Vec3& d, std::vector<Piece>& out) {
  const TaggedMesh& mesh = part.mesh;
  const size_t nt = face.triangles.size();
  std::vector<double> f(nt);
  for (size_t k = 0; k < nt; ++k) f[k] = dot(exact_normal_at(mesh, face, k), d);
  std::map<std::pair<uint32_t, uint32_t>, std::vector<size_t>> by_edge;
  for (size_t k = 0; k < nt; ++k) {
    const auto& tr = mesh.triangles[face.triangles[k]];
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = tr[i], b = tr[(i + 1) % 3];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(k);
    }
  }
  std::map<uint32_t, Vec3> shift_sum;
  std::map<uint32_t, int> shift_count;
  std::map<uint32_t, std::vector<uint32_t>> next;  // silhouette adjacency
  for (const auto& [key, ks] : by_edge) {
    if (ks.size() != 2 || (f[ks[0]] >= 0) == (f[ks[1]] >= 0)) continue;
    const Vec3 c1 = mesh.triangle_centroid(face.triangles[ks[0]]);
    const Vec3 c2 = mesh.triangle_centroid(face.triangles[ks[1]]);
    const double t = f[ks[0]] / (f[ks[0]] - f[ks[1]]);
    const Vec3 c = c1 + (c2 - c1) * t;
    const Vec3 A = mesh.vertices[key.first], B = mesh.vertices[key.second];
    const Vec3 ab = B - A;
    const double l2 = dot(ab, ab);
    const double s = l2 > 0 ? std::clamp(dot(c - A, ab) / l2, 0.0, 1.0) : 0;
    const Vec3 delta = c - (A + ab * s);
    for (uint32_t v : {key.first, key.second}) {
      shift_sum[v] += delta;
      ++shift_count[v];
    }
    next[key.first].push_back(key.second);
    next[key.second].push_back(key.first);
  }
  auto at = [&](uint32_t v) {
    return mesh.vertices[v] + shift_sum[v] / double(shift_count[v]);
  };
  std::map<std::pair<uint32_t, uint32_t>, bool> used;
  auto walk = [&](uint32_t start) {
    Piece p;
    p.face = face.id;
    p.approximate = true;
    p.points.push_back(at(start));
    uint32_t v = start;
    for (;;) {
      bool moved = false;
      for (uint32_t w : next[v]) {
        const auto key = std::make_pair(std::min(v, w), std::max(v, w));
        if (used[key]) continue;
        used[key] = true;
        p.points.push_back(at(w));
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
  for (const auto& [v, ws] : next)  // chains first, from their ends
    if (ws.size() == 1) walk(v);
  for (const auto& [v, ws] : next) walk(v);  // then closed curves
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
