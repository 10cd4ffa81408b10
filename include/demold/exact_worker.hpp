// The exact worker (src/hybrid/exact_worker.cpp): ExactAnalyzer's checks
// of many faces, and of many solids, in a child process under hard budgets,
// so that an OCCT operation that never returns, or crashes, costs one face.
#pragma once

#include <vector>

#include "demold/exact.hpp"
#include "demold/part.hpp"

namespace demold {

/// Hard budgets of the exact worker (ExactAnalyzer knows nothing of them).
/// OCCT's booleans poll the user break only between stages, and one
/// face-face intersection can run for tens of seconds, far past a face's
/// budget (tests/hybrid/test_exact_worker.cpp pins such a face). With
/// `isolate` the checks run in a child process, which is killed once a face
/// has run ExactParams::face_timeout_s x (1 + overrun_fraction) + overrun_s,
/// or the part ExactParams::part_timeout_s + overrun_s (past the part's
/// budget every face times out anyway); the face is then timed out, and a
/// fresh child goes on with the next one. A child that crashes costs its
/// face only ("exact_failed"). Defaults true, 0.25, 0.25 s.
struct WorkerParams {
  bool isolate = true;
  double overrun_fraction = 0.25;
  double overrun_s = 0.25;
};

/// One face to check and the rays' occluders of it (ordering hint, may be
/// null; see ExactAnalyzer::face).
struct ExactJob {
  FaceId id = 0;
  const std::vector<FaceId>* occluder_hint = nullptr;
  /// The rays' type where they found the face fully inaccessible and the
  /// mode is hybrid, else 0 (ExactParams::type_from_rays).
  int rays_type = 0;
};

/// What run_exact_checks had to do beyond the checks themselves.
struct ExactRunStats {
  int children = 0;  ///< worker processes started (0: ran in process)
  int killed = 0;    ///< faces whose worker was killed past the hard budget
  int crashed = 0;   ///< faces whose worker died on its own
};

/// ExactAnalyzer::face on every job, in order, under the budgets of
/// `params` and the hard budgets of `worker`: results[i] is jobs[i]'s.
/// Implemented in src/hybrid/exact_worker.cpp (POSIX fork and pipes), so
/// that a stuck or crashing OCCT operation costs one face, never the
/// analysis. Without isolation, or with no budget at all, the checks run in
/// this process.
std::vector<ExactFaceResult> run_exact_checks(const PartData& part,
                                              const Vec3& direction,
                                              const ExactParams& params,
                                              const std::vector<ExactJob>& jobs,
                                              ExactRunStats* stats = nullptr,
                                              const WorkerParams& worker = {});

/// The exact checks of one solid: run_exact_tasks runs those of many
/// solids in one worker process.
struct ExactTask {
  const PartData* part = nullptr;
  Vec3 direction;
  ExactParams params;
  std::vector<ExactJob> jobs;
};

/// run_exact_checks on many solids, task after task, in one worker process
/// where it can: a fork, and the page faults after it in a process that
/// keeps the rays of all solids for the features, costs more than the
/// checks of a small solid, so a file of many small solids takes one worker,
/// not one each (docs/benchmarks/ has the timings). Each task keeps its own
/// budgets: its part
/// budget runs from when its first check starts. results[t][i] is
/// tasks[t].jobs[i]'s, and (optional) task_stats[t] and task_ms[t] its run
/// stats and wall time (a worker's fork counts for the task it starts
/// with). The parts must live, unchanged, until it returns.
std::vector<std::vector<ExactFaceResult>> run_exact_tasks(
    const std::vector<ExactTask>& tasks,
    std::vector<ExactRunStats>* task_stats = nullptr,
    std::vector<double>* task_ms = nullptr, const WorkerParams& worker = {});

}  // namespace demold
