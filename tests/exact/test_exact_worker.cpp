// run_exact_checks (src/exact_worker.cpp): the exact checks in a child
// process give the same results as in this one, and a face stuck inside an
// OCCT boolean past its hard budget is killed without losing the next one.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "brep/prepare.hpp"
#include "demold/brep.hpp"
#include "demold/hybrid.hpp"
#include "labelled_parts.hpp"
#include "real_parts.hpp"

namespace demold {
namespace {

std::vector<ExactJob> every_face(const PartData& part) {
  std::vector<ExactJob> jobs;
  for (const FaceData& f : part.faces) jobs.push_back({f.id, nullptr});
  return jobs;
}

TEST(ExactWorker, ChildGivesTheResultsOfThisProcess) {
  int parts = 0;
  for (const std::string& name : datasets::labelled_part_names()) {
    if (++parts > 4) break;
    const datasets::LabelledPart lp = datasets::build_labelled_part(name);
    const PartData part = prepare_solid(lp.shape, 1, LoadParams{}, nullptr);
    const std::vector<ExactJob> jobs = every_face(part);
    ExactParams params;
    params.face_timeout_s = 30;
    params.part_timeout_s = 120;
    ExactRunStats isolated_stats, local_stats;
    const std::vector<ExactFaceResult> isolated =
        run_exact_checks(part, lp.direction, params, jobs, &isolated_stats);
    params.isolate = false;
    const std::vector<ExactFaceResult> local =
        run_exact_checks(part, lp.direction, params, jobs, &local_stats);
    EXPECT_EQ(isolated_stats.children, 1) << name;
    EXPECT_EQ(local_stats.children, 0) << name;
    ASSERT_EQ(isolated.size(), jobs.size());
    ASSERT_EQ(local.size(), jobs.size());
    for (size_t i = 0; i < jobs.size(); ++i) {
      SCOPED_TRACE(name + " face " + std::to_string(jobs[i].id));
      EXPECT_EQ(isolated[i].id, jobs[i].id);
      EXPECT_FALSE(isolated[i].timed_out || isolated[i].failed);
      EXPECT_EQ(isolated[i].orientation, local[i].orientation);
      EXPECT_EQ(isolated[i].access, local[i].access);
      EXPECT_EQ(isolated[i].inaccessible_type, local[i].inaccessible_type);
      EXPECT_EQ(isolated[i].boundary, local[i].boundary);
      EXPECT_NEAR(isolated[i].accessible_fraction, local[i].accessible_fraction,
                  1e-9);
      ASSERT_EQ(isolated[i].regions.size(), local[i].regions.size());
      for (size_t k = 0; k < local[i].regions.size(); ++k) {
        EXPECT_EQ(isolated[i].regions[k].orientation,
                  local[i].regions[k].orientation);
        EXPECT_NEAR(isolated[i].regions[k].area, local[i].regions[k].area,
                    1e-9 * (1 + local[i].regions[k].area));
      }
    }
  }
  EXPECT_GT(parts, 1);
}

// occt/Bottom.brep along +x: a cut of face 288 (a B-spline across the part)
// runs 11-28 s inside OCCT without looking at its user break. With a 2 s
// face budget the worker is killed at 2.75 s; face 24 after it still gets
// its result from a fresh worker.
TEST(ExactWorker, KillsAFaceStuckInsideABoolean) {
  const std::string path = real_part_or_empty("occt/Bottom.brep");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const PartData& part = loaded.solids[0];
  // 2 s: face 24 runs in a fresh worker that builds its sweeps anew, well
  // within it even on a loaded machine.
  ExactParams params;
  params.face_timeout_s = 2;
  params.part_timeout_s = 60;
  ExactRunStats stats;
  const std::vector<ExactFaceResult> r = run_exact_checks(
      part, {1, 0, 0}, params, {{288, nullptr}, {24, nullptr}}, &stats);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].timed_out);
  EXPECT_EQ(stats.killed, 1);
  EXPECT_EQ(stats.children, 2);
  EXPECT_FALSE(r[1].timed_out || r[1].failed);
  EXPECT_EQ(r[1].id, 24);
  EXPECT_NE(r[1].access, Access::kUnknown);
}

// apply_exact checks the cheap kinds first: a perpendicular plane before a
// directed one, analytic before free-form, single-orientation before dual.
TEST(ExactWorker, CostRankOrdersTheKindsOfFaces) {
  auto rank = [](SurfaceType s, Orientation o) {
    FaceAccess f;
    f.surface = s;
    f.orientation = o;
    return exact_cost_rank(f);
  };
  using O = Orientation;
  using S = SurfaceType;
  const int perp_plane = rank(S::kPlane, O::kPerpendicular);
  const int perp_cylinder = rank(S::kCylinder, O::kPerpendicular);
  const int plane = rank(S::kPlane, O::kPositive);
  const int cone = rank(S::kCone, O::kNegative);
  const int torus_dual = rank(S::kTorus, O::kDual);
  const int bspline = rank(S::kBSpline, O::kPositive);
  const int bspline_dual = rank(S::kBSpline, O::kDual);
  EXPECT_EQ(perp_plane, perp_cylinder);
  EXPECT_LT(perp_plane, plane);
  EXPECT_LT(plane, cone);
  EXPECT_LT(cone, torus_dual);
  EXPECT_LT(torus_dual, bspline);
  EXPECT_LT(bspline, bspline_dual);
  EXPECT_EQ(rank(S::kOffset, O::kDual), bspline_dual);
}

// Hybrid sends every ambiguous face but one whose only reason is
// small_face.
TEST(ExactWorker, HybridSendsAmbiguousFacesButSmallOnes) {
  FaceAccess f;
  EXPECT_FALSE(hybrid_sends(f));
  f.ambiguous = true;
  f.ambiguity = {"small_face"};
  EXPECT_FALSE(hybrid_sends(f));
  f.ambiguity = {"small_face", "near_hit"};
  EXPECT_TRUE(hybrid_sends(f));
  f.ambiguity = {"thin_occluder"};
  EXPECT_TRUE(hybrid_sends(f));
}

}  // namespace
}  // namespace demold
