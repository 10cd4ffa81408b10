// Accessibility of every face along ±d by ray bundles (paper §3, with rays in
// place of the swept-body booleans). See README "Classes" for the meaning of
// every result and AccessParams for the tolerances.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "demold/accessibility.hpp"
#include "demold/rays.hpp"
#include "inaccessible_type.hpp"
#include "demold/ray_origin.hpp"
#include "stopwatch.hpp"

namespace demold {
namespace {

// One ray's provenance. Perpendicular samples cast two rays, +d then -d,
// stored next to each other.
struct Probe {
  uint32_t face;    // index into part.faces
  uint32_t sample;  // index into FaceData::samples, or synthetic (see below)
  int32_t region;
  bool wire;
  double weight;
  bool twin;  // a wire sample's strip twin (FaceSample::strip_twin)
};

// What one hit says beyond "blocked".
struct HitDoubts {
  bool near = false, grazing = false, inside = false;
};

// Per region tallies while rays are interpreted.
struct Tally {
  double weight = 0, free_weight = 0, free_plus_weight = 0,
         free_minus_weight = 0;
  int interior = 0, interior_free = 0, wire = 0, wire_free = 0;
  int plus_free = 0, minus_free = 0, probes = 0;
  int near_perpendicular = 0;
  int skipped_across_silhouette = 0;
  // Of those, samples beyond the band: of the other orientation outright.
  int beyond_silhouette = 0;
  // Samples whose rays all started inside the part (see `hold`).
  int held_interior = 0, held_wire = 0;
  double held_weight = 0;
  double max_abs_nd = 0;  // over the samples' exact normals
  // Strip twins of the wire samples surely blocked, and the sum of their
  // insets, mm.
  int twin_blocked = 0;
  double twin_blocked_inset = 0;
};

// The exact surface normal at each mesh triangle's centroid (FaceData::
// triangle_normals), the facet's own where a face has none.
std::vector<Vec3> exact_triangle_normals(const PartData& part) {
  std::vector<Vec3> out(part.mesh.triangle_count());
  for (size_t t = 0; t < out.size(); ++t) out[t] = part.mesh.triangle_normal(t);
  for (const FaceData& f : part.faces)
    for (size_t k = 0; k < f.triangles.size(); ++k)
      if (f.triangles[k] < out.size())
        out[f.triangles[k]] = exact_normal_at(part.mesh, f, k);
  return out;
}

}  // namespace

AccessResult classify_accessibility(const PartData& part, const RayScene& scene,
                                    const Vec3& direction,
                                    const AccessParams& params) {
  const auto start = std::chrono::steady_clock::now();
  AccessResult result;
  const Vec3 d = normalized(direction);
  result.direction = d;
  result.params = params;

  const double size = part.scale();
  const double deflection = part.deflection_or_default();
  // Where every ray starts: the one rule the release checks share.
  const ProbeOrigins origins(part, params);
  // A curved face's offset off the band (the close recasts below start
  // from fractions of it).
  const double offset = origins.curved_offset();
  const double near_hit = params.near_hit_deflections * deflection;
  auto curved_perp_offset = [&](uint32_t fi) {
    return origins.curved_perpendicular_offset(fi);
  };
  const double sin_band =
      std::sin(params.perpendicular_band_deg * M_PI / 180.0);
  const double sin_near =
      std::sin(params.near_perpendicular_deg * M_PI / 180.0);
  const double sin_grazing = std::sin(params.grazing_deg * M_PI / 180.0);
  const double sin_close_hit = std::sin(params.close_hit_deg * M_PI / 180.0);

  std::vector<std::vector<RegionAccess>> regions =
      split_regions(part, d, params);
  std::vector<int32_t> region_of_triangle(part.mesh.triangle_count(), -1);
  for (const auto& face_regions : regions)
    for (size_t r = 0; r < face_regions.size(); ++r)
      for (uint32_t t : face_regions[r].triangles)
        region_of_triangle[t] = static_cast<int32_t>(r);

  // Samples for regions the face's samples missed (a thin sliver of a dual
  // face past its silhouette): the centroids of their largest triangles.
  // Indexed after the face's own samples.
  std::vector<std::vector<FaceSample>> extra(part.faces.size());
  for (size_t fi = 0; fi < part.faces.size(); ++fi) {
    std::vector<int> count(regions[fi].size(), 0);
    for (const FaceSample& s : part.faces[fi].samples)
      if (s.triangle < region_of_triangle.size() &&
          region_of_triangle[s.triangle] >= 0 && s.interior())
        ++count[region_of_triangle[s.triangle]];
    const FaceData& face = part.faces[fi];
    for (size_t r = 0; r < regions[fi].size(); ++r) {
      constexpr int kMinRegionSamples = 3;
      if (count[r] >= kMinRegionSamples) continue;
      std::vector<uint32_t> tris = regions[fi][r].triangles;
      std::sort(tris.begin(), tris.end(), [&](uint32_t a, uint32_t b) {
        return part.mesh.triangle_area(a) > part.mesh.triangle_area(b);
      });
      const double mesh_area_scale =
          regions[fi][r].area > 0 ? 1.0 : 0.0;  // weight below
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
        s.weight = mesh_area_scale * regions[fi][r].area /
                   std::min<size_t>(tris.size(), kMinRegionSamples);
        extra[fi].push_back(s);
      }
    }
  }

  auto sample_at = [&](uint32_t fi, uint32_t si) -> const FaceSample& {
    const auto& own = part.faces[fi].samples;
    return si < own.size() ? own[si] : extra[fi][si - own.size()];
  };

  // Build the ray bundles.
  std::vector<Ray> rays;
  std::vector<Probe> probes;
  std::vector<std::vector<Tally>> tallies(part.faces.size());
  // Each face's probes are contiguous: [probe_begin[fi], probe_begin[fi+1]).
  std::vector<size_t> probe_begin(part.faces.size() + 1, 0);
  size_t expected_rays = 0;
  for (uint32_t fi = 0; fi < part.faces.size(); ++fi)
    expected_rays += 2 * (part.faces[fi].samples.size() + extra[fi].size());
  rays.reserve(expected_rays);
  probes.reserve(expected_rays);
  for (uint32_t fi = 0; fi < part.faces.size(); ++fi) {
    probe_begin[fi] = probes.size();
    tallies[fi].resize(regions[fi].size());
    const uint32_t n =
        static_cast<uint32_t>(part.faces[fi].samples.size() + extra[fi].size());
    for (uint32_t si = 0; si < n; ++si) {
      const FaceSample& s = sample_at(fi, si);
      if (s.triangle >= region_of_triangle.size()) continue;
      const int32_t r = region_of_triangle[s.triangle];
      if (r < 0) continue;
      const Orientation o = regions[fi][r].orientation;
      const double c = dot(s.normal, d);
      // A sample whose own normal lies across the silhouette from its
      // triangle's label belongs to the next region: probing it along this
      // region's direction would see its own surface curve back.
      // Samples on the outer wire within the band still face their region's
      // way: along a silhouette edge, where a shadow of a face above may
      // end, they are the only samples (occt/bug33398.step solid 3, +y:
      // face 294's corner under face 98).
      const double across = s.on_outer_wire ? 0.0 : sin_band;
      if ((o == Orientation::kPositive && c <= across) ||
          (o == Orientation::kNegative && c >= -across)) {
        if (s.strip_twin) continue;  // twins only ever qualify wire samples
        ++tallies[fi][r].skipped_across_silhouette;
        if (std::abs(c) > sin_band) ++tallies[fi][r].beyond_silhouette;
        continue;
      }
      // (Those wire samples within the band do not count here: a face's
      // edge along its silhouette is no sign that the face is near it.)
      if (o != Orientation::kPerpendicular && std::abs(c) < sin_near &&
          !(s.on_outer_wire && std::abs(c) <= sin_band) && !s.strip_twin)
        ++tallies[fi][r].near_perpendicular;
      if (!s.strip_twin)
        tallies[fi][r].max_abs_nd =
            std::max(tallies[fi][r].max_abs_nd, std::abs(c));
      const Probe p{fi, si, r, s.on_outer_wire, s.weight, s.strip_twin};
      // Sideways jitter and offsets: ray_origin.hpp (samples lie on grids,
      // CAD walls on round coordinates; a shallow wall stays sampled below
      // its rim: shallow_pocket_0p01_plate300, test_local_depth.cpp).
      if (o == Orientation::kPerpendicular) {
        const Vec3 origin = origins.origin(fi, s, d, /*perpendicular=*/true);
        rays.push_back(Ray{origin, d});
        probes.push_back(p);
        rays.push_back(Ray{origin, -d});
        probes.push_back(p);
      } else {
        const Vec3 dir = o == Orientation::kPositive ? d : -d;
        const Vec3 origin = origins.origin(fi, s, dir, /*perpendicular=*/false);
        rays.push_back(Ray{origin, dir});
        probes.push_back(p);
      }
    }
  }

  probe_begin[part.faces.size()] = probes.size();
  const auto trace_start = std::chrono::steady_clock::now();
  std::vector<RayHit> hits;
  scene.intersect(rays, hits);
  // A first hit on a facet's back within the chordal band of the origin:
  // the origin lies in a sliver between a neighbouring face's facets and its
  // exact surface, which exact geometry does not have, and the ray goes on
  // (ProbeOrigins::cross_chordal_backs). `crossed_back` keeps the rays that
  // needed it: when one of them is still blocked, the face is marked
  // "inside_hit".
  auto cross_backs = [&](const std::vector<Ray>& cast,
                         std::vector<RayHit>& cast_hits,
                         std::vector<char>* crossed) {
    result.ray_count +=
        origins.cross_chordal_backs(scene, cast, cast_hits, crossed);
  };
  // The first casts' origins, for the exact lines of doubtful samples (the
  // recasts below move some rays closer to their face).
  std::vector<Vec3> first_origin(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) first_origin[i] = rays[i].origin;
  std::vector<char> crossed_back(rays.size(), 0);
  cross_backs(rays, hits, &crossed_back);
  // Two first hits say nothing of the face, and the sample is cast again
  // from a quarter, then a sixteenth, of its offset; the first cast that
  // says more stands for it:
  // - A ray still stopped by a facet's back after the crossings started in
  //   real material: its origin, pushed out along the normal, went past a
  //   concave edge into the wall next to the face (occt/r0901_ec.stp along
  //   +z: 6 of 1900 samples of face 278, a wall of 10 000 mm2, started
  //   0.67 mm out inside ribs that stand on it, and the face came out
  //   partially accessible where exact finds it fully accessible).
  // - A ray that grazes a curved face: near a concave edge the offset can
  //   put the origin inside the exact surface of the wall next to the face
  //   but outside its chords, and the ray runs down along the facets until
  //   one of them, tilted by the triangulation, stops it (trj10_b2-oc-214
  //   along +z: face 128, a horizontal cylinder, meets an upright one, face
  //   168; its samples by their common edge grazed 168 10-18 mm down).
  // From so close a ray may start behind its own facets: those are crossed
  // as above. The face stays marked (inside_hit, grazing_hit), so hybrid
  // still checks it.
  auto starts_inside = [&](const Ray& r, const RayHit& h) {
    return h.hit() && dot(part.mesh.triangle_normal(h.triangle), r.direction) >
                          sin_grazing;
  };
  auto grazes_curved = [&](const Ray& r, const RayHit& h) {
    return h.hit() &&
           std::abs(dot(part.mesh.triangle_normal(h.triangle), r.direction)) <
               sin_grazing &&
           h.face >= 1 && static_cast<size_t>(h.face) <= part.faces.size() &&
           part.faces[h.face - 1].surface != SurfaceType::kPlane;
  };
  enum Recast : char { kNotRecast, kFromInside, kFromGrazing };
  auto doubt_of = [&](const Ray& r, const RayHit& h) {
    return starts_inside(r, h)   ? kFromInside
           : grazes_curved(r, h) ? kFromGrazing
                                 : kNotRecast;
  };
  std::vector<char> recast(rays.size(), kNotRecast);
  std::vector<char> first_doubt(rays.size(), kNotRecast);
  for (size_t i = 0; i < rays.size(); ++i)
    first_doubt[i] = doubt_of(rays[i], hits[i]);
  for (const double fraction : {0.25, 0.0625}) {
    std::vector<Ray> again;
    std::vector<size_t> which;
    for (size_t i = 0; i < rays.size(); ++i) {
      if (recast[i] || !first_doubt[i]) continue;
      const Probe& p = probes[i];
      const FaceSample& s = sample_at(p.face, p.sample);
      // The jitter lies across the normal: this is the offset itself.
      const double o_n = dot(rays[i].origin - s.point, s.normal);
      if (!(o_n > 0)) continue;
      Ray r = rays[i];
      r.origin = r.origin - s.normal * ((1 - fraction) * o_n);
      again.push_back(r);
      which.push_back(i);
    }
    if (again.empty()) break;
    std::vector<RayHit> again_hits;
    scene.intersect(again, again_hits);
    result.ray_count += again.size();
    cross_backs(again, again_hits, nullptr);
    for (size_t k = 0; k < which.size(); ++k) {
      if (doubt_of(again[k], again_hits[k]) != kNotRecast) continue;
      const size_t i = which[k];
      rays[i] = again[k];
      hits[i] = again_hits[k];
      recast[i] = first_doubt[i];
      if (recast[i] == kFromInside) crossed_back[i] = 1;
    }
  }
  // Off a curved face the rays start a few deflections out, clear of its
  // chords. Near an edge that start can lie past the neighbouring face's
  // plane, outside the part (the rim of a hole's fillet on
  // Power_Jack_PTH: its rays passed under the part, while the fillet's
  // far side blocks every point of it). A free ray is cast again from a
  // quarter and from a sixteenth of that offset: when it then meets a face
  // from the front, farther than a near hit, the face's result depends on
  // the offset and it is marked "offset_sensitive". The sixteenth catches
  // fillets smaller than the offset (a torus of occt/r103ec.stp, 1 mm
  // across, whose rays from a quarter still passed over the part's top);
  // from so close the ray may start behind its own facets, so back hits
  // within the chordal band are crossed as above. Last from the sample's
  // own point: a sample on a fillet tangent to the part's top plane, 0.4 um
  // below it (occt/r103ec.stp face 54, along -x), meets 24 mm away a land
  // of that plane 1.6 mm wide between two other fillets (faces 59 and 3),
  // as the exact line from it does; from any height above the plane its
  // ray passes over the land (exact finds the face fully inaccessible).
  // Over 54 reference runs (18 parts x +x, +y, +z) that gave 45 faces
  // exact's class and took it from none: fast's area agreement 99.68 ->
  // 99.74 %, r103ec +x 98.66 -> 99.59 %; hybrid sent 510 faces instead of
  // 538, at the same agreement (99.91 %). Samples on the outer wire
  // too: a shadow along a face's edge thinner than the offset may hold only
  // them (fillets of occt/bug33398.step solid 3 along +y, 6 mm under face
  // 98, shadowed 1-4 % in a strip along one edge). Where the face the
  // closer cast meets faces it (params.close_hit_deg, by the exact normal),
  // the sample takes that hit: over 48 reference runs that gave 52 faces
  // exact's class and took it from 2 (small tori of bug33398 with 2 % free),
  // and fast's missed undercuts went from 65 faces to 42. Judged by the
  // facet's normal (10 degrees) rather than the exact one (1 degree), it
  // left the rounded tops of facing pins (MagJack_PoE_RJ45 along +x) free.
  std::vector<Vec3> exact_normals;  // per mesh triangle, filled on first use
  auto exact_normal = [&](uint32_t t) -> const Vec3& {
    if (exact_normals.empty()) exact_normals = exact_triangle_normals(part);
    return exact_normals[t];
  };
  std::vector<char> offset_sensitive(rays.size(), 0);
  for (const double fraction : {0.25, 0.0625, 0.0}) {
    std::vector<Ray> close;
    std::vector<size_t> which;
    for (size_t i = 0; i < rays.size(); ++i) {
      const Probe& p = probes[i];
      if (hits[i].hit() || offset_sensitive[i] || recast[i] ||
          part.faces[p.face].surface == SurfaceType::kPlane ||
          regions[p.face][p.region].orientation == Orientation::kPerpendicular)
        continue;
      const FaceSample& s = sample_at(p.face, p.sample);
      Ray r = rays[i];
      r.origin = r.origin - s.normal * ((1 - fraction) * offset);
      close.push_back(r);
      which.push_back(i);
    }
    std::vector<RayHit> close_hits;
    scene.intersect(close, close_hits);
    result.ray_count += close.size();
    cross_backs(close, close_hits, nullptr);
    for (size_t k = 0; k < which.size(); ++k) {
      const RayHit& h = close_hits[k];
      if (!h.hit() || h.t <= near_hit) continue;
      const double cn =
          dot(part.mesh.triangle_normal(h.triangle), close[k].direction);
      if (cn < -sin_grazing) {
        offset_sensitive[which[k]] = 1;
        // A face that really faces the ray is a sure blocker: the full
        // offset started the ray beside it (past a neighbouring face's
        // plane, or above a fillet's top), and the sample is blocked. A
        // wall along d is not, though the triangulation tilts its facets by
        // degrees (ec_soapbox-A face 45): hence the exact normal.
        if (dot(exact_normal(h.triangle), close[k].direction) <
            -sin_close_hit) {
          hits[which[k]] = h;
          rays[which[k]] = close[k];
        }
      }
    }
  }
  result.rays_ms = ms_since(trace_start);
  result.ray_count += rays.size();

  result.faces.resize(part.faces.size());
  // First-hit faces per face: what the report lists as occluders.
  std::vector<std::set<FaceId>> occluders(part.faces.size());

  auto planar = [&](FaceId id) {
    return id >= 1 && static_cast<size_t>(id) <= part.faces.size() &&
           part.faces[id - 1].surface == SurfaceType::kPlane;
  };
  auto doubts_of = [&](const RayHit& h, const Vec3& dir, uint32_t source) {
    HitDoubts doubt;
    if (!h.hit()) return doubt;
    const double cn = dot(part.mesh.triangle_normal(h.triangle), dir);
    // A near hit is within the tessellation error only where a mesh is not
    // exact: between two planar faces it is as sure as any other.
    doubt.near = h.t < near_hit && !(planar(source + 1) && planar(h.face));
    // A grazing hit inside a planar face's facet is a hit on the exact
    // surface; on a curved face, or at a facet's edge, a small change could
    // let the ray pass.
    doubt.grazing = std::abs(cn) < sin_grazing &&
                    (!planar(h.face) || h.edge_closeness < 1e-2f);
    doubt.inside = cn > sin_grazing;  // still inside after every crossing
    return doubt;
  };
  auto note = [&](FaceAccess& f, const HitDoubts& doubt) {
    if (doubt.near) add_reason(f, "near_hit");
    if (doubt.grazing) add_reason(f, "grazing_hit");
    if (doubt.inside) add_reason(f, "inside_hit");
  };
  auto record_occluder = [&](uint32_t fi, const RayHit& h) {
    if (h.hit()) occluders[fi].insert(h.face);
  };

  // A sample decided by a cast again from closer keeps its face marked.
  auto note_recast = [&](FaceAccess& fa, char why) {
    if (why == kFromInside) add_reason(fa, "inside_hit");
    if (why == kFromGrazing) add_reason(fa, "grazing_hit");
  };
  // A sample whose every cast started inside the part (within the
  // tessellation's error of a concave edge, where the facets of the wall
  // beside the face cover the face's own points: ec_soapbox-A.stp face 70
  // along +z, whose samples within 0.1 mm of the foot of a rim all met the
  // rim's inside) is held back: the other samples decide. Only where a
  // region has no other sample do the held ones count, as blocked.
  auto hold = [&](FaceAccess& fa, Tally& t, const Probe& p) {
    add_reason(fa, "inside_hit");
    if (p.wire) {
      ++t.held_wire;
    } else {
      ++t.held_interior;
      t.held_weight += p.weight;
    }
  };
  // Every sample's record for hybrid's exact lines (confirm_by_lines);
  // those not doubtful are kept below only for a partial face's side or as
  // its witnesses. Compact: a part has tens of thousands of samples and
  // keeps a few; the full DoubtfulSample is made only for those (as one
  // per sample, the records took most of this function's time on small
  // parts, in reallocation and page faults).
  struct Record {
    uint32_t probe;  // index into probes
    uint32_t ray;    // its (first) ray
    bool perpendicular, free, held, doubt, overridden;
  };
  std::vector<Record> records;
  auto record = [&](const Probe& p, size_t i, bool perpendicular,
                    bool free_sample, bool held, bool doubt) {
    records.push_back({static_cast<uint32_t>(&p - probes.data()),
                       static_cast<uint32_t>(i), perpendicular, free_sample,
                       held, doubt, false});
  };
  auto probe_of = [&](const Record& q) -> const Probe& {
    return probes[q.probe];
  };
  auto face_of = [&](const Record& q) -> size_t { return probe_of(q).face; };
  auto normal_of = [&](const Record& q) {
    return sample_at(probe_of(q).face, probe_of(q).sample).normal;
  };
  auto direction_of = [&](const Record& q) {
    return q.perpendicular ? d : rays[q.ray].direction;
  };
  auto exact_point = [&](const Record& q) {
    const Probe& p = probe_of(q);
    return p.sample < part.faces[p.face].samples.size() ||
           part.faces[p.face].surface == SurfaceType::kPlane;
  };
  auto interior = [&](const Record& q) {
    const Probe& p = probe_of(q);
    return sample_at(p.face, p.sample).interior() && exact_point(q);
  };
  auto sample_of = [&](const Record& r) {
    const Probe& p = probe_of(r);
    const FaceSample& s = sample_at(p.face, p.sample);
    DoubtfulSample q;
    q.face = part.faces[p.face].id;
    // The rays' sideways jitter (across the normal), not their offset.
    const Vec3 shift = first_origin[r.ray] - s.point;
    q.point = s.point + (shift - s.normal * dot(shift, s.normal));
    q.normal = s.normal;
    q.direction = direction_of(r);
    q.both_ways = r.perpendicular;
    q.hit[0] = hits[r.ray].face;
    if (r.perpendicular) q.hit[1] = hits[r.ray + 1].face;
    q.exact_point = exact_point(r);
    q.doubt = r.doubt;
    q.free = r.free;
    q.held = r.held;
    q.overridden = r.overridden;
    return q;
  };
  auto any = [](const HitDoubts& h) { return h.near || h.grazing || h.inside; };
  for (size_t i = 0; i < probes.size(); ++i) {
    const Probe& p = probes[i];
    FaceAccess& fa = result.faces[p.face];
    Tally& t = tallies[p.face][p.region];
    const Orientation o = regions[p.face][p.region].orientation;
    bool free_sample;
    if (p.twin) {
      // Only whether the strip reaches it: no reasons, occluders or
      // records (the face's own samples give those). A twin blocked by a
      // doubtful hit says nothing: it lies a few deflections from the
      // wire, where the chords of a curved wall beside the face, or its
      // grazing facets, stop rays that the exact wall lets pass
      // (occt/trj10_b2-oc-214.stp along +z, faces 53 and 55).
      const size_t first = i;
      if (o == Orientation::kPerpendicular) ++i;
      bool free_twin = false, doubtful = false;
      for (size_t k = first; k <= i; ++k) {
        free_twin = free_twin || !hits[k].hit();
        doubtful = doubtful || recast[k] || offset_sensitive[k] ||
                   crossed_back[k] || starts_inside(rays[k], hits[k]) ||
                   any(doubts_of(hits[k], rays[k].direction, p.face));
      }
      if (free_twin || doubtful) continue;
      ++t.twin_blocked;
      t.twin_blocked_inset += sample_at(p.face, p.sample).inset;
      continue;
    }
    if (o == Orientation::kPerpendicular) {
      const RayHit& up = hits[i];
      const RayHit& down = hits[i + 1];
      ++i;
      const bool free_up = !up.hit(), free_down = !down.hit();
      // A recast decides the sample only where the other ray is blocked.
      bool doubt = false;
      if ((recast[i - 1] || recast[i]) && !(!recast[i - 1] && free_up) &&
          !(!recast[i] && free_down)) {
        note_recast(fa, recast[i - 1]);
        note_recast(fa, recast[i]);
        doubt = true;
      }
      free_sample = free_up || free_down;
      if (!free_sample &&
          (starts_inside(rays[i - 1], up) || starts_inside(rays[i], down))) {
        hold(fa, t, p);
        record(p, i - 1, true, false, true, true);
        continue;
      }
      t.plus_free += free_up;
      t.minus_free += free_down;
      ++t.probes;
      if (!p.wire) {
        t.free_plus_weight += free_up ? p.weight : 0;
        t.free_minus_weight += free_down ? p.weight : 0;
      }
      if (!free_sample) {
        HitDoubts du = doubts_of(up, d, p.face),
                  dd = doubts_of(down, -d, p.face);
        du.inside = du.inside || crossed_back[i - 1];
        dd.inside = dd.inside || crossed_back[i];
        note(fa, du);
        note(fa, dd);
        doubt = doubt || any(du) || any(dd);
        record_occluder(p.face, up);
        record_occluder(p.face, down);
      }
      record(p, i - 1, true, free_sample, false, doubt);
    } else {
      const RayHit& h = hits[i];
      free_sample = !h.hit();
      if (offset_sensitive[i]) add_reason(fa, "offset_sensitive");
      note_recast(fa, recast[i]);
      if (starts_inside(rays[i], h)) {
        hold(fa, t, p);
        record(p, i, false, false, true, true);
        continue;
      }
      ++t.probes;
      bool doubt = offset_sensitive[i] || recast[i];
      if (!free_sample) {
        HitDoubts hd =
            doubts_of(h, o == Orientation::kPositive ? d : -d, p.face);
        hd.inside = hd.inside || crossed_back[i];
        note(fa, hd);
        doubt = doubt || any(hd);
        record_occluder(p.face, h);
      }
      record(p, i, false, free_sample, false, doubt);
    }
    if (p.wire) {
      ++t.wire;
      t.wire_free += free_sample;
    } else {
      ++t.interior;
      t.interior_free += free_sample;
      t.weight += p.weight;
      t.free_weight += free_sample ? p.weight : 0;
    }
  }

  // Appends the sweeps of face fi's regions (Eq. 2), one a region, whose
  // columns are the region's ray origins.
  auto add_sweeps = [&](size_t fi, const std::vector<RegionAccess>& rs,
                        std::vector<SweepJob>& jobs,
                        std::vector<size_t>& job_face) {
    for (size_t r = 0; r < rs.size(); ++r) {
      std::vector<SweepColumn> columns;
      std::vector<bool> wire;
      for (size_t i = probe_begin[fi]; i < probe_begin[fi + 1]; ++i) {
        if (probes[i].region != static_cast<int32_t>(r)) continue;
        columns.push_back({rays[i].origin});
        wire.push_back(probes[i].wire);
        if (rs[r].orientation == Orientation::kPerpendicular) ++i;
      }
      if (columns.empty()) continue;
      // A wire sample's ray starts on the face's edge. Where that edge lies
      // in a face of the part along d (a slot's wall whose edge is on the
      // part's side plane), the ray grazes that face, and its hits and
      // gaps there are noise: the free space it found, linked in, made the
      // face type 2. Moved in by a deflection, 12 faces of exact's type 1
      // over the 54 reference runs came out type 1 (21 left), none of its
      // type 2 lost. Not on perpendicular regions: their two-sided columns,
      // moved, made a face of exact's type 1 (Power_Jack_PTH.step +x, face
      // 27) type 2.
      if (rs[r].orientation != Orientation::kPerpendicular)
        inset_wire_columns(columns, wire, d, deflection);
      SweepParams sp;
      sp.direction = rs[r].orientation == Orientation::kNegative ? -d : d;
      sp.two_sided = rs[r].orientation == Orientation::kPerpendicular;
      // The offset along a curved face's normal moves its columns across d,
      // out past its silhouette where the normal turns across d: there they
      // run beside the sweep, not in it, and their free space made 14 faces
      // of exact's type 1 (54 reference runs) type 2, none of type 2 right.
      if (!sp.two_sided)
        keep_columns_over_face(scene, columns, sp.direction, part.faces[fi].id);
      sp.step = 1e-5 * size;
      sp.overlap = deflection;
      jobs.push_back({std::move(columns), sp});
      job_face.push_back(fi);
    }
  };
  // Faces with an unsampled piece, and that piece's orientation.
  std::vector<std::pair<FaceId, Orientation>> unsampled_pieces;
  // Per face and region, where the interior overrode the wire samples
  // (wire_only, no strip): the interior's verdict, 1 free, 0 blocked; else
  // -1.
  std::vector<std::vector<int8_t>> wire_override(part.faces.size());
  // Per face and region, whether its few free samples were taken as none
  // (few_samples on a region the rays call fully inaccessible).
  std::vector<std::vector<char>> few_free_taken(part.faces.size());
  // The sweeps of the fully inaccessible faces' regions (Eq. 2), and whose.
  std::vector<SweepJob> sweeps;
  std::vector<size_t> sweep_face;
  for (size_t fi = 0; fi < part.faces.size(); ++fi) {
    const FaceData& face = part.faces[fi];
    FaceAccess& fa = result.faces[fi];
    fa.id = face.id;
    fa.surface = face.surface;
    fa.area = face.area;
    std::vector<RegionAccess>& rs = regions[fi];
    wire_override[fi].assign(rs.size(), -1);
    few_free_taken[fi].assign(rs.size(), 0);
    if (rs.empty()) {
      // Meshing failed (a sliver face, mostly): nothing to probe. Reported
      // as null and left to the exact path.
      fa.orientation = Orientation::kUnknown;
      fa.access = Access::kUnknown;
      fa.element = Element::kUnknown;
      add_reason(fa, "no_samples");
      continue;
    }
    double weight = 0, free_weight = 0;
    double face_region_area = 0;
    // The length of outer wire each wire sample stands for, mm.
    int wire_count = 0;
    for (const FaceSample& s : face.samples) wire_count += s.on_outer_wire;
    const double wire_spacing =
        wire_count > 0 ? face.outer_wire_length / wire_count : 0.0;
    for (const RegionAccess& reg : rs) face_region_area += reg.area;
    int nonperp_wire = 0, nonperp_wire_free = 0;
    int n_full = 0, n_none = 0, n_known = 0;
    std::set<Orientation> orientations;
    std::set<Element> elements;
    for (size_t r = 0; r < rs.size(); ++r) {
      RegionAccess& reg = rs[r];
      Tally t = tallies[fi][r];
      if (t.interior + t.wire == 0) {
        // Only held samples: blocked, as they were hit.
        t.interior = t.held_interior;
        t.wire = t.held_wire;
        t.weight = t.held_weight;
        t.probes = t.held_interior + t.held_wire;
      }
      orientations.insert(reg.orientation);
      reg.samples = t.interior;
      reg.wire_samples = t.wire;
      const int total = t.interior + t.wire;
      const int total_free = t.interior_free + t.wire_free;
      if (total == 0) {
        reg.access = Access::kUnknown;
        reg.element = Element::kSideCore;
        add_reason(fa, "no_samples");
        continue;
      }
      ++n_known;
      // Samples just inside the outer wire weigh no area. Where only they
      // disagree with every interior sample, the free (or blocked) part is
      // a strip along the boundary narrower than the sample spacing, which
      // the exact path, by area, may call none (mfcad parts: pocket floors
      // under lips that end right above their edges): the interior decides
      // and the face is marked "wire_only". But a shadow that also reaches
      // a wire sample's twin, deeper in (surely: no doubtful hit), is a
      // strip wider than the twin's inset, a hundred slivers, which the
      // exact path finds (occt/trj10_b2-oc-214.stp along +y: strips 1-2 %
      // of faces of up to 300 mm2, under lips along their edges). The face
      // is then partial, marked "wire_strip" too, and its free fraction
      // leaves out the strip as far as the twins see it (a lower bound).
      // Not the other way: faces blocked inside but with free twins (tori
      // in the holes of occt/r103ec.stp) are fully inaccessible by exact.
      const int interior_blocked = t.interior - t.interior_free;
      const int wire_blocked = t.wire - t.wire_free;
      int counted = total, counted_free = total_free;
      double strip_fraction = -1;  // of the region, where a strip is found
      if (t.interior > 0 && ((t.interior_free == 0 && t.wire_free > 0) ||
                             (interior_blocked == 0 && wire_blocked > 0))) {
        add_reason(fa, "wire_only");
        if (interior_blocked == 0 && t.twin_blocked > 0 && reg.area > 0) {
          add_reason(fa, "wire_strip");
          strip_fraction =
              std::min(0.5, t.twin_blocked_inset * wire_spacing / reg.area);
        } else {
          counted = t.interior;
          counted_free = t.interior_free;
          wire_override[fi][r] = t.interior_free > 0 ? 1 : 0;
        }
      }
      // A free part resting on fewer than min_partial_samples samples, the
      // rest of many blocked, is below what the samples resolve. A ray
      // through the chordal gap along a curved edge is the usual cause
      // (occt/screw.step face 1 along +y: one sample by the head's rim,
      // whose ray slips past face 2's chords, where every OCCT line meets
      // face 2). Taken as none: over 48 reference runs 51 faces got exact's
      // class and none lost it. The face stays marked "few_samples", and
      // hybrid's lines re-decide those samples (below). Never the other
      // way: a few blocked samples make no face fully accessible.
      const bool few_free =
          counted_free > 0 && total_free < params.min_partial_samples &&
          counted - counted_free >= params.min_partial_samples;
      if (few_free) {
        counted_free = 0;
        t.free_weight = t.free_plus_weight = t.free_minus_weight = 0;
        t.plus_free = t.minus_free = 0;
        add_reason(fa, "few_samples");
        few_free_taken[fi][r] = 1;
      }
      if (counted_free == counted) {
        reg.access = Access::kFullyAccessible;
        ++n_full;
      } else if (counted_free == 0) {
        reg.access = Access::kFullyInaccessible;
        ++n_none;
      } else {
        reg.access = Access::kPartiallyAccessible;
        if (std::min(total_free, total - total_free) <
            params.min_partial_samples)
          add_reason(fa, "few_samples");
      }
      reg.accessible_fraction = few_free ? 0.0
                                : t.weight > 0
                                    ? t.free_weight / t.weight
                                    : static_cast<double>(total_free) / total;
      if (strip_fraction >= 0 && !few_free)
        reg.accessible_fraction = 1 - strip_fraction;
      if (reg.orientation == Orientation::kPerpendicular && t.weight > 0) {
        reg.free_plus_fraction = t.free_plus_weight / t.weight;
        reg.free_minus_fraction = t.free_minus_weight / t.weight;
      }
      if (reg.access == Access::kPartiallyAccessible &&
          reg.orientation != Orientation::kPerpendicular) {
        if (t.wire == 0) {
          add_reason(fa, "no_wire_samples");
        } else {
          reg.boundary = t.wire_free == 0
                             ? Boundary::kOuterBoundaryInaccessible
                             : Boundary::kPartialOuterBoundaryAccessible;
        }
      }
      if (reg.orientation != Orientation::kPerpendicular) {
        nonperp_wire += t.wire;
        nonperp_wire_free += t.wire_free;
        // A plane's normal is exact: its orientation cannot flip.
        if (2 * t.near_perpendicular >= t.probes && t.probes > 0 &&
            face.surface != SurfaceType::kPlane)
          add_reason(fa, "near_perpendicular");
      }
      // A curved perpendicular face is probed from points
      // curved_perp_offset out; on a face not much larger than that (a tiny
      // hole's wall), those points can lie off the face's own columns.
      if (reg.orientation == Orientation::kPerpendicular &&
          face.surface != SurfaceType::kPlane &&
          curved_perp_offset(static_cast<uint32_t>(face.id - 1)) >
              0.1 * std::sqrt(std::max(face.area, 0.0)))
        add_reason(fa, "small_face");
      // A curved face within the band but not ruled along d (its normal
      // swings across half the band or more: a wall of 5 m radius on
      // ec_soapbox-A) can curve into its own rays, at grazing angles, over
      // a depth near the offsets. The exact path takes it as ruled (no face
      // shadows itself); the rays see its curvature. Which answer a sample
      // gets then hangs on the offset. Only where the band holds most of the
      // face: the strip along a dual face's silhouette always spans the
      // band, but is a sliver the exact split does not even keep, and
      // sending every dual cylinder, cone and torus for it cost most of the
      // exact time on Bottom.brep.
      if (reg.orientation == Orientation::kPerpendicular &&
          face.surface != SurfaceType::kPlane &&
          t.max_abs_nd >= 0.5 * sin_band && 2 * reg.area >= face_region_area)
        add_reason(fa, "curved_in_band");
      reg.element = region_element(reg, t.plus_free == t.probes,
                                   t.minus_free == t.probes);
      elements.insert(reg.element);
      weight += t.weight;
      free_weight += strip_fraction >= 0 && !few_free
                         ? reg.accessible_fraction * t.weight
                         : t.free_weight;
      fa.samples += t.interior;
      fa.wire_samples += t.wire;
    }

    // Samples whose normals lie beyond the band across the silhouette from
    // their region, on a face with no region of their orientation: a piece
    // past the silhouette narrower than the triangles, which the regions
    // (by the triangles' normals) miss and no ray probes. occt/r0901_ec.stp
    // face 80 along +x, a cylinder of radius 104 mm, is negative but for a
    // strip 1 mm wide along its edge, 11 mm2 that face 348 shadows.
    for (size_t r = 0; r < rs.size(); ++r) {
      if (tallies[fi][r].beyond_silhouette == 0) continue;
      const Orientation across = rs[r].orientation == Orientation::kPositive
                                     ? Orientation::kNegative
                                     : Orientation::kPositive;
      if (!orientations.count(across)) {
        add_reason(fa, "unsampled_piece");
        unsampled_pieces.push_back({face.id, across});
      }
    }
    fa.orientation =
        orientations.size() == 1 ? *orientations.begin() : Orientation::kDual;
    if (n_known == 0) {
      fa.access = Access::kUnknown;
    } else if (n_full == n_known) {
      fa.access = Access::kFullyAccessible;
    } else if (n_none == n_known) {
      fa.access = Access::kFullyInaccessible;
    } else {
      fa.access = Access::kPartiallyAccessible;
    }
    fa.accessible_fraction =
        weight > 0 ? free_weight / weight
                   : (fa.access == Access::kFullyAccessible ? 1.0 : 0.0);
    if (fa.access == Access::kPartiallyAccessible && nonperp_wire > 0 &&
        fa.orientation != Orientation::kPerpendicular)
      fa.boundary = nonperp_wire_free == 0
                        ? Boundary::kOuterBoundaryInaccessible
                        : Boundary::kPartialOuterBoundaryAccessible;
    if (elements.count(Element::kSideCore) || elements.empty())
      fa.element = Element::kSideCore;
    else if (elements.size() == 1)
      fa.element = *elements.begin();
    else
      fa.element = Element::kCoreCavity;

    fa.occluders.assign(occluders[fi].begin(), occluders[fi].end());
    if (fa.access == Access::kFullyInaccessible) {
      // Type 1 only if every region's sweep is cut off by the part: the
      // sweeps of all faces are traced together at the end.
      fa.inaccessible_type = 1;
      add_sweeps(fi, rs, sweeps, sweep_face);
    }
    fa.regions = std::move(rs);
  }
  // An unsampled piece can shadow the faces beside it as well: its surface
  // rises within the chordal error, where the rays pass under its chords.
  // On r0901_ec.stp along +x, the strip of face 80 past its silhouette
  // shadows 4 % of face 246 and 1 % of face 348, both its neighbours, which
  // the rays find fully accessible. A piece facing +d meets the rays of
  // faces looking along -d (negative or perpendicular), and the reverse.
  for (const auto& [id, piece] : unsampled_pieces)
    for (const FaceId n : part.graph.neighbours(id)) {
      if (n < 1 || static_cast<size_t>(n) > result.faces.size()) continue;
      FaceAccess& f = result.faces[n - 1];
      if (f.access != Access::kFullyAccessible) continue;
      const Orientation facing = piece == Orientation::kPositive
                                     ? Orientation::kNegative
                                     : Orientation::kPositive;
      bool meets = f.orientation == facing ||
                   f.orientation == Orientation::kPerpendicular;
      for (const RegionAccess& r : f.regions)
        meets = meets || r.orientation == facing ||
                r.orientation == Orientation::kPerpendicular;
      if (meets) add_reason(f, "beside_unsampled_piece");
    }
  // The samples hybrid's lines re-decide: each face's doubtful ones, and on
  // a partial face that has some, every sample of its smaller side (free or
  // blocked): the class rests on that side as much as on the doubts. And of
  // every partial face, a few plain interior samples of each side, spread
  // over its samples: lines that agree on both sides prove it partial.
  {
    const size_t n = result.faces.size();
    std::vector<int> doubts(n, 0), free(doubts), blocked(doubts);
    std::vector<int> plain_free(n, 0), plain_blocked(n, 0);
    // Not by the silhouette: a free line from where the surface turns along
    // d proves no free area (sparkfun/Power_Jack_PTH.step along +x, face
    // 23: a dual torus whose only free lines start in its perpendicular
    // strips or at n.d < 0.01; exact finds it fully inaccessible). So only
    // samples of directed regions that face d by the near-perpendicular
    // angle, or of faces perpendicular as a whole.
    auto plain = [&](const Record& q) {
      if (q.doubt || q.held || !interior(q)) return false;
      if (q.perpendicular)
        return result.faces[face_of(q)].orientation ==
               Orientation::kPerpendicular;
      return std::abs(dot(normal_of(q), direction_of(q))) >= sin_near;
    };
    // On a face marked near_perpendicular, its samples in the band are
    // doubtful too: the rays run almost along the surface there, and an
    // exact line re-decides each.
    for (Record& q : records) {
      const FaceAccess& f = result.faces[face_of(q)];
      if (!q.perpendicular && !q.held &&
          std::abs(dot(normal_of(q), direction_of(q))) < sin_near &&
          has_reason(f, "near_perpendicular"))
        q.doubt = true;
    }
    // Where a region's interior overrode its wire samples (wire_only, no
    // strip), its class rests on the wire samples of the other verdict
    // being wrong: each is doubtful, and its line must say the opposite of
    // its ray (a free wire sample under a lip, whose ray slipped through
    // the chords of the lip's rim). So where a region's few free samples
    // were taken as none: each must be blocked. Without these lines hybrid
    // sent every such face to the sweeps: over 42 runs (7 parts x 6
    // directions) the lines keep 58 of them, 56 on
    // sparkfun/2x20_P2.54mm_Socket_SMD_RA.stp (pin faces by a shoulder, 14 a
    // run along +y, -y, +z and -z), and exact finds all 58 fully
    // inaccessible.
    for (Record& q : records) {
      const Probe& p = probe_of(q);
      if (q.held || p.region < 0) continue;
      const size_t reg = static_cast<size_t>(p.region);
      const std::vector<int8_t>& o = wire_override[p.face];
      const std::vector<char>& taken = few_free_taken[p.face];
      if ((p.wire && reg < o.size() && o[reg] >= 0 &&
           q.free != (o[reg] == 1)) ||
          (q.free && reg < taken.size() && taken[reg]))
        q.doubt = q.overridden = true;
    }
    for (const Record& q : records) {
      const size_t fi = face_of(q);
      doubts[fi] += q.doubt;
      if (!q.held) ++(q.free ? free : blocked)[fi];
      if (plain(q)) ++(q.free ? plain_free : plain_blocked)[fi];
    }
    const int keep = std::max(0, params.witnesses_per_side);
    std::vector<int> seen_free(n, 0), seen_blocked(n, 0);
    for (const Record& r : records) {
      const size_t fi = face_of(r);
      const bool partial =
          result.faces[fi].access == Access::kPartiallyAccessible;
      bool witness = false;
      if (partial && plain(r)) {
        // Every (count / keep)-th plain sample of its side.
        const int count = r.free ? plain_free[fi] : plain_blocked[fi];
        int& seen = (r.free ? seen_free : seen_blocked)[fi];
        witness = keep > 0 && (static_cast<long>(seen) * keep) % count <
                                  static_cast<long>(keep);
        ++seen;
      }
      const bool side =
          doubts[fi] && partial && !r.doubt && !r.held &&
          (r.free ? free[fi] <= blocked[fi] : blocked[fi] < free[fi]);
      if (!r.doubt && !side && !witness) continue;
      DoubtfulSample q = sample_of(r);
      q.witness = witness;
      q.side = side;
      result.doubtful_samples.push_back(q);
    }
  }
  // A partial face whose free side is the smaller one has every free
  // sample listed above (as doubtful or of its side): where hybrid's lines
  // block each of them, the face is fully inaccessible (confirm_by_lines).
  // Its type for that case, by the sweeps of a fully inaccessible face,
  // traced in one bundle with theirs.
  {
    const size_t fully = sweeps.size();
    std::vector<char> free_side(result.faces.size(), 0);
    for (const DoubtfulSample& q : result.doubtful_samples)
      if (q.side && q.free && q.face >= 1 &&
          static_cast<size_t>(q.face) <= free_side.size())
        free_side[static_cast<size_t>(q.face - 1)] = 1;
    for (size_t fi = 0; fi < result.faces.size(); ++fi) {
      FaceAccess& fa = result.faces[fi];
      if (!free_side[fi] || fa.access != Access::kPartiallyAccessible) continue;
      fa.type_if_blocked = 1;
      add_sweeps(fi, fa.regions, sweeps, sweep_face);
    }
    const std::vector<int> types = inaccessible_types(scene, part.mesh, sweeps);
    // A sweep that tells no type (0) leaves the face to its other regions'
    // sweeps, as one that finds type 1.
    for (size_t k = 0; k < types.size(); ++k) {
      if (types[k] != 2) continue;
      FaceAccess& fa = result.faces[sweep_face[k]];
      (k < fully ? fa.inaccessible_type : fa.type_if_blocked) = 2;
    }
  }
  result.classify_ms = ms_since(start) - result.rays_ms;
  return result;
}

}  // namespace demold
