// Where a ray that probes a face sample starts: the one rule shared by the
// classification (classify_accessibility.cpp), the release search and the
// release verification (release_direction.cpp, side_actions.cpp,
// features_depressions.cpp), so that a release is verified from the points
// the classes were found from (issue 31).
#pragma once

#include <unordered_map>
#include <vector>

#include "demold/accessibility.hpp"
#include "demold/part.hpp"
#include "demold/rays.hpp"

namespace demold {

/// The rule, for sample s of face f cast along the unit direction u:
///
///   origin = s.point + s.normal x offset + jitter
///
/// offset, along the exact normal (AccessParams' lengths):
/// - s perpendicular to u (the caller says: a perpendicular region in the
///   classification, |n·u| <= sin(release band) in the release checks):
///   - plane: planar_offset_relative x diagonal, plus the lean of the plane
///     over its height along u (within the band a tilted plane's far end
///     would otherwise stand over the origin);
///   - curved: perpendicular_offset_relative x diagonal (at least 3
///     deflections), at most a twentieth of sqrt(area) (at least a
///     deflection), and where neighbours stand beside the face at most
///     kDepthShare x local_depth (at least twice the face's own chord depth
///     and the planar offset): a shallow pocket stays a pocket.
/// - otherwise: plane, planar_offset_relative x diagonal (its mesh is
///   exact); curved, origin_offset_deflections x deflection (at least 1e-7
///   x diagonal).
/// jitter, across the normal (a direction aligned with no axis, so no ray
/// runs in the plane of a wall along u): sideways_jitter_relative x
/// diagonal, at most a twentieth of the face's width (2 area / outer wire),
/// a quarter of a wire sample's inset, and a quarter of the sample's
/// distance to the face's boundary where its mesh triangle touches it (an
/// interior sample 1 um from a concave edge was shifted into the wall).
///
/// A ray from so close may start behind a neighbouring or its own facet
/// (the chordal band): cross_chordal_backs() traces it on past facets met
/// from behind within (origin_offset_deflections + 1) deflections of the
/// origin. Pinned by tests/classify/test_ray_origin.cpp.
class ProbeOrigins {
 public:
  ProbeOrigins(const PartData& part, const AccessParams& params);

  /// Offset along s.normal, mm. `fi` indexes part.faces.
  double normal_offset(uint32_t fi, const FaceSample& s, const Vec3& u,
                       bool perpendicular) const;
  /// Shift across s.normal.
  Vec3 jitter(uint32_t fi, const FaceSample& s) const;
  /// s.point + s.normal x normal_offset + jitter.
  Vec3 origin(uint32_t fi, const FaceSample& s, const Vec3& u,
              bool perpendicular) const;
  /// The offset of a curved face's perpendicular samples (cached).
  double curved_perpendicular_offset(uint32_t fi) const;

  /// Whether `h`, the hit of `ray`, is a facet met from behind within the
  /// chordal band of the origin (to be crossed, not a block).
  bool chordal_back(const Ray& ray, const RayHit& h) const;
  /// Casts `rays` and traces each one whose hit is a facet's back within
  /// the chordal band on past it (AccessParams::max_back_crossings times).
  /// `crossed` (optional) flags the rays that needed it; returns the number
  /// of extra rays cast.
  size_t cross_chordal_backs(const RayScene& scene,
                             const std::vector<Ray>& rays,
                             std::vector<RayHit>& hits,
                             std::vector<char>* crossed = nullptr) const;
  /// scene.intersect(rays, hits), then cross_chordal_backs.
  size_t trace(const RayScene& scene, const std::vector<Ray>& rays,
               std::vector<RayHit>& hits) const;

  /// The offset of a curved face's samples off the band, mm.
  double curved_offset() const { return offset_; }
  const AccessParams& params() const { return params_; }

 private:
  const PartData& part_;
  AccessParams params_;
  double size_, deflection_, offset_, perp_offset_, planar_offset_,
      jitter_length_, band_, sin_grazing_;
  mutable std::vector<double> curved_offsets_;
  /// Per face, built on first use: for each of its triangles (by global
  /// index) a mask of its edges (bit k: from corner k to k + 1) and corners
  /// (bits 3 + k) on the face's boundary.
  mutable std::vector<std::unordered_map<uint32_t, uint8_t>> boundary_;
  double boundary_distance(uint32_t fi, const FaceSample& s) const;
};

}  // namespace demold
