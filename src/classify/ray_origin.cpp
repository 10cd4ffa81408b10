// The one ray-origin rule (see ray_origin.hpp for the rule itself).
#include "demold/ray_origin.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "demold/local_depth.hpp"

namespace demold {

ProbeOrigins::ProbeOrigins(const PartData& part, const AccessParams& params)
    : part_(part),
      params_(params),
      curved_offsets_(part.faces.size(), -1.0),
      boundary_(part.faces.size()) {
  size_ = part.scale();
  deflection_ = part.deflection_or_default();
  offset_ =
      std::max(params.origin_offset_deflections * deflection_, 1e-7 * size_);
  perp_offset_ =
      std::max(3.0 * deflection_, params.perpendicular_offset_relative * size_);
  planar_offset_ = params.planar_offset_relative * size_;
  jitter_length_ = params.sideways_jitter_relative * size_;
  band_ = (params.origin_offset_deflections + 1) * deflection_;
  sin_grazing_ = std::sin(params.grazing_deg * M_PI / 180.0);
}

double ProbeOrigins::curved_perpendicular_offset(uint32_t fi) const {
  double& o = curved_offsets_[fi];
  if (o >= 0) return o;
  const FaceData& face = part_.faces[fi];
  // A small hole's probe points must stay in the hole; facets along the
  // ray run parallel to it, and back hits within the band are crossed.
  o = std::min(
      perp_offset_,
      std::max(deflection_, 0.05 * std::sqrt(std::max(face.area, 0.0))));
  const double depth = local_depth(part_, face.id);
  if (kDepthShare * depth < o) {
    // Nearer than its own chords, a ray from a concave face starts inside
    // the meshed solid (on a convex one the chords lie inside).
    double chord = 0;
    for (const FaceSample& s : face.samples) {
      if (s.triangle >= part_.mesh.triangle_count()) continue;
      const Vec3& v0 = part_.mesh.vertices[part_.mesh.triangles[s.triangle][0]];
      chord = std::max(
          chord, dot(part_.mesh.triangle_normal(s.triangle), v0 - s.point));
    }
    o = std::min(o, std::max({offset_within_depth(o, depth), 2 * chord,
                              planar_offset_}));
  }
  return o;
}

double ProbeOrigins::normal_offset(uint32_t fi, const FaceSample& s,
                                   const Vec3& u, bool perpendicular) const {
  const FaceData& face = part_.faces[fi];
  const bool plane = face.surface == SurfaceType::kPlane;
  if (!perpendicular) return plane ? planar_offset_ : offset_;
  if (!plane) return curved_perpendicular_offset(fi);
  // A plane within the band leans over its height along u by this much.
  const double height = std::abs(dot(face.bbox.hi - face.bbox.lo, u));
  const double c = std::min(std::abs(dot(s.normal, u)), 0.5);
  return planar_offset_ + height * c / std::sqrt(1 - c * c);
}

double ProbeOrigins::boundary_distance(uint32_t fi, const FaceSample& s) const {
  const TaggedMesh& mesh = part_.mesh;
  auto& masks = boundary_[fi];
  if (masks.empty()) {
    // An edge used by one triangle of the face lies on its boundary.
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    const std::vector<uint32_t>& tris = part_.faces[fi].triangles;
    auto key = [](uint32_t a, uint32_t b) {
      return std::make_pair(std::min(a, b), std::max(a, b));
    };
    for (uint32_t t : tris) {
      if (t >= mesh.triangle_count()) continue;
      for (int k = 0; k < 3; ++k)
        ++uses[key(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])];
    }
    std::set<uint32_t> on_boundary;
    for (const auto& [e, n] : uses)
      if (n == 1) on_boundary.insert({e.first, e.second});
    for (uint32_t t : tris) {
      if (t >= mesh.triangle_count()) continue;
      uint8_t m = 0;
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = mesh.triangles[t][k],
                       b = mesh.triangles[t][(k + 1) % 3];
        if (uses[key(a, b)] == 1) m |= 1u << k;
        if (on_boundary.count(a)) m |= 1u << (3 + k);
      }
      masks[t] = m;
    }
    masks.emplace(UINT32_MAX, 0);  // built
  }
  const auto it = masks.find(s.triangle);
  if (it == masks.end() || it->second == 0) return 1e300;
  const auto& tr = mesh.triangles[s.triangle];
  double dist = 1e300;
  for (int k = 0; k < 3; ++k) {
    const Vec3& a = mesh.vertices[tr[k]];
    const Vec3& b = mesh.vertices[tr[(k + 1) % 3]];
    if (it->second & (1u << (3 + k))) dist = std::min(dist, norm(s.point - a));
    if (!(it->second & (1u << k))) continue;
    const Vec3 ab = b - a;
    const double l2 = dot(ab, ab);
    const double t =
        l2 > 0 ? std::clamp(dot(s.point - a, ab) / l2, 0.0, 1.0) : 0;
    dist = std::min(dist, norm(s.point - (a + ab * t)));
  }
  return dist;
}

Vec3 ProbeOrigins::jitter(uint32_t fi, const FaceSample& s) const {
  static const Vec3 kJitterAxis = normalized(Vec3{0.5773, 0.2113, 0.7887});
  const FaceData& face = part_.faces[fi];
  // Well inside the face: a wall 0.01 mm tall on a 300 mm part is sampled
  // above its rim otherwise (tests/hybrid/test_local_depth.cpp).
  double shift = jitter_length_;
  if (face.outer_wire_length > 0)
    shift = std::min(shift, 0.1 * face.area / face.outer_wire_length);
  if (!s.interior() && s.inset > 0) shift = std::min(shift, 0.25 * s.inset);
  if (shift > 0) shift = std::min(shift, 0.25 * boundary_distance(fi, s));
  const Vec3 j = cross(s.normal, kJitterAxis);
  const double l = norm(j);
  return l > 1e-9 ? j * (shift / l) : Vec3{0, 0, 0};
}

Vec3 ProbeOrigins::origin(uint32_t fi, const FaceSample& s, const Vec3& u,
                          bool perpendicular) const {
  return s.point + s.normal * normal_offset(fi, s, u, perpendicular) +
         jitter(fi, s);
}

bool ProbeOrigins::chordal_back(const Ray& ray, const RayHit& h) const {
  if (!h.hit()) return false;
  const double cn = dot(part_.mesh.triangle_normal(h.triangle), ray.direction);
  // Only a thin band is a meshing artefact: an exit deeper than the band
  // means the origin was pushed into real material (past a concave edge,
  // next to a blocker), and the ray stays blocked.
  return cn > sin_grazing_ && h.t * cn <= band_;
}

size_t ProbeOrigins::cross_chordal_backs(const RayScene& scene,
                                         const std::vector<Ray>& rays,
                                         std::vector<RayHit>& hits,
                                         std::vector<char>* crossed) const {
  size_t cast = 0;
  for (int pass = 0; pass < params_.max_back_crossings; ++pass) {
    std::vector<Ray> again;
    std::vector<size_t> which;
    for (size_t i = 0; i < rays.size(); ++i) {
      if (!chordal_back(rays[i], hits[i])) continue;
      if (crossed) (*crossed)[i] = 1;
      Ray r = rays[i];
      r.t_near = hits[i].t + static_cast<float>(1e-3 * deflection_);
      again.push_back(r);
      which.push_back(i);
    }
    if (again.empty()) break;
    std::vector<RayHit> next;
    scene.intersect(again, next);
    for (size_t k = 0; k < which.size(); ++k) hits[which[k]] = next[k];
    cast += again.size();
  }
  return cast;
}

size_t ProbeOrigins::trace(const RayScene& scene, const std::vector<Ray>& rays,
                           std::vector<RayHit>& hits) const {
  scene.intersect(rays, hits);
  return cross_chordal_backs(scene, rays, hits);
}

}  // namespace demold
