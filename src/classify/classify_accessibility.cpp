// Accessibility of every face along ±d by ray bundles (paper §3, with rays in
// place of the swept-body booleans): the phases of classify_phases.hpp in
// order. See README "Classes" for the meaning of every result and
// AccessParams for the tolerances.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "classify_phases.hpp"
#include "demold/accessibility.hpp"
#include "demold/ray_origin.hpp"
#include "demold/rays.hpp"
#include "stopwatch.hpp"

namespace demold {
namespace access_phases {

ClassifyContext::ClassifyContext(const PartData& part_, const RayScene& scene_,
                                 const Vec3& direction,
                                 const AccessParams& params_)
    : part(part_),
      scene(scene_),
      params(params_),
      d(normalized(direction)),
      origins(part_, params_) {
  size = part.scale();
  deflection = part.deflection_or_default();
  offset = origins.curved_offset();
  near_hit = params.near_hit_deflections * deflection;
  sin_band = std::sin(params.perpendicular_band_deg * M_PI / 180.0);
  sin_near = std::sin(params.near_perpendicular_deg * M_PI / 180.0);
  sin_grazing = std::sin(params.grazing_deg * M_PI / 180.0);
  sin_close_hit = std::sin(params.close_hit_deg * M_PI / 180.0);
}

double ClassifyContext::curved_perp_offset(uint32_t fi) const {
  return origins.curved_perpendicular_offset(fi);
}

const Vec3& ClassifyContext::exact_normal(uint32_t t) const {
  if (exact_normals_.empty()) exact_normals_ = exact_triangle_normals(part);
  return exact_normals_[t];
}

bool ClassifyContext::planar(FaceId id) const {
  return id >= 1 && static_cast<size_t>(id) <= part.faces.size() &&
         part.faces[id - 1].surface == SurfaceType::kPlane;
}

bool ClassifyContext::starts_inside(const Ray& r, const RayHit& h) const {
  return h.hit() &&
         dot(part.mesh.triangle_normal(h.triangle), r.direction) > sin_grazing;
}

bool ClassifyContext::grazes_curved(const Ray& r, const RayHit& h) const {
  return h.hit() &&
         std::abs(dot(part.mesh.triangle_normal(h.triangle), r.direction)) <
             sin_grazing &&
         h.face >= 1 && static_cast<size_t>(h.face) <= part.faces.size() &&
         part.faces[h.face - 1].surface != SurfaceType::kPlane;
}

std::vector<Vec3> exact_triangle_normals(const PartData& part) {
  std::vector<Vec3> out(part.mesh.triangle_count());
  for (size_t t = 0; t < out.size(); ++t) out[t] = part.mesh.triangle_normal(t);
  for (const FaceData& f : part.faces)
    for (size_t k = 0; k < f.triangles.size(); ++k)
      if (f.triangles[k] < out.size())
        out[f.triangles[k]] = exact_normal_at(part.mesh, f, k);
  return out;
}

SampleSet set_up_samples(const ClassifyContext& ctx) {
  const PartData& part = ctx.part;
  SampleSet out;
  out.regions = split_regions(part, ctx.d, ctx.params);
  out.region_of_triangle.assign(part.mesh.triangle_count(), -1);
  for (const auto& face_regions : out.regions)
    for (size_t r = 0; r < face_regions.size(); ++r)
      for (uint32_t t : face_regions[r].triangles)
        out.region_of_triangle[t] = static_cast<int32_t>(r);

  out.extra.resize(part.faces.size());
  for (size_t fi = 0; fi < part.faces.size(); ++fi) {
    const std::vector<RegionAccess>& regions = out.regions[fi];
    std::vector<int> count(regions.size(), 0);
    for (const FaceSample& s : part.faces[fi].samples)
      if (s.triangle < out.region_of_triangle.size() &&
          out.region_of_triangle[s.triangle] >= 0 && s.interior())
        ++count[out.region_of_triangle[s.triangle]];
    const FaceData& face = part.faces[fi];
    for (size_t r = 0; r < regions.size(); ++r) {
      constexpr int kMinRegionSamples = 3;
      if (count[r] >= kMinRegionSamples) continue;
      std::vector<uint32_t> tris = regions[r].triangles;
      std::sort(tris.begin(), tris.end(), [&](uint32_t a, uint32_t b) {
        return part.mesh.triangle_area(a) > part.mesh.triangle_area(b);
      });
      const double mesh_area_scale = regions[r].area > 0 ? 1.0 : 0.0;
      for (size_t k = 0; k < tris.size() && k < kMinRegionSamples; ++k) {
        FaceSample s;
        s.point = part.mesh.triangle_centroid(tris[k]);
        const auto it =
            std::find(face.triangles.begin(), face.triangles.end(), tris[k]);
        const size_t local = static_cast<size_t>(it - face.triangles.begin());
        s.normal = local < face.triangle_normals.size()
                       ? face.triangle_normals[local]
                       : part.mesh.triangle_normal(tris[k]);
        s.triangle = tris[k];
        s.weight = mesh_area_scale * regions[r].area /
                   std::min<size_t>(tris.size(), kMinRegionSamples);
        out.extra[fi].push_back(s);
      }
    }
  }
  return out;
}

}  // namespace access_phases

AccessResult classify_accessibility(const PartData& part, const RayScene& scene,
                                    const Vec3& direction,
                                    const AccessParams& params) {
  using namespace access_phases;
  const auto start = std::chrono::steady_clock::now();
  const ClassifyContext ctx(part, scene, direction, params);
  AccessResult result;
  result.direction = ctx.d;
  result.params = params;

  SampleSet samples = set_up_samples(ctx);
  RayBundle bundle = build_ray_bundles(ctx, samples);
  const auto trace_start = std::chrono::steady_clock::now();
  trace_ray_bundles(ctx, bundle);
  recast_doubtful_starts(ctx, samples, bundle);
  recast_free_from_closer(ctx, samples, bundle);
  result.rays_ms = ms_since(trace_start);
  result.ray_count = bundle.ray_count + bundle.rays.size();

  result.faces.resize(part.faces.size());
  Interpretation seen = interpret_rays(ctx, samples, bundle, result.faces);
  FaceClassNotes notes =
      classify_faces(ctx, samples, bundle, seen, result.faces);
  mark_beside_unsampled_pieces(part, notes.unsampled_pieces, result.faces);
  result.doubtful_samples = select_doubtful_samples(
      ctx, samples, bundle, seen.records, notes, result.faces);
  assign_sweep_types(ctx, bundle, result.doubtful_samples, notes, result.faces);
  result.classify_ms = ms_since(start) - result.rays_ms;
  return result;
}

}  // namespace demold
