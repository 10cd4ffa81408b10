// The fast path end to end: load, build the BVH, classify, summarise.
#include "demold/analyze.hpp"

#include <chrono>
#include <memory>
#include <vector>

#include "demold/stage.hpp"
#include "stopwatch.hpp"

namespace demold {

int side_core_count(const SolidReport& solid) {
  return solid.features.features.empty() ? solid.summary.side_core_groups
                                         : solid.features.side_cores;
}

namespace {

// The stages of one solid, split where analyze_file runs all solids' rays
// before any exact check.
void classify_solid(SolidReport& out, const RayScene& scene,
                    const Vec3& direction, const AnalyzeParams& params) {
  enter_stage(Stage::kClassify);
  out.timings.bvh = scene.build_ms();
  out.access =
      classify_accessibility(out.part, scene, direction, params.access);
  out.timings.rays = out.access.rays_ms;
  out.timings.classify = out.access.classify_ms;
}

void finish_solid(SolidReport& out, const RayScene& scene,
                  const AnalyzeParams& params) {
  const auto start = std::chrono::steady_clock::now();
  out.summary = summarize(out.access, out.part.graph);
  enter_stage(Stage::kFeatures);
  out.draft = compute_draft(out.part, out.access, params.draft);
  out.parting_line = find_parting_line(out.part, out.access, params.parting);
  if (params.recognize_features)
    out.features =
        recognize_features(out.part, out.access, scene, params.features);
  StageTimings& t = out.timings;
  t.features = ms_since(start);
  t.total = t.bvh + t.rays + t.classify + t.exact + t.features;
}

}  // namespace

SolidReport analyze_solid(PartData part, const Vec3& direction,
                          const AnalyzeParams& params) {
  SolidReport out;
  out.part = std::move(part);
  RayScene scene(out.part.mesh, params.scene);
  classify_solid(out, scene, direction, params);
  enter_stage(Stage::kExact);
  out.exact = apply_exact(out.part, out.access, params.mode, params.exact,
                          params.exact_worker);
  out.timings.exact = out.exact.ms;
  finish_solid(out, scene, params);
  return out;
}

AnalysisReport analyze_file(const std::string& path, const Vec3& direction,
                            const AnalyzeParams& params) {
  const auto start = std::chrono::steady_clock::now();
  AnalysisReport report;
  report.input = path;
  report.direction = normalized(direction);
  report.params = params;
  report.mode = params.mode;
  const bool mesh = is_mesh_path(path);
  if (mesh && params.mode != Mode::kFast)
    throw Error(ErrorKind::kBadParameter,
                std::string("--mode ") + mode_name(params.mode) +
                    " needs a B-rep (STEP, IGES, BREP): '" + path +
                    "' is a mesh, which only --mode fast analyzes");
  LoadResult loaded = mesh ? load_mesh(path, params.load, params.mesh)
                           : load_part(path, params.load);
  report.format = loaded.format;
  report.solid_errors = std::move(loaded.solid_errors);
  report.warnings = std::move(loaded.warnings);
  report.timings.read = loaded.timings.read;
  report.timings.heal = loaded.timings.heal;
  report.timings.tessellate = loaded.timings.tessellate;
  report.timings.sample = loaded.timings.sample;
  report.timings.graph = loaded.timings.graph;
  if (params.auto_direction) {
    enter_stage(Stage::kClassify);
    const auto ranking = std::chrono::steady_clock::now();
    report.auto_direction = choose_direction(loaded.solids, params.scene,
                                             params.access, params.features);
    report.direction = report.auto_direction.best;
    report.timings.direction = ms_since(ranking);
  }
  // Three passes over the solids: the rays of all, then the exact checks of
  // all in one worker process, then the summaries and features. One worker
  // forks once per part, not once per solid: after a fork every page the
  // parent writes first costs a fault, and run solid by solid, the rays of
  // the solids after one with exact checks ran slower on a loaded machine.
  const size_t n = loaded.solids.size();
  report.solids.resize(n);  // no reallocation: each scene holds its mesh
  std::vector<std::unique_ptr<RayScene>> scenes(n);
  for (size_t i = 0; i < n; ++i) {
    SolidReport& r = report.solids[i];
    r.part = std::move(loaded.solids[i]);
    scenes[i] = std::make_unique<RayScene>(r.part.mesh, params.scene);
    classify_solid(r, *scenes[i], report.direction, params);
  }
  // All solids' checks in one exact worker (run_exact_tasks).
  std::vector<ExactSolid> solids;
  for (SolidReport& r : report.solids) solids.push_back({&r.part, &r.access});
  enter_stage(Stage::kExact);
  const std::vector<ExactStats> exact =
      apply_exact(solids, params.mode, params.exact, params.exact_worker);
  for (size_t i = 0; i < n; ++i) {
    report.solids[i].exact = exact[i];
    report.solids[i].timings.exact = exact[i].ms;
  }
  for (size_t i = 0; i < n; ++i) {
    SolidReport& r = report.solids[i];
    finish_solid(r, *scenes[i], params);
    scenes[i].reset();
    report.timings.bvh += r.timings.bvh;
    report.timings.rays += r.timings.rays;
    report.timings.classify += r.timings.classify;
    report.timings.exact += r.timings.exact;
    report.timings.features += r.timings.features;
  }
  report.timings.total = ms_since(start);
  return report;
}

}  // namespace demold
