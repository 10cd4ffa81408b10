// run_exact_checks and run_exact_tasks (src/hybrid/exact_worker.cpp): the exact
// checks in a child process give the same results as in this one, the
// checks of many solids share one child, each with its own budgets, and a
// face stuck inside an OCCT boolean past its hard budget is killed without
// losing the next one.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "brep/prepare.hpp"
#include "demold/brep.hpp"
#include "demold/exact_worker.hpp"
#include "demold/hybrid.hpp"
#include "exact_real_parts.hpp"
#include "labelled_parts.hpp"

namespace demold {
namespace {

// The checks in this process: no worker, no hard budgets.
const WorkerParams in_process{false};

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
    const std::vector<ExactFaceResult> local = run_exact_checks(
        part, lp.direction, params, jobs, &local_stats, in_process);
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

// The checks of several solids (tasks) in one worker: one child in all, and
// each task's results are those of its own run in this process. An empty
// task in between is skipped.
TEST(ExactWorker, TasksOfManySolidsShareOneWorker) {
  std::vector<PartData> parts;
  std::vector<Vec3> directions;
  for (const std::string& name : datasets::labelled_part_names()) {
    if (parts.size() == 3) break;
    const datasets::LabelledPart lp = datasets::build_labelled_part(name);
    parts.push_back(prepare_solid(lp.shape, 1, LoadParams{}, nullptr));
    directions.push_back(lp.direction);
  }
  ASSERT_EQ(parts.size(), 3u);
  ExactParams params;
  params.face_timeout_s = 30;
  params.part_timeout_s = 120;
  std::vector<ExactTask> tasks;
  for (size_t i = 0; i < parts.size(); ++i) {
    tasks.push_back({&parts[i], directions[i], params, every_face(parts[i])});
    if (i == 0) tasks.push_back({&parts[1], directions[1], params, {}});
  }
  std::vector<ExactRunStats> stats;
  std::vector<double> ms;
  const std::vector<std::vector<ExactFaceResult>> isolated =
      run_exact_tasks(tasks, &stats, &ms);
  ASSERT_EQ(isolated.size(), tasks.size());
  ASSERT_EQ(stats.size(), tasks.size());
  ASSERT_EQ(ms.size(), tasks.size());
  int children = 0;
  for (const ExactRunStats& s : stats) children += s.children;
  EXPECT_EQ(children, 1);
  EXPECT_EQ(stats[0].children, 1);
  EXPECT_TRUE(isolated[1].empty());
  for (size_t t = 0; t < tasks.size(); ++t) {
    if (tasks[t].jobs.empty()) continue;
    EXPECT_GT(ms[t], 0) << t;
    const std::vector<ExactFaceResult> local = run_exact_checks(
        *tasks[t].part, tasks[t].direction, params, tasks[t].jobs, nullptr,
        in_process);
    ASSERT_EQ(isolated[t].size(), local.size());
    for (size_t i = 0; i < local.size(); ++i) {
      SCOPED_TRACE("task " + std::to_string(t) + " face " +
                   std::to_string(local[i].id));
      EXPECT_EQ(isolated[t][i].id, tasks[t].jobs[i].id);
      EXPECT_FALSE(isolated[t][i].timed_out || isolated[t][i].failed);
      EXPECT_EQ(isolated[t][i].access, local[i].access);
      EXPECT_EQ(isolated[t][i].inaccessible_type, local[i].inaccessible_type);
      EXPECT_NEAR(isolated[t][i].accessible_fraction,
                  local[i].accessible_fraction, 1e-9);
    }
  }
}

// Each task has its own part budget, from when its first check starts,
// also within one worker: a task with no time gets none of the one before
// it and times out all its faces at once, and the task after it still has
// its whole budget and resolves every face.
TEST(ExactWorker, EachTaskKeepsItsOwnPartBudget) {
  const datasets::LabelledPart lp =
      datasets::build_labelled_part(datasets::labelled_part_names().front());
  const PartData part = prepare_solid(lp.shape, 1, LoadParams{}, nullptr);
  ExactParams patient;
  patient.face_timeout_s = 30;
  patient.part_timeout_s = 120;
  ExactParams starved = patient;
  starved.part_timeout_s = 1e-6;
  const std::vector<ExactJob> jobs = every_face(part);
  std::vector<ExactRunStats> stats;
  const std::vector<std::vector<ExactFaceResult>> r =
      run_exact_tasks({{&part, lp.direction, patient, jobs},
                       {&part, lp.direction, starved, jobs},
                       {&part, lp.direction, patient, jobs}},
                      &stats);
  ASSERT_EQ(r.size(), 3u);
  int children = 0;
  for (const ExactRunStats& s : stats) children += s.children;
  EXPECT_EQ(children, 1);
  for (size_t t = 0; t < 3; ++t) {
    ASSERT_EQ(r[t].size(), jobs.size());
    for (size_t i = 0; i < jobs.size(); ++i) {
      SCOPED_TRACE("task " + std::to_string(t) + " face " +
                   std::to_string(jobs[i].id));
      if (t == 1) {
        EXPECT_TRUE(r[t][i].timed_out);
      } else {
        EXPECT_FALSE(r[t][i].timed_out || r[t][i].failed);
        EXPECT_NE(r[t][i].access, Access::kUnknown);
        EXPECT_EQ(r[t][i].access, r[0][i].access);
      }
    }
  }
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

  // The same as tasks: the stuck face alone in the first, face 24 in the
  // second. The fresh worker after the kill starts the second task.
  std::vector<ExactRunStats> task_stats;
  const std::vector<std::vector<ExactFaceResult>> t =
      run_exact_tasks({{&part, {1, 0, 0}, params, {{288, nullptr}}},
                       {&part, {1, 0, 0}, params, {{24, nullptr}}}},
                      &task_stats);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_TRUE(t[0][0].timed_out);
  EXPECT_EQ(task_stats[0].killed, 1);
  EXPECT_EQ(task_stats[0].children, 1);
  EXPECT_EQ(task_stats[1].children, 1);
  EXPECT_FALSE(t[1][0].timed_out || t[1][0].failed);
  EXPECT_EQ(t[1][0].access, r[1].access);
}

// The part's budget is hard too, and tighter: past it no face can give a
// result (each face's deadline is the part's at most), so the worker is
// killed overrun_s after it. Face 288 of occt/Bottom.brep along +x, stuck
// in a cut, under a 2 s part budget and a face budget it never reaches:
// killed at 2.25 s, not at 2 x 1.25 + 0.25 = 2.75 s.
TEST(ExactWorker, KillsAtThePartBudgetPlusTheFixedOverrun) {
  const std::string path = real_part_or_empty("occt/Bottom.brep");
  if (path.empty()) GTEST_SKIP() << "no datasets/real folder";
  const LoadResult loaded = load_part(path);
  ASSERT_EQ(loaded.solids.size(), 1u);
  const PartData& part = loaded.solids[0];
  ExactParams params;
  params.face_timeout_s = 60;
  params.part_timeout_s = 2;
  std::vector<ExactRunStats> stats;
  std::vector<double> ms;
  const std::vector<std::vector<ExactFaceResult>> r = run_exact_tasks(
      {{&part, {1, 0, 0}, params, {{288, nullptr}, {24, nullptr}}}}, &stats,
      &ms);
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].size(), 2u);
  EXPECT_TRUE(r[0][0].timed_out);
  EXPECT_TRUE(r[0][1].timed_out);  // the part's budget is spent
  EXPECT_EQ(stats[0].killed, 1);
  const double hard_ms = 1e3 * (params.part_timeout_s + WorkerParams{}.overrun_s);
  EXPECT_GE(ms[0], hard_ms - 50);
  // Well below the proportional margin (2.75 s), with room for a late
  // wake-up on a loaded machine.
  EXPECT_LT(ms[0], hard_ms + 400);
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
  f.ambiguity = {Reason::kSmallFace};
  EXPECT_FALSE(hybrid_sends(f));
  f.ambiguity = {Reason::kSmallFace, Reason::kNearHit};
  EXPECT_TRUE(hybrid_sends(f));
  f.ambiguity = {Reason::kThinOccluder};
  EXPECT_TRUE(hybrid_sends(f));
}

}  // namespace
}  // namespace demold
