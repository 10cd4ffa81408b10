// The ray bundles of classify_accessibility: one ray per sample, traced past
// the chordal band's back-facing facets, and the casts from closer that
// replace a doubtful first cast (tests/classify/test_ray_bundles.cpp).
#include <algorithm>
#include <cmath>

#include "classify_phases.hpp"

namespace demold::access_phases {

// A sample whose own normal lies across the silhouette from its triangle's
// region belongs to the next region: along this region's direction it would
// see its own surface curve back, so it casts nothing. Samples on the outer
// wire within the band still face their region's way: along a silhouette
// edge, where a shadow may end, they are the only samples. A directed
// sample within near_perpendicular_deg of perpendicular counts towards
// near_perpendicular, but not a wire sample within the band (a face's edge
// along its silhouette is no sign that the face is near it).
RayBundle build_ray_bundles(const ClassifyContext& ctx,
                            const SampleSet& samples) {
  const PartData& part = ctx.part;
  const Vec3& d = ctx.d;
  RayBundle b;
  b.tallies.resize(part.faces.size());
  b.probe_begin.assign(part.faces.size() + 1, 0);
  size_t expected_rays = 0;
  for (uint32_t fi = 0; fi < part.faces.size(); ++fi)
    expected_rays +=
        2 * (part.faces[fi].samples.size() + samples.extra[fi].size());
  b.rays.reserve(expected_rays);
  b.probes.reserve(expected_rays);
  for (uint32_t fi = 0; fi < part.faces.size(); ++fi) {
    b.probe_begin[fi] = b.probes.size();
    b.tallies[fi].resize(samples.regions[fi].size());
    const uint32_t n = static_cast<uint32_t>(part.faces[fi].samples.size() +
                                             samples.extra[fi].size());
    for (uint32_t si = 0; si < n; ++si) {
      const FaceSample& s = samples.at(part, fi, si);
      if (s.triangle >= samples.region_of_triangle.size()) continue;
      const int32_t r = samples.region_of_triangle[s.triangle];
      if (r < 0) continue;
      Tally& t = b.tallies[fi][r];
      const Orientation o = samples.regions[fi][r].orientation;
      const double c = dot(s.normal, d);
      const double across = s.on_outer_wire ? 0.0 : ctx.sin_band;
      if ((o == Orientation::kPositive && c <= across) ||
          (o == Orientation::kNegative && c >= -across)) {
        if (s.strip_twin) continue;  // twins only ever qualify wire samples
        ++t.skipped_across_silhouette;
        if (std::abs(c) > ctx.sin_band) ++t.beyond_silhouette;
        continue;
      }
      if (o != Orientation::kPerpendicular && std::abs(c) < ctx.sin_near &&
          !(s.on_outer_wire && std::abs(c) <= ctx.sin_band) && !s.strip_twin)
        ++t.near_perpendicular;
      if (!s.strip_twin) t.max_abs_nd = std::max(t.max_abs_nd, std::abs(c));
      const Probe p{fi, si, r, s.on_outer_wire, s.weight, s.strip_twin};
      // Offsets and the sideways jitter: ProbeOrigins' rule
      // (include/demold/ray_origin.hpp), which the release checks share.
      if (o == Orientation::kPerpendicular) {
        const Vec3 origin = ctx.origins.origin(fi, s, d, /*perpendicular=*/true);
        b.rays.push_back(Ray{origin, d});
        b.probes.push_back(p);
        b.rays.push_back(Ray{origin, -d});
        b.probes.push_back(p);
      } else {
        const Vec3 dir = o == Orientation::kPositive ? d : -d;
        b.rays.push_back(
            Ray{ctx.origins.origin(fi, s, dir, /*perpendicular=*/false), dir});
        b.probes.push_back(p);
      }
    }
  }
  b.probe_begin[part.faces.size()] = b.probes.size();
  return b;
}

// A first hit on a facet's back means the ray started inside the meshed
// solid. Where that facet lies within the chordal band of the origin (the
// offset plus a deflection, across the facet), the origin is in a sliver
// between a neighbouring face's facets and its exact surface, which exact
// geometry does not have: the ray goes on past the facet. An exit deeper
// than the band means the origin was pushed into real material (past a
// concave edge, next to a blocker), and the ray stays blocked
// (Fast.RaysThatStartInsideTheNextWallDoNotBlockAFace).
size_t cross_back_facets(const ClassifyContext& ctx,
                         const std::vector<Ray>& cast,
                         std::vector<RayHit>& hits,
                         std::vector<char>* crossed) {
  return ctx.origins.cross_chordal_backs(ctx.scene, cast, hits, crossed);
}

void trace_ray_bundles(const ClassifyContext& ctx, RayBundle& b) {
  ctx.scene.intersect(b.rays, b.hits);
  b.first_origin.resize(b.rays.size());
  for (size_t i = 0; i < b.rays.size(); ++i)
    b.first_origin[i] = b.rays[i].origin;
  b.crossed_back.assign(b.rays.size(), 0);
  b.ray_count += cross_back_facets(ctx, b.rays, b.hits, &b.crossed_back);
  b.recast.assign(b.rays.size(), kNotRecast);
  b.offset_sensitive.assign(b.rays.size(), 0);
}

// A ray still stopped by a facet's back after the crossings started in real
// material (its origin, pushed out along the normal, went past a concave
// edge into the wall beside the face); a ray that grazes a curved face may
// have started inside the exact surface of the wall beside the face but
// outside its chords, and run down its facets until a tilted one stopped
// it. Either says nothing of the face: the sample is cast again from a
// quarter, then a sixteenth, of its offset, and the first cast that is
// neither stands for it, its back-facing facets crossed too. The face stays
// marked (inside_hit, grazing_hit) so that hybrid still checks it
// (Fast.RaysThatGrazeTheNextWallAreCastAgainFromCloser).
void recast_doubtful_starts(const ClassifyContext& ctx,
                            const SampleSet& samples, RayBundle& b) {
  auto doubt_of = [&](const Ray& r, const RayHit& h) {
    return ctx.starts_inside(r, h)   ? kFromInside
           : ctx.grazes_curved(r, h) ? kFromGrazing
                                     : kNotRecast;
  };
  std::vector<char> first_doubt(b.rays.size(), kNotRecast);
  for (size_t i = 0; i < b.rays.size(); ++i)
    first_doubt[i] = doubt_of(b.rays[i], b.hits[i]);
  for (const double fraction : {0.25, 0.0625}) {
    std::vector<Ray> again;
    std::vector<size_t> which;
    for (size_t i = 0; i < b.rays.size(); ++i) {
      if (b.recast[i] || !first_doubt[i]) continue;
      const Probe& p = b.probes[i];
      const FaceSample& s = samples.at(ctx.part, p.face, p.sample);
      // The jitter lies across the normal: this is the offset itself.
      const double o_n = dot(b.rays[i].origin - s.point, s.normal);
      if (!(o_n > 0)) continue;
      Ray r = b.rays[i];
      r.origin = r.origin - s.normal * ((1 - fraction) * o_n);
      again.push_back(r);
      which.push_back(i);
    }
    if (again.empty()) break;
    std::vector<RayHit> again_hits;
    ctx.scene.intersect(again, again_hits);
    b.ray_count += again.size();
    b.ray_count += cross_back_facets(ctx, again, again_hits, nullptr);
    for (size_t k = 0; k < which.size(); ++k) {
      if (doubt_of(again[k], again_hits[k]) != kNotRecast) continue;
      const size_t i = which[k];
      b.rays[i] = again[k];
      b.hits[i] = again_hits[k];
      b.recast[i] = first_doubt[i];
      if (b.recast[i] == kFromInside) b.crossed_back[i] = 1;
    }
  }
}

// Off a curved face the rays start a few deflections out, clear of its
// chords; near an edge that start can lie past the neighbouring face's
// plane, outside the part, or above a fillet smaller than the offset. A
// free ray is cast again from a quarter, a sixteenth, and last from the
// sample's own point (a fillet tangent to a plane sees a land of that plane
// only from its own point:
// Rays.AFilletTangentToTheTopSeesTheWallAcrossTheGroove); wire samples too, as
// a shadow along an edge thinner than the offset may hold only them. When a
// closer cast meets a face from the front, farther than a near hit, the face's
// result depends on the offset: offset_sensitive
// (Hybrid.SendsTheRimFilletOfAHoleAcrossD). Where the face met faces the ray
// by more than close_hit_deg by its exact normal (the triangulation tilts a
// wall along d by degrees, so not by the facet's), it is a sure blocker and
// the sample takes that hit
// (Fast.RaysFromCurvedFacesStartCloseEnoughToSeeBlockersLevelWithThem).
void recast_free_from_closer(const ClassifyContext& ctx,
                             const SampleSet& samples, RayBundle& b) {
  for (const double fraction : {0.25, 0.0625, 0.0}) {
    std::vector<Ray> close;
    std::vector<size_t> which;
    for (size_t i = 0; i < b.rays.size(); ++i) {
      const Probe& p = b.probes[i];
      if (b.hits[i].hit() || b.offset_sensitive[i] || b.recast[i] ||
          ctx.part.faces[p.face].surface == SurfaceType::kPlane ||
          samples.regions[p.face][p.region].orientation ==
              Orientation::kPerpendicular)
        continue;
      const FaceSample& s = samples.at(ctx.part, p.face, p.sample);
      Ray r = b.rays[i];
      r.origin = r.origin - s.normal * ((1 - fraction) * ctx.offset);
      close.push_back(r);
      which.push_back(i);
    }
    std::vector<RayHit> close_hits;
    ctx.scene.intersect(close, close_hits);
    b.ray_count += close.size();
    b.ray_count += cross_back_facets(ctx, close, close_hits, nullptr);
    for (size_t k = 0; k < which.size(); ++k) {
      const RayHit& h = close_hits[k];
      if (!h.hit() || h.t <= ctx.near_hit) continue;
      const double cn =
          dot(ctx.part.mesh.triangle_normal(h.triangle), close[k].direction);
      if (!(cn < -ctx.sin_grazing)) continue;
      b.offset_sensitive[which[k]] = 1;
      if (dot(ctx.exact_normal(h.triangle), close[k].direction) <
          -ctx.sin_close_hit) {
        b.hits[which[k]] = h;
        b.rays[which[k]] = close[k];
      }
    }
  }
}

}  // namespace demold::access_phases
