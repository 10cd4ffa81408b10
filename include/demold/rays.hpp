// The rays layer's public API: Embree hides behind it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "demold/part.hpp"

namespace demold {

/// One ray: origin, unit direction, and the interval [t_near, t_far] in mm.
struct Ray {
  Vec3 origin;
  Vec3 direction;
  float t_near = 0;
  float t_far = std::numeric_limits<float>::infinity();
};

/// Where a ray first hit the mesh. `face == 0` means it escaped.
struct RayHit {
  FaceId face = 0;
  uint32_t triangle = 0;
  float t = 0;         ///< distance along the ray, mm
  float u = 0, v = 0;  ///< barycentric coordinates in the triangle
  /// Smallest barycentric coordinate (u, v, 1-u-v): near 0 means the hit is
  /// close to a triangle edge, where the face id is not to be trusted.
  float edge_closeness = 0;
  bool hit() const { return face != 0; }
};

/// Options of the Embree scene.
struct SceneParams {
  /// Build with RTC_SCENE_FLAG_ROBUST (watertight traversal, slower by a few
  /// percent). Default true.
  bool robust = true;
  /// Build quality: high gives faster rays for a slower build. Default false.
  bool high_quality = false;
  /// A ray running within this cosine of a triangle's plane cannot be
  /// blocked by it in exact geometry, but single precision reports such
  /// "hits" anywhere along the plane: they are skipped and the ray goes on.
  /// Default 1e-4 (0.006 degrees).
  double coplanar_cos = 1e-4;
};

/// An Embree BVH over a tagged mesh. Thread-safe for queries once built.
class RayScene {
 public:
  explicit RayScene(const TaggedMesh& mesh, const SceneParams& params = {});
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  /// First hit of every ray, in parallel (oneTBB), in packets of 8 where the
  /// CPU has them. `hits` is resized to `rays.size()`.
  void intersect(const std::vector<Ray>& rays, std::vector<RayHit>& hits) const;
  /// First hit of one ray.
  RayHit intersect(const Ray& ray) const;

  double build_ms() const { return build_ms_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double build_ms_ = 0;
};

}  // namespace demold
