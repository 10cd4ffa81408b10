// interpret_rays, classify_faces and mark_beside_unsampled_pieces
// (src/classify/ray_tallies.cpp, region_classes.cpp) on the C profile, each
// from the state the phases before it leave, some with that state changed
// by hand to reach a rule.
#include <gtest/gtest.h>

#include <set>

#include "phase_fixture.hpp"

namespace demold {
namespace {

using namespace access_phases;
using testing::c_profile;
using testing::extruded_part;
using testing::PhaseFixture;

// The phases up to the interpretation, on the C profile along +z.
struct Interpreted {
  PhaseFixture f;
  SampleSet samples;
  RayBundle bundle;
  std::vector<FaceAccess> faces;
  Interpretation seen;

  explicit Interpreted(PartData part)
      : f(std::move(part)),
        samples(set_up_samples(*f.ctx)),
        bundle(build_ray_bundles(*f.ctx, samples)) {
    trace_ray_bundles(*f.ctx, bundle);
    recast_doubtful_starts(*f.ctx, samples, bundle);
    recast_free_from_closer(*f.ctx, samples, bundle);
    faces.resize(f.part.faces.size());
    seen = interpret_rays(*f.ctx, samples, bundle, faces);
  }
};

TEST(InterpretRays, TalliesEachSampleOnceWithItsOccluders) {
  Interpreted run(extruded_part(c_profile(), 20));
  const Tally& floor = run.bundle.tallies[3][0];  // face 4, under face 6
  EXPECT_GT(floor.interior, 0);
  EXPECT_EQ(floor.interior_free, 0);
  EXPECT_GT(floor.wire, 0);
  EXPECT_EQ(floor.wire_free, 0);
  EXPECT_EQ(floor.probes, floor.interior + floor.wire);
  const Tally& top = run.bundle.tallies[7][0];  // face 8, open
  EXPECT_EQ(top.interior_free, top.interior);
  EXPECT_EQ(top.wire_free, top.wire);
  EXPECT_NEAR(top.free_weight, top.weight, 1e-12);
  EXPECT_EQ(run.seen.occluders[3], std::set<FaceId>{6});
  EXPECT_TRUE(run.seen.occluders[7].empty());
  // A perpendicular cap free both ways.
  const Tally& cap = run.bundle.tallies[8][0];
  EXPECT_EQ(cap.plus_free, cap.probes);
  EXPECT_EQ(cap.minus_free, cap.probes);
  // One record a sample (strip twins have none), in probe order.
  size_t samples = 0;
  for (size_t i = 0; i < run.bundle.probes.size(); ++i) {
    const Probe& p = run.bundle.probes[i];
    if (p.twin) continue;
    ++samples;
    if (run.samples.regions[p.face][p.region].orientation ==
        Orientation::kPerpendicular)
      ++i;
  }
  EXPECT_EQ(run.seen.records.size(), samples);
  for (const SampleRecord& r : run.seen.records) {
    const uint32_t fi = run.bundle.probes[r.probe].face;
    const bool slot = fi == 3 || fi == 4 || fi == 5;  // faces 4, 5, 6
    EXPECT_EQ(r.free, !slot) << fi;
    EXPECT_EQ(r.perpendicular, run.samples.regions[fi][0].orientation ==
                                   Orientation::kPerpendicular);
  }
  for (const FaceAccess& f : run.faces) EXPECT_FALSE(f.ambiguous);
}

// A floor ray started inside the upper arm and never recast is held back:
// it counts neither way, and marks the face inside_hit.
TEST(InterpretRays, ASampleWhoseEveryCastStartedInsideIsHeldBack) {
  PhaseFixture f(extruded_part(c_profile(), 20));
  SampleSet s = set_up_samples(*f.ctx);
  RayBundle b = build_ray_bundles(*f.ctx, s);
  size_t i = b.probe_begin[3];
  while (b.probes[i].wire) ++i;
  const FaceSample& sample = s.at(f.part, 3, b.probes[i].sample);
  b.rays[i].origin = sample.point + sample.normal * 5.0;
  trace_ray_bundles(*f.ctx, b);
  std::vector<FaceAccess> faces(f.part.faces.size());
  const Interpretation seen = interpret_rays(*f.ctx, s, b, faces);
  const Tally& t = b.tallies[3][0];
  EXPECT_EQ(t.held_interior, 1);
  EXPECT_NEAR(t.held_weight, b.probes[i].weight, 1e-12);
  EXPECT_TRUE(has_reason(faces[3], Reason::kInsideHit));
  int held = 0;
  for (const SampleRecord& r : seen.records)
    if (r.held) {
      ++held;
      EXPECT_EQ(r.ray, i);
      EXPECT_TRUE(r.doubt);
    }
  EXPECT_EQ(held, 1);
}

TEST(ClassifyFaces, GivesTheSlotsClassesFromTheTallies) {
  Interpreted run(extruded_part(c_profile(), 20));
  FaceClassNotes notes =
      classify_faces(*run.f.ctx, run.samples, run.bundle, run.seen, run.faces);
  for (FaceId id : {4, 5, 6}) {
    const FaceAccess& f = run.faces[id - 1];
    EXPECT_EQ(f.access, Access::kFullyInaccessible) << id;
    EXPECT_EQ(f.inaccessible_type, 1) << id;  // until the sweeps say 2
    EXPECT_EQ(f.element, Element::kSideCore) << id;
  }
  EXPECT_EQ(run.faces[7].access, Access::kFullyAccessible);
  EXPECT_EQ(run.faces[7].element, Element::kCavity);
  EXPECT_EQ(run.faces[1].element, Element::kCore);
  EXPECT_EQ(run.faces[0].element, Element::kCoreCavity);
  EXPECT_EQ(run.faces[3].occluders, std::vector<FaceId>{6});
  // One sweep a region of each fully inaccessible face.
  EXPECT_EQ(notes.sweep_face, (std::vector<size_t>{3, 4, 5}));
  for (const FaceAccess& f : run.faces) {
    ASSERT_EQ(f.regions.size(), 1u);
    EXPECT_EQ(f.samples, f.regions[0].samples);
  }
  EXPECT_TRUE(notes.unsampled_pieces.empty());
}

// Two free samples among many blocked are below what the samples resolve:
// the floor is fully inaccessible, few_samples, and the free ones taken as
// none.
TEST(ClassifyFaces, AFewFreeSamplesAmongManyBlockedAreTakenAsNone) {
  Interpreted run(extruded_part(c_profile(), 20));
  Tally& t = run.bundle.tallies[3][0];
  ASSERT_GE(t.interior, 6);
  t.interior_free = 2;
  t.free_weight = 0.1 * t.weight;
  FaceClassNotes notes =
      classify_faces(*run.f.ctx, run.samples, run.bundle, run.seen, run.faces);
  const FaceAccess& floor = run.faces[3];
  EXPECT_EQ(floor.access, Access::kFullyInaccessible);
  EXPECT_DOUBLE_EQ(floor.accessible_fraction, 0.0);
  EXPECT_TRUE(has_reason(floor, Reason::kFewSamples));
  EXPECT_EQ(notes.few_free_taken[3][0], 1);
}

// Blocked wire samples on a face free inside: the interior decides
// (wire_only), and the wire samples' verdict is overridden.
TEST(ClassifyFaces, WireSamplesAloneAgainstTheInteriorAreOverridden) {
  Interpreted run(extruded_part(c_profile(), 20));
  Tally& t = run.bundle.tallies[7][0];  // the top
  ASSERT_GT(t.wire, 0);
  t.wire_free = 0;
  FaceClassNotes notes =
      classify_faces(*run.f.ctx, run.samples, run.bundle, run.seen, run.faces);
  const FaceAccess& top = run.faces[7];
  EXPECT_EQ(top.access, Access::kFullyAccessible);
  EXPECT_TRUE(has_reason(top, Reason::kWireOnly));
  EXPECT_FALSE(has_reason(top, Reason::kWireStrip));
  EXPECT_EQ(notes.wire_override[7][0], 1);
  EXPECT_EQ(notes.wire_override[3][0], -1);
}

// An unsampled piece facing +d on the floor: its fully accessible
// neighbours that look along -d or are perpendicular are marked.
TEST(MarkBesideUnsampledPieces, MarksTheAccessibleNeighboursItMeets) {
  Interpreted run(extruded_part(c_profile(), 20));
  classify_faces(*run.f.ctx, run.samples, run.bundle, run.seen, run.faces);
  mark_beside_unsampled_pieces(run.f.part, {{4, Orientation::kPositive}},
                               run.faces);
  std::set<FaceId> marked;
  for (const FaceAccess& f : run.faces)
    if (has_reason(f, Reason::kBesideUnsampledPiece)) marked.insert(f.id);
  // Face 3 (lower arm's end) and the caps; not the back wall 5 (fully
  // inaccessible) nor the floor itself.
  EXPECT_EQ(marked, (std::set<FaceId>{3, 9, 10}));
}

TEST(ReasonName, EveryReasonHasItsOwnName) {
  std::set<std::string> names;
  for (int r = 0; r <= static_cast<int>(Reason::kExactTypeFromRays); ++r) {
    const std::string name = reason_name(static_cast<Reason>(r));
    EXPECT_NE(name, "unknown") << r;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(Reason::kExactTypeFromRays) + 1);
  EXPECT_STREQ(reason_name(Reason::kExactTimeout), "exact_timeout");
  EXPECT_STREQ(reason_name(Reason::kNearHit), "near_hit");
}

}  // namespace
}  // namespace demold
