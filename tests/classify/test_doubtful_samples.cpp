// select_doubtful_samples, add_sweeps and assign_sweep_types
// (src/classify/doubtful_samples.cpp) on the C profile, from the state the
// phases before them leave, some with that state changed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "phase_fixture.hpp"

namespace demold {
namespace {

using namespace access_phases;
using testing::c_profile;
using testing::extruded_part;
using testing::PhaseFixture;

// Every phase up to the face classes.
struct Classified {
  PhaseFixture f;
  SampleSet samples;
  RayBundle bundle;
  std::vector<FaceAccess> faces;
  Interpretation seen;
  FaceClassNotes notes;

  explicit Classified(PartData part, AccessParams params = {})
      : f(std::move(part), {0, 0, 1}, params),
        samples(set_up_samples(*f.ctx)),
        bundle(build_ray_bundles(*f.ctx, samples)) {
    trace_ray_bundles(*f.ctx, bundle);
    recast_doubtful_starts(*f.ctx, samples, bundle);
    recast_free_from_closer(*f.ctx, samples, bundle);
    faces.resize(f.part.faces.size());
    seen = interpret_rays(*f.ctx, samples, bundle, faces);
    notes = classify_faces(*f.ctx, samples, bundle, seen, faces);
  }
};

TEST(SelectDoubtfulSamples, NoneWhereEverySampleIsSure) {
  Classified run(extruded_part(c_profile(), 20));
  EXPECT_TRUE(select_doubtful_samples(*run.f.ctx, run.samples, run.bundle,
                                      run.seen.records, run.notes, run.faces)
                  .empty());
}

// Where the interior overrode the top's wire samples (wire_override), each
// wire sample of the other verdict is doubtful and overridden; the point is
// the sample's, shifted sideways only.
TEST(SelectDoubtfulSamples, WireSamplesTheInteriorOverrodeAreDoubtful) {
  Classified run(extruded_part(c_profile(), 20));
  int blocked_wire = 0;
  for (SampleRecord& r : run.seen.records) {
    const Probe& p = run.bundle.probes[r.probe];
    if (p.face != 7 || !p.wire) continue;
    r.free = false;  // as if the wire samples had been blocked
    ++blocked_wire;
  }
  ASSERT_GT(blocked_wire, 0);
  run.notes.wire_override[7][0] = 1;  // the interior says free
  const std::vector<DoubtfulSample> q =
      select_doubtful_samples(*run.f.ctx, run.samples, run.bundle,
                              run.seen.records, run.notes, run.faces);
  ASSERT_EQ(q.size(), static_cast<size_t>(blocked_wire));
  for (const DoubtfulSample& s : q) {
    EXPECT_EQ(s.face, 8);
    EXPECT_TRUE(s.doubt);
    EXPECT_TRUE(s.overridden);
    EXPECT_FALSE(s.free);
    EXPECT_NEAR(s.point.z, 10.0, 1e-12);  // on the face, not offset
    EXPECT_DOUBLE_EQ(s.direction.z, 1.0);
    EXPECT_FALSE(s.both_ways);
  }
}

// The short upper arm leaves the floor partly free: plain interior samples
// of each side are witnesses, at most witnesses_per_side of each.
TEST(SelectDoubtfulSamples, WitnessesOfBothSidesOfAPartialFace) {
  AccessParams params;
  params.witnesses_per_side = 2;
  Classified run(extruded_part(c_profile(6), 20), params);
  ASSERT_EQ(run.faces[3].access, Access::kPartiallyAccessible);
  const std::vector<DoubtfulSample> q =
      select_doubtful_samples(*run.f.ctx, run.samples, run.bundle,
                              run.seen.records, run.notes, run.faces);
  int free_witnesses = 0, blocked_witnesses = 0;
  for (const DoubtfulSample& s : q) {
    if (!s.witness) continue;
    EXPECT_EQ(s.face, 4);
    EXPECT_FALSE(s.doubt);
    ++(s.free ? free_witnesses : blocked_witnesses);
    // Free beyond the arm's end (x > 6), blocked under it.
    if (std::abs(s.point.x - 6) > 0.05) {
      EXPECT_EQ(s.free, s.point.x > 6) << s.point.x;
    }
  }
  EXPECT_EQ(free_witnesses, 2);
  EXPECT_EQ(blocked_witnesses, 2);
}

TEST(AddSweeps, OneSweepPerRegionFromItsRayOrigins) {
  Classified run(extruded_part(c_profile(), 20));
  FaceClassNotes notes;
  add_sweeps(*run.f.ctx, run.bundle, 3, run.faces[3].regions, notes);
  ASSERT_EQ(notes.sweeps.size(), 1u);
  EXPECT_EQ(notes.sweep_face, std::vector<size_t>{3});
  const SweepJob& job = notes.sweeps[0];
  EXPECT_DOUBLE_EQ(job.params.direction.z, 1.0);
  EXPECT_FALSE(job.params.two_sided);
  EXPECT_DOUBLE_EQ(job.params.overlap, run.f.ctx->deflection);
  EXPECT_EQ(job.columns.size(),
            run.bundle.probe_begin[4] - run.bundle.probe_begin[3]);
  for (const SweepColumn& c : job.columns) {
    EXPECT_NEAR(c.origin.z, 3.0, 1e-3);  // just over the floor
    EXPECT_GE(c.origin.x, 3.0);
  }
  // A perpendicular face sweeps both ways, one column per sample.
  add_sweeps(*run.f.ctx, run.bundle, 4, run.faces[4].regions, notes);
  ASSERT_EQ(notes.sweeps.size(), 2u);
  EXPECT_TRUE(notes.sweeps[1].params.two_sided);
  EXPECT_EQ(2 * notes.sweeps[1].columns.size(),
            run.bundle.probe_begin[5] - run.bundle.probe_begin[4]);
}

TEST(AssignSweepTypes, TheSlotIsType1AndAPartialFaceGetsItsTypeIfBlocked) {
  Classified run(extruded_part(c_profile(6), 20));
  ASSERT_EQ(run.faces[3].access, Access::kPartiallyAccessible);
  // The floor's free side listed whole, as select_doubtful_samples lists it
  // where the free side is the smaller one.
  DoubtfulSample free_side;
  free_side.face = 4;
  free_side.side = true;
  free_side.free = true;
  assign_sweep_types(*run.f.ctx, run.bundle, {free_side}, run.notes, run.faces);
  EXPECT_EQ(run.faces[3].type_if_blocked, 1);  // the arm cuts it off
  EXPECT_EQ(run.faces[3].inaccessible_type, 0);
  for (FaceId id : {5, 6}) {
    const FaceAccess& f = run.faces[id - 1];
    if (f.access == Access::kFullyInaccessible) {
      EXPECT_EQ(f.inaccessible_type, 1) << id;
    }
  }
  EXPECT_EQ(run.faces[7].type_if_blocked, 0);
}

}  // namespace
}  // namespace demold
