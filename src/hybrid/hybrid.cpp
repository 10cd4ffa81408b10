// The hybrid policy: which faces the exact path checks, and how its results
// replace the rays' (include/demold/hybrid.hpp).
#include "demold/hybrid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>

#include "demold/error.hpp"
#include "demold/projected_faces.hpp"
#include "stopwatch.hpp"

namespace demold {
namespace {

// A face's box projected on the plane across d (axes e1, e2) and its span
// along d.
struct Footprint {
  double lo1 = 1e300, hi1 = -1e300, lo2 = 1e300, hi2 = -1e300;
  double lo_d = 1e300, hi_d = -1e300;
};

Footprint footprint(const BBox& b, const Vec3& d, const Vec3& e1,
                    const Vec3& e2) {
  Footprint f;
  for (int i = 0; i < 8; ++i) {
    const Vec3 c{(i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y,
                 (i & 4) ? b.hi.z : b.lo.z};
    const double a = dot(c, e1), q = dot(c, e2), t = dot(c, d);
    f.lo1 = std::min(f.lo1, a);
    f.hi1 = std::max(f.hi1, a);
    f.lo2 = std::min(f.lo2, q);
    f.hi2 = std::max(f.hi2, q);
    f.lo_d = std::min(f.lo_d, t);
    f.hi_d = std::max(f.hi_d, t);
  }
  return f;
}

// A cylinder, cone, sphere or torus: the curved surfaces whose silhouettes
// the exact path finds exactly.
bool curved_analytic(SurfaceType t) {
  return t == SurfaceType::kCylinder || t == SurfaceType::kCone ||
         t == SurfaceType::kSphere || t == SurfaceType::kTorus;
}

// Exact lines per thin occluder of a face, and per face (spread evenly over
// its occluders' probes): each line costs a fraction of a millisecond, a
// face's sweeps tens to hundreds.
constexpr size_t kShadowProbesPerOccluder = 8;
constexpr size_t kShadowProbesPerFace = 32;

bool has_region(const FaceAccess& f, Orientation o) {
  for (const RegionAccess& r : f.regions)
    if (r.orientation == o) return true;
  return f.orientation == o;
}

}  // namespace

int exact_cost_rank(const FaceAccess& f) {
  const bool plane = f.surface == SurfaceType::kPlane;
  const bool analytic = plane || curved_analytic(f.surface);
  const bool dual = f.orientation == Orientation::kDual;
  if (!analytic) return dual ? 5 : 4;
  if (f.orientation == Orientation::kPerpendicular) return 0;
  if (dual) return 3;
  return plane ? 1 : 2;
}

void mark_thin_occluders(const PartData& part, AccessResult& access) {
  const Vec3 d = normalized(access.direction);
  const auto [e1, e2] = axes_across(d);
  const size_t n = std::min(part.faces.size(), access.faces.size());
  std::vector<Footprint> fp(n);
  ProjectedFaces projected(part, d);
  const double size = part.scale();
  const double deflection = part.deflection_or_default();
  for (size_t i = 0; i < n; ++i)
    fp[i] = footprint(part.faces[i].bbox, d, e1, e2);
  // Faces narrower than the sample spacing of the face below them (their
  // projection across d, by their boxes) can cast a shadow no sample sees.
  for (size_t i = 0; i < n; ++i) {
    FaceAccess& f = access.faces[i];
    const bool pos = has_region(f, Orientation::kPositive);
    const bool neg = has_region(f, Orientation::kNegative);
    if (!pos && !neg) continue;
    // A missed shadow only takes accessibility away: on a face the rays
    // already find blocked somewhere, it could move the fraction, not the
    // class (a free part wider than the samples' spacing stays free).
    if (f.access != Access::kFullyAccessible) continue;
    const int samples = std::max(1, f.samples);
    const double spacing = std::sqrt(part.faces[i].area / samples);
    const FaceId fid = static_cast<FaceId>(i + 1);
    bool thin = false, unprobed = false;
    std::vector<DoubtfulSample> probes;
    for (size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const FaceAccess& g = access.faces[j];
      const Footprint& a = fp[i];
      const Footprint& b = fp[j];
      const double w1 = std::min(b.hi1, a.hi1) - std::max(b.lo1, a.lo1);
      const double w2 = std::min(b.hi2, a.hi2) - std::max(b.lo2, a.lo2);
      if (w1 < 0 || w2 < 0) continue;  // no overlap across d
      const double narrow = std::min(b.hi1 - b.lo1, b.hi2 - b.lo2);
      if (narrow >= 2 * spacing) continue;
      const bool above =
          pos && b.hi_d > a.lo_d && has_region(g, Orientation::kNegative);
      const bool below =
          neg && b.lo_d < a.hi_d && has_region(g, Orientation::kPositive);
      if (!above && !below) continue;
      // Boxes overlap far more often than faces do: a narrow face standing
      // beside f, or its box's corner over f, casts no shadow on it. Only a
      // face whose triangles overlap f's, seen along d, and lie in front of
      // them, can (Hybrid.ThinOccluderOnlyWhereItsTrianglesHangOverTheFace).
      // By any depth: the shadows the rays miss are thinner than the
      // deflection, whatever the distance to the face casting them.
      const FaceId gid = static_cast<FaceId>(j + 1);
      const double depth = 1e-7 * size;
      for (const int toward : {+1, -1}) {
        if (!(toward > 0 ? above : below)) continue;
        // Only f's triangles that may face the sweep's way, and g's that
        // may face back: a ray leaving f meets first a face that looks at
        // it (kFacingSlack covers the triangles' normal error).
        if (!projected.overlap_in_front(fid, gid, depth, toward, deflection,
                                        toward, -toward))
          continue;
        thin = true;
        // Where g's triangles overlap f's, the points an exact line
        // re-decides: the rays passed beside g there, or g's shadow is not
        // real (see hybrid_sends).
        std::vector<Vec3> inner;
        const std::vector<Vec3> at =
            projected.shadow_points(fid, gid, depth, toward, deflection,
                                    kShadowProbesPerOccluder, &inner);
        if (at.empty()) unprobed = true;
        for (size_t k = 0; k < at.size(); ++k) {
          DoubtfulSample q;
          q.face = fid;
          q.point = at[k];
          q.fallback = inner[k];
          q.has_fallback = true;
          q.direction = d * static_cast<double>(toward);
          q.exact_point = false;
          q.free = true;
          q.shadow_probe = true;
          q.hit[0] = gid;
          probes.push_back(q);
        }
      }
    }
    if (!thin) continue;
    add_reason(f, Reason::kThinOccluder);
    // A face with an occluder that gave no probe (its triangles facing
    // away from the sweep) goes to the sweeps as it is.
    if (unprobed) continue;
    const size_t m = std::min(probes.size(), kShadowProbesPerFace);
    for (size_t k = 0; k < m; ++k)
      access.doubtful_samples.push_back(probes[k * probes.size() / m]);
  }
}

void mark_edge_partials(AccessResult& access) {
  for (FaceAccess& f : access.faces)
    if (f.access == Access::kPartiallyAccessible &&
        (f.accessible_fraction < 0.05 || f.accessible_fraction > 0.95))
      add_reason(f, Reason::kEdgePartial);
}

bool hybrid_sends(const FaceAccess& f) {
  if (!f.ambiguous || f.lines_confirmed > 0) return false;
  // On a face the rays find fully accessible, inside_hit means only that
  // some samples started inside the part and were held back, or decided by
  // a cast from closer: every other sample is free, and it is not sent (a
  // shadow hidden in the held samples alone would be thinner than a
  // deflection: thin_occluder still marks the face under such a lip, and the
  // lines from its shadow probes or the sweeps decide it)
  // (Hybrid.InsideHitAloneSendsOnlyFacesNotFullyAccessible).
  const bool free = f.access == Access::kFullyAccessible;
  for (const Reason why : f.ambiguity) {
    if (why == Reason::kSmallFace) continue;
    if (why == Reason::kInsideHit && free) continue;
    return true;
  }
  return false;
}

namespace {

// Reasons that doubt single samples, each re-decidable by an exact line.
// wire_only too, on a face fully (in)accessible: the wire samples the
// interior overrode must be wrong (DoubtfulSample::overridden). Not on a
// partial face: there the lines of its free side may start by the
// silhouette or a rim, where a free line proves no free area
// (ConfirmByLines.AFreeLineAloneOnARealPartSendsNoFace).
// thin_occluder too, on a face with shadow probes (mark_thin_occluders):
// the points where a thin face overlaps it, seen along d. few_samples too,
// on a face fully inaccessible: the few free samples taken as none must be
// blocked (overridden, as wire samples are).
bool about_single_samples(const FaceAccess& f, bool shadow_probes) {
  for (const Reason why : f.ambiguity)
    if (why != Reason::kNearHit && why != Reason::kGrazingHit &&
        why != Reason::kInsideHit && why != Reason::kOffsetSensitive &&
        why != Reason::kNearPerpendicular && why != Reason::kSmallFace &&
        !(why == Reason::kWireOnly &&
          f.access != Access::kPartiallyAccessible) &&
        !(why == Reason::kFewSamples &&
          f.access == Access::kFullyInaccessible) &&
        !(why == Reason::kThinOccluder && shadow_probes))
      return false;
  return true;
}

// Whether a free line from `s` has free space beside it on the face: a
// line from a point `spread` away, across d (both ways along the face's
// tangent across d, and on a face turned towards d both ways along its
// other tangent too), that is free as well; or none that is blocked (all
// unsure: nothing tells). A free line with only blocked ones or ones off
// the face around it stands alone: it runs along a face of the part and
// slips past it (OCCT's intersector finds no point on a line that lies in
// a face, as along a slot wall whose edge lies on a side plane), or it is
// tangent to its own face at the silhouette: the face is sent to the sweeps
// (ConfirmByLines.AFreeLineBesideFreeOnesSendsTheFace). Where the rays miss
// a real free patch, lines beside the free one are free too (it is wider
// than 2 spread).
bool free_around(ExactLines& lines, const DoubtfulSample& s, double spread,
                 int& cast) {
  const Vec3 d = normalized(s.direction);
  Vec3 t = cross(d, s.normal);
  std::vector<Vec3> ways;
  if (norm(t) > 0.1) {
    t = normalized(t);
    ways = {t, t * -1.0};
    if (std::abs(dot(s.normal, d)) > 0.5) {
      const Vec3 t2 = normalized(cross(s.normal, t));
      ways.push_back(t2);
      ways.push_back(t2 * -1.0);
    }
  } else {
    const auto [e1, e2] = axes_across(d);
    ways = {e1, e1 * -1.0, e2, e2 * -1.0};
  }
  bool blocked = false;
  for (const Vec3& w : ways) {
    DoubtfulSample q = s;
    q.point = s.point + w * spread;
    q.exact_point = false;
    q.has_fallback = false;
    const LineVerdict v = lines.verdict(q);
    ++cast;
    if (v == LineVerdict::kFree) return true;
    blocked = blocked || v == LineVerdict::kBlocked;
  }
  return !blocked;
}

// Whether a line's verdict is the one the rays' face result rests on.
bool agrees(const DoubtfulSample& s, LineVerdict v, Access face) {
  if (v == LineVerdict::kUnsure) return false;
  const bool free = v == LineVerdict::kFree;
  if (s.overridden) return free != s.free;
  if (!s.held) return free == s.free;
  if (face == Access::kFullyInaccessible) return !free;
  if (face == Access::kFullyAccessible) return free;
  return true;
}

// The sample as the exact path sees it. A dual cylinder, cone, sphere or
// torus is split at its silhouette (n.d = 0) into a positive and a negative
// piece, never a perpendicular one: a sample of the rays' perpendicular
// strip along its silhouette lies on one of them, and is decided, as there,
// along that piece's way (+d or -d), from the face itself
// (DoubtfulSample::by_normal). As a perpendicular one, its line would ignore
// the face and not be followed past it, and come out free where the face
// curves into it
// (ConfirmByLines.StripSamplesOfDualCylindersAndSpheresConfirmThem). Other dual
// surfaces (B-splines) are split numerically into directed pieces, a piece left
// straddling labelled by its majority: their strip samples too
// (ConfirmByLines.StripSamplesOfDualBSplinesAreDecidedAsTheirPieces).
DoubtfulSample as_exact_sees(const DoubtfulSample& s, const FaceAccess& f) {
  DoubtfulSample q = s;
  q.by_normal = s.both_ways && f.orientation == Orientation::kDual;
  // A shadow probe of a dual face (B-spline ones too) is a mesh point: by
  // the silhouette its exact foot can lie on the piece swept the other way
  // (ExactLines.AShadowProbeIsDecidedAsTheExactPathSeesIt).
  if (s.shadow_probe && f.orientation == Orientation::kDual) q.by_normal = true;
  return q;
}

// Face `f` and every region of it fully inaccessible, of type `type`.
void set_fully_inaccessible(FaceAccess& f, int type) {
  f.access = Access::kFullyInaccessible;
  f.inaccessible_type = type;
  f.accessible_fraction = 0;
  f.boundary = Boundary::kNone;
  f.element = Element::kSideCore;
  for (RegionAccess& r : f.regions) {
    r.access = Access::kFullyInaccessible;
    r.accessible_fraction = r.free_plus_fraction = r.free_minus_fraction = 0;
    r.boundary = Boundary::kNone;
    r.element = Element::kSideCore;
  }
}

}  // namespace

void confirm_by_lines(const PartData& part, AccessResult& access,
                      const ExactParams& params, ExactStats& stats) {
  if (!params.confirm_by_lines || !part.solid) return;
  const auto start = std::chrono::steady_clock::now();
  const double budget_ms =
      1e3 * params.lines_budget_fraction * params.part_timeout_s;
  // Each face's doubtful samples, in the order classify_accessibility
  // recorded them (grouped by face).
  std::vector<std::vector<size_t>> of_face(access.faces.size());
  for (size_t i = 0; i < access.doubtful_samples.size(); ++i) {
    const FaceId id = access.doubtful_samples[i].face;
    if (id >= 1 && static_cast<size_t>(id) <= of_face.size())
      of_face[static_cast<size_t>(id - 1)].push_back(i);
  }
  // The lines of the perpendicular faces start on the exact path's
  // mid-surface, half its offset body out.
  LineParams line_params;
  line_params.perpendicular_offset_relative = 0.5 * params.offset_relative;
  std::unique_ptr<ExactLines> lines;
  const double spread = params.free_line_spread_relative * part.scale();
  // Each sample's line, cast once: the witnesses, the free side and the
  // doubts below may ask for the same sample.
  std::vector<int8_t> cast_verdict(access.doubtful_samples.size(), -1);
  auto verdict = [&](size_t i, const FaceAccess& f) {
    if (cast_verdict[i] < 0) {
      if (!lines) lines = std::make_unique<ExactLines>(part, line_params);
      ++stats.lines_cast;
      cast_verdict[i] = static_cast<int8_t>(
          lines->verdict(as_exact_sees(access.doubtful_samples[i], f)));
    }
    return static_cast<LineVerdict>(cast_verdict[i]);
  };
  for (size_t fi = 0; fi < access.faces.size(); ++fi) {
    FaceAccess& f = access.faces[fi];
    const std::vector<size_t>& mine = of_face[fi];
    if (!hybrid_sends(f) || mine.empty()) continue;
    if (params.part_timeout_s > 0 && ms_since(start) > budget_ms) break;
    if (f.access == Access::kPartiallyAccessible && params.witness_lines > 0) {
      // Whatever its doubtful samples say, a face with a free and a blocked
      // point is partial: lines from its witnesses that agree with the rays
      // on both sides settle its class. A witness whose line disagrees
      // proves nothing; the next one of its side is tried.
      int need[2] = {params.witness_lines, params.witness_lines};
      int cast = 0;
      for (size_t i : mine) {
        const DoubtfulSample& s = access.doubtful_samples[i];
        if (!s.witness || need[s.free] == 0) continue;
        ++cast;
        const LineVerdict v = verdict(i, f);
        if (v != LineVerdict::kUnsure && (v == LineVerdict::kFree) == s.free)
          --need[s.free];
        if (need[0] == 0 && need[1] == 0) break;
      }
      if (need[0] == 0 && need[1] == 0) {
        f.lines_confirmed = cast;
        ++stats.lines_confirmed;
        ++stats.witnesses_confirmed;
        continue;
      }
    }
    // A partial face whose free side is its smaller one (type_if_blocked):
    // where a line blocks every free sample, no sample of it is free, and
    // it is fully inaccessible, of the type its sweeps give (type 2 still
    // goes to the sweeps, below)
    // (ConfirmByLines.APartialFaceWhoseFreeSamplesLinesBlockIsType1). Not on
    // a face with a piece no ray probes, nor one that curves into its own
    // rays.
    if (f.access == Access::kPartiallyAccessible && f.type_if_blocked > 0 &&
        !has_reason(f, Reason::kUnsampledPiece) &&
        !has_reason(f, Reason::kCurvedInBand)) {
      int blocked = 0;
      bool all = true;
      for (size_t i : mine) {
        const DoubtfulSample& s = access.doubtful_samples[i];
        if (s.held || !s.free) continue;
        if (verdict(i, f) != LineVerdict::kBlocked) {
          all = false;
          break;
        }
        ++blocked;
      }
      if (all && blocked > 0) {
        set_fully_inaccessible(f, f.type_if_blocked);
        add_reason(f, Reason::kLinesBlocked);
        ++stats.lines_blocked;
        // The rays' type 1 stands as on any face (exact_type_from_rays);
        // type 2 is theirs to doubt: the face still goes to the sweeps for
        // Eq. 2, and keeps this class should they run out of time.
        if (f.type_if_blocked == 1) {
          f.lines_confirmed = blocked;
          ++stats.lines_confirmed;
        }
        continue;
      }
    }
    // Else every doubtful sample (and a partial face's smaller side) must
    // agree.
    const auto rests_on = [&](size_t i) {
      const DoubtfulSample& s = access.doubtful_samples[i];
      return s.doubt || s.side;
    };
    const auto count = std::count_if(mine.begin(), mine.end(), rests_on);
    const bool probed = std::any_of(mine.begin(), mine.end(), [&](size_t i) {
      return access.doubtful_samples[i].shadow_probe;
    });
    if (!about_single_samples(f, probed) || count == 0 ||
        count > params.max_lines_per_face)
      continue;
    // The first line that disagrees sends the face: no need for the rest.
    bool all = true;
    for (size_t i : mine) {
      if (!rests_on(i)) continue;
      const DoubtfulSample& s = access.doubtful_samples[i];
      const LineVerdict v = verdict(i, f);
      if (agrees(s, v, f.access)) continue;
      if (spread > 0 && v == LineVerdict::kFree &&
          f.access == Access::kFullyInaccessible && !s.held &&
          !free_around(*lines, as_exact_sees(s, f), spread, stats.lines_cast)) {
        ++stats.lines_free_alone;
        continue;
      }
      all = false;
      break;
    }
    if (!all) continue;
    f.lines_confirmed = static_cast<int>(count);
    ++stats.lines_confirmed;
  }
  stats.lines_ms = ms_since(start);
}

void merge_exact(const ExactFaceResult& exact, FaceAccess& face) {
  face.source = "exact";
  face.orientation = exact.orientation;
  // The exact path does not type perpendicular faces: keep the rays' type.
  const int ray_type = face.inaccessible_type;
  face.access = exact.access;
  face.inaccessible_type = exact.access != Access::kFullyInaccessible ? 0
                           : exact.inaccessible_type ? exact.inaccessible_type
                           : ray_type                ? ray_type
                                                     : 2;
  face.boundary = exact.boundary;
  face.accessible_fraction = exact.accessible_fraction;
  face.element = exact.element;
  // Exact regions carry no triangles: lend them the rays' triangles of the
  // same orientation, so that consumers of regions keep their mesh.
  std::vector<RegionAccess> regions = exact.regions;
  for (const RegionAccess& ray : face.regions)
    for (RegionAccess& r : regions)
      if (r.orientation == ray.orientation) {
        r.triangles.insert(r.triangles.end(), ray.triangles.begin(),
                           ray.triangles.end());
        r.samples += ray.samples;
        r.wire_samples += ray.wire_samples;
        break;
      }
  face.regions = std::move(regions);
}

namespace {

// One solid's share of apply_exact: the faces it sends and their task.
struct SentFaces {
  std::vector<FaceAccess*> faces;
  ExactTask task;
};

// Before the checks: the marks, hybrid's lines, and the faces to send, in
// the order they are checked.
SentFaces select_faces(const PartData& part, AccessResult& access, Mode mode,
                       const ExactParams& params, ExactStats& stats) {
  SentFaces sent;
  mark_thin_occluders(part, access);
  mark_edge_partials(access);
  if (mode == Mode::kHybrid) confirm_by_lines(part, access, params, stats);
  for (FaceAccess& f : access.faces) {
    if (mode == Mode::kHybrid && !hybrid_sends(f)) continue;
    sent.faces.push_back(&f);
  }
  // Faces the rays find fully accessible first: if they are wrong there,
  // hybrid misses an undercut, the costly error. Then the cheapest kind
  // first: under a part budget, one dear face no longer uses up the time
  // of many cheap ones.
  auto order = [](const FaceAccess& f) {
    return 10 * (f.access != Access::kFullyAccessible) + exact_cost_rank(f);
  };
  std::stable_sort(sent.faces.begin(), sent.faces.end(),
                   [&](const FaceAccess* a, const FaceAccess* b) {
                     return order(*a) < order(*b);
                   });
  // Hybrid lends the exact path the rays' type, to stand where exact
  // confirms the class (ExactParams::type_from_rays); exact mode runs Eq. 2
  // on every face it finds fully inaccessible.
  for (FaceAccess* f : sent.faces)
    sent.task.jobs.push_back(
        {f->id, &f->occluders,
         mode == Mode::kHybrid && f->access == Access::kFullyInaccessible
             ? f->inaccessible_type
             : 0});
  sent.task.part = &part;
  sent.task.direction = access.direction;
  // The lines' time comes out of the part's budget.
  sent.task.params = params;
  // One band: the exact path's perpendicular faces are the rays'.
  sent.task.params.perpendicular_band_deg = access.params.perpendicular_band_deg;
  if (params.part_timeout_s > 0)
    sent.task.params.part_timeout_s =
        std::max(1e-3, params.part_timeout_s - 1e-3 * stats.lines_ms);
  return sent;
}

// Lines a face may cast before the sweeps change its class: 0.2-0.5 ms
// each, on the few faces where the sweeps and the rays disagree.
constexpr int kOverruleMaxLines = 24;

// After the checks: each result onto its face. In hybrid, a result that
// would open a face the rays found closed, or close one they found open,
// stands only if exact lines from the face's samples do not all side with
// the rays (sweeps_overruled).
void merge_results(const PartData& part, const Vec3& direction,
                   double perpendicular_band_deg, Mode mode,
                   const ExactParams& params, const SentFaces& sent,
                   const std::vector<ExactFaceResult>& results,
                   ExactStats& stats) {
  std::unique_ptr<ExactLines> lines;
  for (size_t i = 0; i < sent.faces.size(); ++i) {
    FaceAccess& f = *sent.faces[i];
    const ExactFaceResult& r = results[i];
    ++stats.sent;
    if (r.timed_out) {
      ++stats.timed_out;
      add_reason(f, Reason::kExactTimeout);
    } else if (r.failed || r.access == Access::kUnknown) {
      ++stats.failed;
      add_reason(f, Reason::kExactFailed);
    } else {
      const SweepChange change = mode == Mode::kHybrid && part.solid
                                     ? sweep_change(f, r)
                                     : SweepChange::kNone;
      if (change != SweepChange::kNone) {
        if (!lines) {
          LineParams lp;
          lp.perpendicular_offset_relative = 0.5 * params.offset_relative;
          lines = std::make_unique<ExactLines>(part, lp);
        }
        if (sweeps_overruled(part, *lines, f, change, direction,
                             kOverruleMaxLines, &stats.lines_cast,
                             perpendicular_band_deg)) {
          ++stats.overruled;
          add_reason(f, Reason::kSweepOverruled);
          continue;
        }
      }
      ++stats.replaced;
      merge_exact(r, f);
      if (r.type_timed_out) add_reason(f, Reason::kExactTypeTimeout);
      if (r.type_failed) add_reason(f, Reason::kExactTypeFailed);
      if (r.type_from_rays) add_reason(f, Reason::kExactTypeFromRays);
    }
  }
}

}  // namespace

std::vector<ExactStats> apply_exact(const std::vector<ExactSolid>& solids,
                                    Mode mode, const ExactParams& params,
                                    const WorkerParams& worker) {
  std::vector<ExactStats> stats(solids.size());
  if (mode == Mode::kFast) return stats;
  std::vector<SentFaces> sent(solids.size());
  std::vector<ExactTask> tasks;
  std::vector<size_t> task_of(solids.size(), solids.size());
  for (size_t s = 0; s < solids.size(); ++s) {
    if (!solids[s].part->solid) continue;
    const auto start = std::chrono::steady_clock::now();
    sent[s] = select_faces(*solids[s].part, *solids[s].access, mode, params,
                           stats[s]);
    stats[s].ms += ms_since(start);
    task_of[s] = tasks.size();
    tasks.push_back(std::move(sent[s].task));  // only its faces stay needed
  }
  std::vector<ExactRunStats> run;
  std::vector<double> task_ms;
  const std::vector<std::vector<ExactFaceResult>> results =
      run_exact_tasks(tasks, &run, &task_ms, worker);
  for (size_t s = 0; s < solids.size(); ++s) {
    if (task_of[s] == solids.size()) continue;
    const auto start = std::chrono::steady_clock::now();
    merge_results(*solids[s].part, solids[s].access->direction,
                  solids[s].access->params.perpendicular_band_deg, mode, params,
                  sent[s], results[task_of[s]], stats[s]);
    stats[s].killed = run[task_of[s]].killed;
    stats[s].crashed = run[task_of[s]].crashed;
    stats[s].ms += task_ms[task_of[s]] + ms_since(start);
  }
  return stats;
}

ExactStats apply_exact(const PartData& part, AccessResult& access, Mode mode,
                       const ExactParams& params, const WorkerParams& worker) {
  return apply_exact({{&part, &access}}, mode, params, worker)[0];
}

}  // namespace demold
