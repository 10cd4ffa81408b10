// assign_side_actions: how each side-core feature is released
// (docs/design/side-actions.md). In order:
//  - a verified straight release (rays free to infinity along it) is a
//    slider, or a bump-off when its stroke is at most bump_off_mm;
//  - otherwise a candidate pull (the release, the loops' Appendix B
//    directions, the undercut faces' mean normal, each as is and across d)
//    whose stroke is at most bump_off_mm and along which the undercut faces
//    are free over that stroke is a bump-off: the part strips off it;
//  - otherwise a pull across d along which the undercut faces are free over
//    their stroke, and from where the lifter's head then stands the way
//    down along -d is free (the lifter rides on the core side while the
//    part ejects along +d), is a lifter;
//  - otherwise none.
// The undercut faces are the feature's faces that are not fully accessible
// along +-d (those the core or cavity forms stay with them). Pinned by the
// labelled parts of datasets/parts_mold.cpp (tests/datasets/
// test_mold_parts.cpp): a side hole, a catch rib inside a box hollowed from
// below, a 0.02 mm recess at two sizes, an internal groove.
#include <algorithm>
#include <cmath>
#include <map>

#include "features_internal.hpp"

namespace demold::features_detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Whether every probe sample of `faces` is free along unit r over
/// `length` mm (facing away from r: blocked), and, with `then_down`, free
/// along -d from where it ends.
bool free_over(const Context& ctx, const FaceSet& faces, const Vec3& r,
               double length, bool then_down) {
  const double sin_band = std::sin(ctx.params.release_band_deg * kPi / 180.0);
  std::vector<Ray> rays;
  std::vector<Vec3> ends;
  for (FaceId f : faces) {
    for (const FaceSample& s : ctx.probe_samples[f - 1]) {
      const double c = dot(s.normal, r);
      if (c < -sin_band) return false;
      const Vec3 o = ctx.origins->origin(f - 1, s, r, c <= sin_band);
      Ray ray{o, r};
      ray.t_far = static_cast<float>(length);
      rays.push_back(ray);
      ends.push_back(o + r * length);
    }
  }
  if (rays.empty()) return false;
  std::vector<RayHit> hits;
  ctx.origins->trace(ctx.scene, rays, hits);
  for (const RayHit& h : hits)
    if (h.hit()) return false;
  if (!then_down) return true;
  std::vector<Ray> down;
  for (const Vec3& e : ends) down.push_back(Ray{e, -ctx.d});
  ctx.scene.intersect(down, hits);
  for (const RayHit& h : hits)
    if (h.hit()) return false;
  return true;
}

/// The stroke of `faces` along r (measure(): deepest point to the loops).
double stroke_along(const Context& ctx, const FaceSet& faces,
                    const std::vector<std::vector<uint32_t>>& loops,
                    const Vec3& r) {
  Feature m;
  measure(ctx, faces, loops, r, m);
  return m.stroke;
}

void assign(const Context& ctx, const std::map<EdgeId, uint32_t>& edge_index,
            Feature& f) {
  f.side_action = SideAction::kNone;
  f.action_pull = {};
  f.action_stroke = 0;
  // An unbounded Type-II's loops cover its faces together (each side core
  // its share, samples_covered): sliders along its loops' directions.
  if ((f.has_release && f.verified) ||
      (f.type == FeatureType::kUnboundedTypeII && f.has_release)) {
    f.action_pull = f.release_direction;
    f.action_stroke = f.stroke;
    f.side_action = f.stroke <= ctx.params.bump_off_mm ? SideAction::kBumpOff
                                                       : SideAction::kSlider;
    return;
  }
  FaceSet undercut, all(f.faces.begin(), f.faces.end());
  for (FaceId x : f.faces)
    if (ctx.fa(x).access != Access::kFullyAccessible) undercut.insert(x);
  if (undercut.empty()) undercut = all;
  std::vector<std::vector<uint32_t>> loops;
  for (const std::vector<EdgeId>& loop : f.loops) {
    std::vector<uint32_t> l;
    for (EdgeId e : loop) {
      const auto it = edge_index.find(e);
      if (it != edge_index.end()) l.push_back(it->second);
    }
    loops.push_back(std::move(l));
  }
  std::vector<Vec3> raw;
  if (f.has_release) raw.push_back(f.release_direction);
  for (const Vec3& v : f.loop_directions) raw.push_back(v);
  Vec3 mean;
  for (FaceId x : undercut)
    for (const FaceSample& s : ctx.part.face(x).samples)
      mean += s.normal * s.weight;
  if (norm(mean) > 1e-9) raw.push_back(normalized(mean));
  std::vector<Vec3> across;
  for (const Vec3& v : raw) {
    const Vec3 a = v - ctx.d * dot(v, ctx.d);
    if (norm(a) > 0.1) across.push_back(normalized(a));
  }
  auto clearance = [&](double stroke) {
    return std::max(2.0 * ctx.deflection,
                    ctx.params.stroke_clearance_share * stroke);
  };
  // Bump-off: a shallow undercut along any candidate.
  std::vector<Vec3> any = raw;
  any.insert(any.end(), across.begin(), across.end());
  for (const Vec3& r : any) {
    const double stroke = stroke_along(ctx, undercut, loops, r);
    if (stroke <= 0 || stroke > ctx.params.bump_off_mm) continue;
    if (!free_over(ctx, undercut, r, stroke + clearance(stroke), false))
      continue;
    f.side_action = SideAction::kBumpOff;
    f.action_pull = r;
    f.action_stroke = stroke;
    return;
  }
  // Lifter: across d, free over its stroke, then down along -d.
  for (const Vec3& r : across) {
    const double stroke = stroke_along(ctx, undercut, loops, r);
    if (stroke <= 0) continue;
    if (!free_over(ctx, undercut, r, stroke + clearance(stroke), true))
      continue;
    f.side_action = SideAction::kLifter;
    f.action_pull = r;
    f.action_stroke = stroke;
    return;
  }
}

}  // namespace

void assign_side_actions(const Context& ctx, std::vector<Feature>& out) {
  std::map<EdgeId, uint32_t> edge_index;
  const auto& edges = ctx.part.graph.edges;
  for (uint32_t i = 0; i < edges.size(); ++i) edge_index[edges[i].id] = i;
  for (Feature& f : out)
    if (f.side_core()) assign(ctx, edge_index, f);
}

}  // namespace demold::features_detail
