// Region and face classes from the rays' tallies (paper §3.2: accessible,
// inaccessible or partial, the outer-boundary condition, the mold element),
// and the reasons that mark a face ambiguous where the samples cannot
// resolve it (tests/classify/test_ray_tallies.cpp).
#include <algorithm>
#include <cmath>
#include <set>

#include "classify_phases.hpp"

namespace demold::access_phases {
namespace {

// What a face's regions add up to.
struct FaceTotals {
  double weight = 0, free_weight = 0;
  int nonperp_wire = 0, nonperp_wire_free = 0;
  int n_full = 0, n_none = 0, n_known = 0;
  std::set<Orientation> orientations;
  std::set<Element> elements;
};

// The counts a region's class rests on: all its samples, or only the
// interior where the interior overrode the wire samples. Samples just
// inside the outer wire weigh no area: where only they disagree with every
// interior sample, the free (or blocked) part is a strip along the boundary
// narrower than the sample spacing, and the interior decides ("wire_only").
// But a shadow that also reaches a wire sample's twin, deeper in (surely: no
// doubtful hit), is a strip wider than the twin's inset: the region is then
// partial ("wire_strip" too), its free fraction leaving out the strip as far
// as the twins see it (a lower bound). Not the other way: blocked inside with
// free twins stays fully inaccessible (tests/hybrid/test_wire_strip.cpp,
// ClassifyAccessibility.WireSamplesTheInteriorOverridesAreDoubtful).
struct Counted {
  int counted, counted_free;
  double strip_fraction = -1;  // of the region, where a strip is found
};

Counted counted_samples(const Tally& t, const RegionAccess& reg,
                        double wire_spacing, FaceAccess& fa,
                        int8_t& wire_override) {
  Counted c{t.interior + t.wire, t.interior_free + t.wire_free};
  const int interior_blocked = t.interior - t.interior_free;
  const int wire_blocked = t.wire - t.wire_free;
  if (t.interior > 0 && ((t.interior_free == 0 && t.wire_free > 0) ||
                         (interior_blocked == 0 && wire_blocked > 0))) {
    add_reason(fa, Reason::kWireOnly);
    if (interior_blocked == 0 && t.twin_blocked > 0 && reg.area > 0) {
      add_reason(fa, Reason::kWireStrip);
      c.strip_fraction =
          std::min(0.5, t.twin_blocked_inset * wire_spacing / reg.area);
    } else {
      c.counted = t.interior;
      c.counted_free = t.interior_free;
      wire_override = t.interior_free > 0 ? 1 : 0;
    }
  }
  return c;
}

// The reasons a region's geometry gives: near_perpendicular where half its
// directed samples lie within near_perpendicular_deg of perpendicular (not on
// a plane, whose normal is exact); small_face where a curved perpendicular
// face is not much larger than its probes' offset (they can lie off its own
// columns); curved_in_band where a curved face mostly within the band is not
// ruled along d (its normal swings across half the band or more) and can
// curve into its own rays (Hybrid.CurvedWallWithinTheBandIsSentOnlyWhenNot
// RuledAlongD), but not for the strip along a dual face's silhouette, which
// always spans the band (Hybrid.SilhouetteStripsOfADualFaceAreNotCurvedInBand).
void note_region_geometry(const ClassifyContext& ctx, const FaceData& face,
                          const RegionAccess& reg, const Tally& t,
                          double face_region_area, FaceAccess& fa) {
  if (reg.orientation != Orientation::kPerpendicular) {
    if (2 * t.near_perpendicular >= t.probes && t.probes > 0 &&
        face.surface != SurfaceType::kPlane)
      add_reason(fa, Reason::kNearPerpendicular);
    return;
  }
  if (face.surface == SurfaceType::kPlane) return;
  if (ctx.curved_perp_offset(static_cast<uint32_t>(face.id - 1)) >
      0.1 * std::sqrt(std::max(face.area, 0.0)))
    add_reason(fa, Reason::kSmallFace);
  if (t.max_abs_nd >= 0.5 * ctx.sin_band && 2 * reg.area >= face_region_area)
    add_reason(fa, Reason::kCurvedInBand);
}

// Region r of face fi from its tally. A free part resting on fewer than
// min_partial_samples samples, the rest of many blocked, is below what the
// samples resolve (a ray through the chordal gap along a curved edge): taken
// as none, marked few_samples, and left to hybrid's lines
// (Fast.AFreePartOnFewerThanThreeSamplesIsNone). Never the other way: a few
// blocked samples make no region fully accessible.
void classify_region(const ClassifyContext& ctx, size_t fi, size_t r, Tally t,
                     double face_region_area, double wire_spacing,
                     FaceAccess& fa, FaceClassNotes& notes, FaceTotals& totals,
                     RegionAccess& reg) {
  const FaceData& face = ctx.part.faces[fi];
  if (t.interior + t.wire == 0) {
    // Only held samples: blocked, as they were hit.
    t.interior = t.held_interior;
    t.wire = t.held_wire;
    t.weight = t.held_weight;
    t.probes = t.held_interior + t.held_wire;
  }
  totals.orientations.insert(reg.orientation);
  reg.samples = t.interior;
  reg.wire_samples = t.wire;
  const int total = t.interior + t.wire;
  const int total_free = t.interior_free + t.wire_free;
  if (total == 0) {
    reg.access = Access::kUnknown;
    reg.element = Element::kSideCore;
    add_reason(fa, Reason::kNoSamples);
    return;
  }
  ++totals.n_known;
  Counted c =
      counted_samples(t, reg, wire_spacing, fa, notes.wire_override[fi][r]);
  const bool few_free =
      c.counted_free > 0 && total_free < ctx.params.min_partial_samples &&
      c.counted - c.counted_free >= ctx.params.min_partial_samples;
  if (few_free) {
    c.counted_free = 0;
    t.free_weight = t.free_plus_weight = t.free_minus_weight = 0;
    t.plus_free = t.minus_free = 0;
    add_reason(fa, Reason::kFewSamples);
    notes.few_free_taken[fi][r] = 1;
  }
  if (c.counted_free == c.counted) {
    reg.access = Access::kFullyAccessible;
    ++totals.n_full;
  } else if (c.counted_free == 0) {
    reg.access = Access::kFullyInaccessible;
    ++totals.n_none;
  } else {
    reg.access = Access::kPartiallyAccessible;
    if (std::min(total_free, total - total_free) <
        ctx.params.min_partial_samples)
      add_reason(fa, Reason::kFewSamples);
  }
  reg.accessible_fraction = few_free ? 0.0
                            : t.weight > 0
                                ? t.free_weight / t.weight
                                : static_cast<double>(total_free) / total;
  const bool strip = c.strip_fraction >= 0 && !few_free;
  if (strip) reg.accessible_fraction = 1 - c.strip_fraction;
  if (reg.orientation == Orientation::kPerpendicular && t.weight > 0) {
    reg.free_plus_fraction = t.free_plus_weight / t.weight;
    reg.free_minus_fraction = t.free_minus_weight / t.weight;
  }
  if (reg.access == Access::kPartiallyAccessible &&
      reg.orientation != Orientation::kPerpendicular) {
    if (t.wire == 0) {
      add_reason(fa, Reason::kNoWireSamples);
    } else {
      reg.boundary = t.wire_free == 0
                         ? Boundary::kOuterBoundaryInaccessible
                         : Boundary::kPartialOuterBoundaryAccessible;
    }
  }
  if (reg.orientation != Orientation::kPerpendicular) {
    totals.nonperp_wire += t.wire;
    totals.nonperp_wire_free += t.wire_free;
  }
  note_region_geometry(ctx, face, reg, t, face_region_area, fa);
  reg.element =
      region_element(reg, t.plus_free == t.probes, t.minus_free == t.probes);
  totals.elements.insert(reg.element);
  totals.weight += t.weight;
  totals.free_weight +=
      strip ? reg.accessible_fraction * t.weight : t.free_weight;
  fa.samples += t.interior;
  fa.wire_samples += t.wire;
}

// The face's classes from its regions' totals: dual where its regions
// differ in orientation; its access the regions' where they agree, else
// partial; side core where any region needs one.
void face_from_regions(const FaceTotals& totals, FaceAccess& fa) {
  fa.orientation = totals.orientations.size() == 1
                       ? *totals.orientations.begin()
                       : Orientation::kDual;
  if (totals.n_known == 0) {
    fa.access = Access::kUnknown;
  } else if (totals.n_full == totals.n_known) {
    fa.access = Access::kFullyAccessible;
  } else if (totals.n_none == totals.n_known) {
    fa.access = Access::kFullyInaccessible;
  } else {
    fa.access = Access::kPartiallyAccessible;
  }
  fa.accessible_fraction =
      totals.weight > 0 ? totals.free_weight / totals.weight
                        : (fa.access == Access::kFullyAccessible ? 1.0 : 0.0);
  if (fa.access == Access::kPartiallyAccessible && totals.nonperp_wire > 0 &&
      fa.orientation != Orientation::kPerpendicular)
    fa.boundary = totals.nonperp_wire_free == 0
                      ? Boundary::kOuterBoundaryInaccessible
                      : Boundary::kPartialOuterBoundaryAccessible;
  if (totals.elements.count(Element::kSideCore) || totals.elements.empty())
    fa.element = Element::kSideCore;
  else if (totals.elements.size() == 1)
    fa.element = *totals.elements.begin();
  else
    fa.element = Element::kCoreCavity;
}

// Face fi. A face whose meshing failed (a sliver, mostly) has no region: it
// is reported as null and left to the exact path. Samples whose normals lie
// beyond the band across the silhouette from their region, on a face with no
// region of their orientation, mark a piece past the silhouette narrower
// than the triangles, which no ray probes: unsampled_piece
// (Hybrid.SendsAFaceWhosePiecePastTheSilhouetteNoRegionHolds).
void classify_face(const ClassifyContext& ctx, size_t fi,
                   const RayBundle& bundle, const Interpretation& seen,
                   std::vector<RegionAccess>& rs, FaceAccess& fa,
                   FaceClassNotes& notes) {
  const FaceData& face = ctx.part.faces[fi];
  fa.id = face.id;
  fa.surface = face.surface;
  fa.area = face.area;
  notes.wire_override[fi].assign(rs.size(), -1);
  notes.few_free_taken[fi].assign(rs.size(), 0);
  if (rs.empty()) {
    fa.orientation = Orientation::kUnknown;
    fa.access = Access::kUnknown;
    fa.element = Element::kUnknown;
    add_reason(fa, Reason::kNoSamples);
    return;
  }
  // The length of outer wire each wire sample stands for, mm.
  int wire_count = 0;
  for (const FaceSample& s : face.samples) wire_count += s.on_outer_wire;
  const double wire_spacing =
      wire_count > 0 ? face.outer_wire_length / wire_count : 0.0;
  double face_region_area = 0;
  for (const RegionAccess& reg : rs) face_region_area += reg.area;
  FaceTotals totals;
  for (size_t r = 0; r < rs.size(); ++r)
    classify_region(ctx, fi, r, bundle.tallies[fi][r], face_region_area,
                    wire_spacing, fa, notes, totals, rs[r]);
  for (size_t r = 0; r < rs.size(); ++r) {
    if (bundle.tallies[fi][r].beyond_silhouette == 0) continue;
    const Orientation across = rs[r].orientation == Orientation::kPositive
                                   ? Orientation::kNegative
                                   : Orientation::kPositive;
    if (!totals.orientations.count(across)) {
      add_reason(fa, Reason::kUnsampledPiece);
      notes.unsampled_pieces.push_back({face.id, across});
    }
  }
  face_from_regions(totals, fa);
  fa.occluders.assign(seen.occluders[fi].begin(), seen.occluders[fi].end());
  if (fa.access == Access::kFullyInaccessible) {
    // Type 1 only if every region's sweep is cut off by the part: the
    // sweeps of all faces are traced together (assign_sweep_types).
    fa.inaccessible_type = 1;
    add_sweeps(ctx, bundle, fi, rs, notes);
  }
  fa.regions = std::move(rs);
}

}  // namespace

FaceClassNotes classify_faces(const ClassifyContext& ctx, SampleSet& samples,
                              const RayBundle& bundle,
                              const Interpretation& seen,
                              std::vector<FaceAccess>& faces) {
  FaceClassNotes notes;
  notes.wire_override.resize(ctx.part.faces.size());
  notes.few_free_taken.resize(ctx.part.faces.size());
  for (size_t fi = 0; fi < ctx.part.faces.size(); ++fi)
    classify_face(ctx, fi, bundle, seen, samples.regions[fi], faces[fi], notes);
  return notes;
}

// An unsampled piece's surface rises within the chordal error, where the
// rays pass under its chords, and can shadow the faces beside it too
// (Hybrid.SendsTheFacesBesideAnUnsampledPiece).
void mark_beside_unsampled_pieces(
    const PartData& part,
    const std::vector<std::pair<FaceId, Orientation>>& pieces,
    std::vector<FaceAccess>& faces) {
  for (const auto& [id, piece] : pieces)
    for (const FaceId n : part.graph.neighbours(id)) {
      if (n < 1 || static_cast<size_t>(n) > faces.size()) continue;
      FaceAccess& f = faces[n - 1];
      if (f.access != Access::kFullyAccessible) continue;
      const Orientation facing = piece == Orientation::kPositive
                                     ? Orientation::kNegative
                                     : Orientation::kPositive;
      bool meets = f.orientation == facing ||
                   f.orientation == Orientation::kPerpendicular;
      for (const RegionAccess& r : f.regions)
        meets = meets || r.orientation == facing ||
                r.orientation == Orientation::kPerpendicular;
      if (meets) add_reason(f, Reason::kBesideUnsampledPiece);
    }
}

}  // namespace demold::access_phases
