// What the rays say, per region and face: each sample's verdict tallied with
// the doubts of its hits, then region and face classes from the tallies
// (tests/classify/test_ray_tallies.cpp).
#include <algorithm>
#include <cmath>
#include <set>

#include "classify_phases.hpp"

namespace demold::access_phases {
namespace {

// What one hit says beyond "blocked".
struct HitDoubts {
  bool near = false, grazing = false, inside = false;
  bool any() const { return near || grazing || inside; }
};

// A near hit is within the tessellation error only where a mesh is not
// exact: between two planar faces it is as sure as any other. A grazing hit
// inside a planar face's facet is a hit on the exact surface; on a curved
// face, or at a facet's edge, a small change could let the ray pass. A hit
// on a facet's back after every crossing: the ray started inside.
HitDoubts doubts_of(const ClassifyContext& ctx, const RayHit& h,
                    const Vec3& dir, uint32_t source) {
  HitDoubts doubt;
  if (!h.hit()) return doubt;
  const double cn = dot(ctx.part.mesh.triangle_normal(h.triangle), dir);
  doubt.near =
      h.t < ctx.near_hit &&
      !(ctx.planar(static_cast<FaceId>(source + 1)) && ctx.planar(h.face));
  doubt.grazing = std::abs(cn) < ctx.sin_grazing &&
                  (!ctx.planar(h.face) || h.edge_closeness < 1e-2f);
  doubt.inside = cn > ctx.sin_grazing;
  return doubt;
}

void note(FaceAccess& f, const HitDoubts& doubt) {
  if (doubt.near) add_reason(f, Reason::kNearHit);
  if (doubt.grazing) add_reason(f, Reason::kGrazingHit);
  if (doubt.inside) add_reason(f, Reason::kInsideHit);
}

// A sample decided by a cast from closer keeps its face marked.
void note_recast(FaceAccess& fa, char why) {
  if (why == kFromInside) add_reason(fa, Reason::kInsideHit);
  if (why == kFromGrazing) add_reason(fa, Reason::kGrazingHit);
}

// A sample whose every cast started inside the part (within the
// tessellation's error of a concave edge, where the facets of the wall
// beside the face cover the face's own points) is held back: the other
// samples decide. Only where a region has no other sample do the held ones
// count, as blocked (Fast.RaysThatStartInsideTheNextWallDoNotBlockAFace).
void hold(FaceAccess& fa, Tally& t, const Probe& p) {
  add_reason(fa, Reason::kInsideHit);
  if (p.wire) {
    ++t.held_wire;
  } else {
    ++t.held_interior;
    t.held_weight += p.weight;
  }
}

// A strip twin says only whether the strip reaches it: no reasons,
// occluders or records (the face's own samples give those). A twin blocked
// by a doubtful hit says nothing: it lies a few deflections from the wire,
// where the chords or grazing facets of a curved wall beside the face stop
// rays that the exact wall lets pass (tests/hybrid/test_wire_strip.cpp).
// Returns the index of the twin's last ray.
size_t tally_twin(const ClassifyContext& ctx, const SampleSet& samples,
                  const RayBundle& b, size_t i, Orientation o, Tally& t) {
  const Probe& p = b.probes[i];
  const size_t first = i;
  if (o == Orientation::kPerpendicular) ++i;
  bool free_twin = false, doubtful = false;
  for (size_t k = first; k <= i; ++k) {
    free_twin = free_twin || !b.hits[k].hit();
    doubtful = doubtful || b.recast[k] || b.offset_sensitive[k] ||
               b.crossed_back[k] || ctx.starts_inside(b.rays[k], b.hits[k]) ||
               doubts_of(ctx, b.hits[k], b.rays[k].direction, p.face).any();
  }
  if (free_twin || doubtful) return i;
  ++t.twin_blocked;
  t.twin_blocked_inset += samples.at(ctx.part, p.face, p.sample).inset;
  return i;
}

// One sample's verdict as interpret_rays keeps it.
struct Verdict {
  bool free = false;
  bool held = false;  // held back: not counted
};

// A perpendicular sample's two rays, i (+d) and i + 1 (-d). A recast
// decides the sample only where the other ray is blocked.
Verdict tally_perpendicular(const ClassifyContext& ctx, const RayBundle& b,
                            size_t i, FaceAccess& fa, Tally& t,
                            Interpretation& seen) {
  const Probe& p = b.probes[i];
  const RayHit& up = b.hits[i];
  const RayHit& down = b.hits[i + 1];
  const bool free_up = !up.hit(), free_down = !down.hit();
  const char recast_up = b.recast[i], recast_down = b.recast[i + 1];
  bool doubt = false;
  if ((recast_up || recast_down) && !(!recast_up && free_up) &&
      !(!recast_down && free_down)) {
    note_recast(fa, recast_up);
    note_recast(fa, recast_down);
    doubt = true;
  }
  const bool free_sample = free_up || free_down;
  const uint32_t probe = static_cast<uint32_t>(i);
  if (!free_sample && (ctx.starts_inside(b.rays[i], up) ||
                       ctx.starts_inside(b.rays[i + 1], down))) {
    hold(fa, t, p);
    seen.records.push_back({probe, probe, true, false, true, true, false});
    return {false, true};
  }
  t.plus_free += free_up;
  t.minus_free += free_down;
  ++t.probes;
  if (!p.wire) {
    t.free_plus_weight += free_up ? p.weight : 0;
    t.free_minus_weight += free_down ? p.weight : 0;
  }
  if (!free_sample) {
    HitDoubts du = doubts_of(ctx, up, ctx.d, p.face),
              dd = doubts_of(ctx, down, -ctx.d, p.face);
    du.inside = du.inside || b.crossed_back[i];
    dd.inside = dd.inside || b.crossed_back[i + 1];
    note(fa, du);
    note(fa, dd);
    doubt = doubt || du.any() || dd.any();
    if (up.hit()) seen.occluders[p.face].insert(up.face);
    if (down.hit()) seen.occluders[p.face].insert(down.face);
  }
  seen.records.push_back(
      {probe, probe, true, free_sample, false, doubt, false});
  return {free_sample, false};
}

// A directed sample's ray i.
Verdict tally_directed(const ClassifyContext& ctx, const RayBundle& b, size_t i,
                       Orientation o, FaceAccess& fa, Tally& t,
                       Interpretation& seen) {
  const Probe& p = b.probes[i];
  const RayHit& h = b.hits[i];
  const bool free_sample = !h.hit();
  if (b.offset_sensitive[i]) add_reason(fa, Reason::kOffsetSensitive);
  note_recast(fa, b.recast[i]);
  const uint32_t probe = static_cast<uint32_t>(i);
  if (ctx.starts_inside(b.rays[i], h)) {
    hold(fa, t, p);
    seen.records.push_back({probe, probe, false, false, true, true, false});
    return {false, true};
  }
  ++t.probes;
  bool doubt = b.offset_sensitive[i] || b.recast[i];
  if (!free_sample) {
    HitDoubts hd =
        doubts_of(ctx, h, o == Orientation::kPositive ? ctx.d : -ctx.d, p.face);
    hd.inside = hd.inside || b.crossed_back[i];
    note(fa, hd);
    doubt = doubt || hd.any();
    seen.occluders[p.face].insert(h.face);
  }
  seen.records.push_back(
      {probe, probe, false, free_sample, false, doubt, false});
  return {free_sample, false};
}

}  // namespace

Interpretation interpret_rays(const ClassifyContext& ctx,
                              const SampleSet& samples, RayBundle& b,
                              std::vector<FaceAccess>& faces) {
  Interpretation seen;
  seen.occluders.resize(ctx.part.faces.size());
  for (size_t i = 0; i < b.probes.size(); ++i) {
    const Probe& p = b.probes[i];
    FaceAccess& fa = faces[p.face];
    Tally& t = b.tallies[p.face][p.region];
    const Orientation o = samples.regions[p.face][p.region].orientation;
    if (p.twin) {
      i = tally_twin(ctx, samples, b, i, o, t);
      continue;
    }
    const Verdict v = o == Orientation::kPerpendicular
                          ? tally_perpendicular(ctx, b, i, fa, t, seen)
                          : tally_directed(ctx, b, i, o, fa, t, seen);
    if (o == Orientation::kPerpendicular) ++i;
    if (v.held) continue;
    if (p.wire) {
      ++t.wire;
      t.wire_free += v.free;
    } else {
      ++t.interior;
      t.interior_free += v.free;
      t.weight += p.weight;
      t.free_weight += v.free ? p.weight : 0;
    }
  }
  return seen;
}

}  // namespace demold::access_phases
