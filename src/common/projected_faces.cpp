// Projected overlap of two faces' meshes (demold/projected_faces.hpp), by
// the separating axis test on pairs of triangles with a depth tolerance.
#include "demold/projected_faces.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace demold {
namespace {

// Overlap length of the two triangles' projections on axis (ax, ay).
template <class T>
double overlap_on(const T& a, const T& b, double ax, double ay) {
  double lo_a = 1e300, hi_a = -1e300, lo_b = 1e300, hi_b = -1e300;
  for (int i = 0; i < 3; ++i) {
    const double pa = a.x[i] * ax + a.y[i] * ay;
    const double pb = b.x[i] * ax + b.y[i] * ay;
    lo_a = std::min(lo_a, pa);
    hi_a = std::max(hi_a, pa);
    lo_b = std::min(lo_b, pb);
    hi_b = std::max(hi_b, pb);
  }
  return std::min(hi_a, hi_b) - std::max(lo_a, lo_b);
}

template <class T>
bool triangles_overlap(const T& a, const T& b, double depth) {
  for (const T* t : {&a, &b})
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      double ax = -(t->y[j] - t->y[i]), ay = t->x[j] - t->x[i];
      const double len = std::hypot(ax, ay);
      if (!(len > 0)) continue;
      ax /= len;
      ay /= len;
      if (overlap_on(a, b, ax, ay) <= depth) return false;
    }
  return true;
}

// Facing away by more than ProjectedFaces::kFacingSlack (facing +1: the
// side along +d is wanted, -1: along -d, 0: either): no point of the wanted
// side.
template <class T>
bool facing_away(const T& t, int facing) {
  return (facing > 0 && t.nd < -ProjectedFaces::kFacingSlack) ||
         (facing < 0 && t.nd > ProjectedFaces::kFacingSlack);
}

// Whether triangle q (of face b) counts against triangle p (of face a): q
// has projected area and faces the wanted way, passes p by `lead` along
// `toward` (0: either way, no lead), and their projections overlap by more
// than `depth`. p's own tests (flat, facing) are the caller's, outside its
// loop over q.
template <class T>
bool pair_counts(const T& p, const T& q, double depth, int toward, double lead,
                 int b_facing) {
  if (q.flat || facing_away(q, b_facing)) return false;
  if ((toward > 0 && q.hi_d <= p.lo_d + lead) ||
      (toward < 0 && q.lo_d >= p.hi_d - lead))
    return false;
  if (std::min(p.hi_x, q.hi_x) - std::max(p.lo_x, q.lo_x) <= depth ||
      std::min(p.hi_y, q.hi_y) - std::max(p.lo_y, q.lo_y) <= depth)
    return false;
  return triangles_overlap(p, q, depth);
}

// The polygon common to two triangles' projections (Sutherland-Hodgman:
// b's triangle clipped by each edge of a's), in b's winding.
template <class T>
std::vector<std::array<double, 2>> common_polygon(const T& a, const T& b) {
  std::vector<std::array<double, 2>> poly;
  for (int k = 0; k < 3; ++k) poly.push_back({b.x[k], b.y[k]});
  const double area2 = (a.x[1] - a.x[0]) * (a.y[2] - a.y[0]) -
                       (a.x[2] - a.x[0]) * (a.y[1] - a.y[0]);
  const double turn = area2 > 0 ? 1.0 : -1.0;
  for (int i = 0; i < 3 && !poly.empty(); ++i) {
    const int j = (i + 1) % 3;
    const double ex = a.x[j] - a.x[i], ey = a.y[j] - a.y[i];
    // > 0 inside (left of the edge, for a counter-clockwise a).
    auto side = [&](const std::array<double, 2>& q) {
      return turn * (ex * (q[1] - a.y[i]) - ey * (q[0] - a.x[i]));
    };
    std::vector<std::array<double, 2>> out;
    for (size_t m = 0; m < poly.size(); ++m) {
      const auto& p = poly[m];
      const auto& q = poly[(m + 1) % poly.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) {
        const double t = sp / (sp - sq);
        out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
      }
    }
    poly = std::move(out);
  }
  return poly;
}

// The height along d of triangle t's plane over point (x, y) of its
// projection (barycentric; t must not be flat).
template <class T>
double height_at(const T& t, double x, double y) {
  const double det = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) -
                     (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
  const double u =
      ((x - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (y - t.y[0])) /
      det;
  const double v =
      ((t.x[1] - t.x[0]) * (y - t.y[0]) - (x - t.x[0]) * (t.y[1] - t.y[0])) /
      det;
  return t.z[0] + u * (t.z[1] - t.z[0]) + v * (t.z[2] - t.z[0]);
}

}  // namespace

ProjectedFaces::ProjectedFaces(const PartData& part, const Vec3& d)
    : part_(part),
      tris_(part.faces.size() + 1),
      done_(part.faces.size() + 1, 0) {
  d_ = normalized(d);
  const AxesAcross across = axes_across(d_);
  e1_ = across.e1;
  e2_ = across.e2;
}

const std::vector<ProjectedFaces::Tri2>& ProjectedFaces::of(FaceId id) {
  const size_t i = static_cast<size_t>(id);
  if (done_[i]) return tris_[i];
  done_[i] = 1;
  const double size = part_.scale();
  const double min_area = 1e-14 * size * size;
  for (uint32_t t : part_.faces[i - 1].triangles) {
    const auto& tri = part_.mesh.triangles[t];
    Tri2 p;
    p.lo_d = 1e300;
    p.hi_d = -1e300;
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = part_.mesh.vertices[tri[k]];
      p.x[k] = dot(v, e1_);
      p.y[k] = dot(v, e2_);
      p.z[k] = dot(v, d_);
      p.lo_d = std::min(p.lo_d, dot(v, d_));
      p.hi_d = std::max(p.hi_d, dot(v, d_));
    }
    const double area2 = (p.x[1] - p.x[0]) * (p.y[2] - p.y[0]) -
                         (p.x[2] - p.x[0]) * (p.y[1] - p.y[0]);
    p.flat = std::abs(area2) <= min_area;
    p.nd = dot(part_.mesh.triangle_normal(t), d_);
    p.lo_x = std::min({p.x[0], p.x[1], p.x[2]});
    p.hi_x = std::max({p.x[0], p.x[1], p.x[2]});
    p.lo_y = std::min({p.y[0], p.y[1], p.y[2]});
    p.hi_y = std::max({p.y[0], p.y[1], p.y[2]});
    tris_[i].push_back(p);
  }
  return tris_[i];
}

bool ProjectedFaces::overlap(FaceId a, FaceId b, double depth) {
  return any_pair_overlaps(a, b, depth, false);
}

bool ProjectedFaces::near(FaceId a, FaceId b, double gap) {
  // A flat triangle is a segment (or a point): the separating axes of a
  // segment and a triangle are the normals of the segment and of the
  // triangle's edges, which triangles_overlap tries (zero-length edges
  // give no axis).
  return any_pair_overlaps(a, b, -gap, true);
}

bool ProjectedFaces::overlap_in_front(FaceId a, FaceId b, double depth,
                                      int toward, double lead, int a_facing,
                                      int b_facing) {
  return any_pair_overlaps(a, b, depth, false, toward >= 0 ? 1 : -1, lead,
                           a_facing, b_facing);
}

bool ProjectedFaces::any_pair_overlaps(FaceId a, FaceId b, double depth,
                                       bool flat_a, int toward, double lead,
                                       int a_facing, int b_facing) {
  if (a < 1 || b < 1 || static_cast<size_t>(a) >= tris_.size() ||
      static_cast<size_t>(b) >= tris_.size())
    return true;  // unknown faces: keep them
  const std::vector<Tri2>& ta = of(a);
  const std::vector<Tri2>& tb = of(b);
  for (const Tri2& p : ta) {
    if ((p.flat && !flat_a) || facing_away(p, a_facing)) continue;
    for (const Tri2& q : tb)
      if (pair_counts(p, q, depth, toward, lead, b_facing)) return true;
  }
  return false;
}

std::vector<Vec3> ProjectedFaces::shadow_points(FaceId a, FaceId b,
                                                double depth, int toward,
                                                double lead, size_t max_points,
                                                std::vector<Vec3>* centroids) {
  std::vector<Vec3> points, inner;
  if (a < 1 || b < 1 || static_cast<size_t>(a) >= tris_.size() ||
      static_cast<size_t>(b) >= tris_.size() || max_points == 0)
    return points;
  const int dir = toward >= 0 ? 1 : -1;
  const std::vector<Tri2>& ta = of(a);
  const std::vector<Tri2>& tb = of(b);
  const double size = part_.scale();
  const double min_area = 1e-14 * size * size;
  for (const Tri2& p : ta) {
    if (p.flat || facing_away(p, dir)) continue;
    for (const Tri2& q : tb) {
      if (!pair_counts(p, q, depth, dir, lead, -dir)) continue;
      const std::vector<std::array<double, 2>> poly = common_polygon(p, q);
      if (poly.size() < 3) continue;
      double cx = 0, cy = 0, area2 = 0;
      for (size_t m = 0; m < poly.size(); ++m) {
        const auto& u = poly[m];
        const auto& w = poly[(m + 1) % poly.size()];
        const double c = u[0] * w[1] - w[0] * u[1];
        area2 += c;
        cx += (u[0] + w[0]) * c;
        cy += (u[1] + w[1]) * c;
      }
      if (!(std::abs(area2) > min_area)) continue;
      cx /= 3 * area2;
      cy /= 3 * area2;
      // b's lead over a is linear over the polygon: largest at a corner.
      double best = -1e300, bx = cx, by = cy;
      for (const auto& u : poly) {
        const double l =
            dir * (height_at(q, u[0], u[1]) - height_at(p, u[0], u[1]));
        if (l > best) {
          best = l;
          bx = u[0];
          by = u[1];
        }
      }
      const double x = bx + 0.5 * (cx - bx), y = by + 0.5 * (cy - by);
      points.push_back(e1_ * x + e2_ * y + d_ * height_at(p, x, y));
      inner.push_back(e1_ * cx + e2_ * cy + d_ * height_at(p, cx, cy));
    }
  }
  if (points.size() > max_points) {
    std::vector<Vec3> spread, spread_inner;
    for (size_t k = 0; k < max_points; ++k) {
      spread.push_back(points[k * points.size() / max_points]);
      spread_inner.push_back(inner[k * points.size() / max_points]);
    }
    points = std::move(spread);
    inner = std::move(spread_inner);
  }
  if (centroids) *centroids = std::move(inner);
  return points;
}

}  // namespace demold
