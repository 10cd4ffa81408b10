// Projected overlap of two faces' meshes (demold/projected_faces.hpp), by
// the separating axis test on pairs of triangles with a depth tolerance.
#include "demold/projected_faces.hpp"

#include <algorithm>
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

}  // namespace

ProjectedFaces::ProjectedFaces(const PartData& part, const Vec3& d)
    : part_(part),
      tris_(part.faces.size() + 1),
      done_(part.faces.size() + 1, 0) {
  d_ = normalized(d);
  const Vec3 helper = std::abs(d_.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  e1_ = normalized(cross(d_, helper));
  e2_ = cross(d_, e1_);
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
  // Facing away by more than the slack: no point of the wanted side.
  auto away = [](const Tri2& t, int facing) {
    return (facing > 0 && t.nd < -kFacingSlack) ||
           (facing < 0 && t.nd > kFacingSlack);
  };
  for (const Tri2& p : ta) {
    if (away(p, a_facing)) continue;
    for (const Tri2& q : tb) {
      if ((p.flat && !flat_a) || q.flat || away(q, b_facing)) continue;
      if ((toward > 0 && q.hi_d <= p.lo_d + lead) ||
          (toward < 0 && q.lo_d >= p.hi_d - lead))
        continue;
      if (std::min(p.hi_x, q.hi_x) - std::max(p.lo_x, q.lo_x) <= depth ||
          std::min(p.hi_y, q.hi_y) - std::max(p.lo_y, q.lo_y) <= depth)
        continue;
      if (triangles_overlap(p, q, depth)) return true;
    }
  }
  return false;
}

}  // namespace demold
