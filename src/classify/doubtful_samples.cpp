// The samples that hybrid's exact lines re-decide, and the Eq. 2 sweeps of
// the faces the rays find fully inaccessible
// (tests/classify/test_doubtful_samples.cpp).
#include <algorithm>
#include <cmath>

#include "classify_phases.hpp"

namespace demold::access_phases {
namespace {

// Where a record's sample lies and which way its rays ran.
class RecordView {
 public:
  RecordView(const ClassifyContext& ctx, const SampleSet& samples,
             const RayBundle& b)
      : ctx_(ctx), samples_(samples), b_(b) {}
  const Probe& probe(const SampleRecord& q) const { return b_.probes[q.probe]; }
  size_t face(const SampleRecord& q) const { return probe(q).face; }
  const FaceSample& sample(const SampleRecord& q) const {
    return samples_.at(ctx_.part, probe(q).face, probe(q).sample);
  }
  Vec3 direction(const SampleRecord& q) const {
    return q.perpendicular ? ctx_.d : b_.rays[q.ray].direction;
  }
  // False for an extra sample (a triangle's centroid) off a curved face.
  bool exact_point(const SampleRecord& q) const {
    const Probe& p = probe(q);
    return p.sample < ctx_.part.faces[p.face].samples.size() ||
           ctx_.part.faces[p.face].surface == SurfaceType::kPlane;
  }
  bool interior(const SampleRecord& q) const {
    return sample(q).interior() && exact_point(q);
  }
  // The record for the lines. The point carries the rays' sideways jitter
  // (across the normal), not their offset.
  DoubtfulSample doubtful(const SampleRecord& r) const {
    const FaceSample& s = sample(r);
    DoubtfulSample q;
    q.face = ctx_.part.faces[probe(r).face].id;
    const Vec3 shift = b_.first_origin[r.ray] - s.point;
    q.point = s.point + (shift - s.normal * dot(shift, s.normal));
    q.normal = s.normal;
    q.direction = direction(r);
    q.both_ways = r.perpendicular;
    q.hit[0] = b_.hits[r.ray].face;
    if (r.perpendicular) q.hit[1] = b_.hits[r.ray + 1].face;
    q.exact_point = exact_point(r);
    q.doubt = r.doubt;
    q.free = r.free;
    q.held = r.held;
    q.overridden = r.overridden;
    return q;
  }

 private:
  const ClassifyContext& ctx_;
  const SampleSet& samples_;
  const RayBundle& b_;
};

// On a face marked near_perpendicular, its samples in the band are doubtful
// too: the rays run almost along the surface there, and an exact line
// re-decides each. Where a region's interior overrode its wire samples
// (wire_only, no strip), its class rests on the wire samples of the other
// verdict being wrong; where its few free samples were taken as none, on
// each of them being blocked: each is doubtful and overridden, its line
// must say the opposite of its ray
// (ConfirmByLines.AFewFreeSamplesTakenAsNoneAreSettledByLines,
// ClassifyAccessibility.WireSamplesTheInteriorOverridesAreDoubtful).
void mark_doubts(const ClassifyContext& ctx, const RecordView& view,
                 const FaceClassNotes& notes,
                 const std::vector<FaceAccess>& faces,
                 std::vector<SampleRecord>& records) {
  for (SampleRecord& q : records) {
    const FaceAccess& f = faces[view.face(q)];
    if (!q.perpendicular && !q.held &&
        std::abs(dot(view.sample(q).normal, view.direction(q))) <
            ctx.sin_near &&
        has_reason(f, Reason::kNearPerpendicular))
      q.doubt = true;
  }
  for (SampleRecord& q : records) {
    const Probe& p = view.probe(q);
    if (q.held || p.region < 0) continue;
    const size_t reg = static_cast<size_t>(p.region);
    const std::vector<int8_t>& o = notes.wire_override[p.face];
    const std::vector<char>& taken = notes.few_free_taken[p.face];
    if ((p.wire && reg < o.size() && o[reg] >= 0 && q.free != (o[reg] == 1)) ||
        (q.free && reg < taken.size() && taken[reg]))
      q.doubt = q.overridden = true;
  }
}

}  // namespace

// A wire sample's ray starts on the face's edge; where that edge lies in a
// face along d, the ray grazes that face and its hits and gaps there are
// noise, so directed regions' wire columns move in by a deflection
// (InsetWireColumns.MoveEdgeColumnsInAcrossTheAxisOnly); not perpendicular
// regions' two-sided columns. The offset along a curved face's normal moves
// its columns out past its silhouette where the normal turns across d, to
// run beside the sweep: only those over the face are kept
// (KeepColumnsOverFace.DropsColumnsBesideTheSweep).
void add_sweeps(const ClassifyContext& ctx, const RayBundle& b, size_t fi,
                const std::vector<RegionAccess>& rs, FaceClassNotes& notes) {
  for (size_t r = 0; r < rs.size(); ++r) {
    std::vector<SweepColumn> columns;
    std::vector<bool> wire;
    for (size_t i = b.probe_begin[fi]; i < b.probe_begin[fi + 1]; ++i) {
      if (b.probes[i].region != static_cast<int32_t>(r)) continue;
      columns.push_back({b.rays[i].origin});
      wire.push_back(b.probes[i].wire);
      if (rs[r].orientation == Orientation::kPerpendicular) ++i;
    }
    if (columns.empty()) continue;
    if (rs[r].orientation != Orientation::kPerpendicular)
      inset_wire_columns(columns, wire, ctx.d, ctx.deflection);
    SweepParams sp;
    sp.direction = rs[r].orientation == Orientation::kNegative ? -ctx.d : ctx.d;
    sp.two_sided = rs[r].orientation == Orientation::kPerpendicular;
    if (!sp.two_sided)
      keep_columns_over_face(ctx.scene, columns, sp.direction,
                             ctx.part.faces[fi].id);
    sp.step = 1e-5 * ctx.size;
    sp.overlap = ctx.deflection;
    notes.sweeps.push_back({std::move(columns), sp});
    notes.sweep_face.push_back(fi);
  }
}

// Each face's doubtful samples; on a partial face that has some, every
// sample of its smaller side (free or blocked), as the class rests on that
// side as much as on the doubts; and of every partial face, every
// (count / witnesses_per_side)-th plain interior sample of each side, as
// lines that agree on both sides prove it partial
// (ClassifyAccessibility.WitnessesArePlainSamplesOfBothSidesOfPartialFaces).
// Plain samples are not taken by the silhouette, where a free line proves no
// free area: only those of directed regions that face d by at least the
// near-perpendicular angle, or of faces perpendicular as a whole.
std::vector<DoubtfulSample> select_doubtful_samples(
    const ClassifyContext& ctx, const SampleSet& samples,
    const RayBundle& bundle, std::vector<SampleRecord>& records,
    const FaceClassNotes& notes, const std::vector<FaceAccess>& faces) {
  const RecordView view(ctx, samples, bundle);
  auto plain = [&](const SampleRecord& q) {
    if (q.doubt || q.held || !view.interior(q)) return false;
    if (q.perpendicular)
      return faces[view.face(q)].orientation == Orientation::kPerpendicular;
    return std::abs(dot(view.sample(q).normal, view.direction(q))) >=
           ctx.sin_near;
  };
  mark_doubts(ctx, view, notes, faces, records);
  const size_t n = faces.size();
  std::vector<int> doubts(n, 0), free(doubts), blocked(doubts);
  std::vector<int> plain_free(n, 0), plain_blocked(n, 0);
  for (const SampleRecord& q : records) {
    const size_t fi = view.face(q);
    doubts[fi] += q.doubt;
    if (!q.held) ++(q.free ? free : blocked)[fi];
    if (plain(q)) ++(q.free ? plain_free : plain_blocked)[fi];
  }
  const int keep = std::max(0, ctx.params.witnesses_per_side);
  std::vector<int> seen_free(n, 0), seen_blocked(n, 0);
  std::vector<DoubtfulSample> out;
  for (const SampleRecord& r : records) {
    const size_t fi = view.face(r);
    const bool partial = faces[fi].access == Access::kPartiallyAccessible;
    bool witness = false;
    if (partial && plain(r)) {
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
    DoubtfulSample q = view.doubtful(r);
    q.witness = witness;
    q.side = side;
    out.push_back(q);
  }
  return out;
}

// A partial face whose free side is the smaller one has every free sample
// listed (as doubtful or of its side): where hybrid's lines block each of
// them, the face is fully inaccessible
// (ConfirmByLines.APartialFaceWhoseFreeSamplesLinesBlockIsType1). Its type
// for that case comes from the sweeps of a fully inaccessible face, traced
// in one bundle with theirs. A sweep that tells no type (0) leaves the face
// to its other regions' sweeps, as one that finds type 1.
void assign_sweep_types(const ClassifyContext& ctx, const RayBundle& bundle,
                        const std::vector<DoubtfulSample>& doubtful,
                        FaceClassNotes& notes, std::vector<FaceAccess>& faces) {
  const size_t fully = notes.sweeps.size();
  std::vector<char> free_side(faces.size(), 0);
  for (const DoubtfulSample& q : doubtful)
    if (q.side && q.free && q.face >= 1 &&
        static_cast<size_t>(q.face) <= free_side.size())
      free_side[static_cast<size_t>(q.face - 1)] = 1;
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    FaceAccess& fa = faces[fi];
    if (!free_side[fi] || fa.access != Access::kPartiallyAccessible) continue;
    fa.type_if_blocked = 1;
    add_sweeps(ctx, bundle, fi, fa.regions, notes);
  }
  const std::vector<int> types =
      inaccessible_types(ctx.scene, ctx.part.mesh, notes.sweeps);
  for (size_t k = 0; k < types.size(); ++k) {
    if (types[k] != 2) continue;
    FaceAccess& fa = faces[notes.sweep_face[k]];
    (k < fully ? fa.inaccessible_type : fa.type_if_blocked) = 2;
  }
}

}  // namespace demold::access_phases
