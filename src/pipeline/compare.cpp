// `demold compare`: fast, hybrid and exact on every face of a part
// (include/demold/compare.hpp).
#include "demold/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>

#include "stopwatch.hpp"

namespace demold {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

int access_index(Access a) {
  switch (a) {
    case Access::kFullyAccessible:
      return 0;
    case Access::kFullyInaccessible:
      return 1;
    case Access::kPartiallyAccessible:
      return 2;
    case Access::kUnknown:
      break;
  }
  return 3;
}

const char* kAccessNames[4] = {"fully_accessible", "fully_inaccessible",
                               "partially_accessible", "unknown"};

json agreement_json(const ModeAgreement& a) {
  json confusion = json::object();
  for (int m = 0; m < 4; ++m) {
    json row = json::object();
    for (int e = 0; e < 4; ++e) row[kAccessNames[e]] = a.confusion[m][e];
    confusion[kAccessNames[m]] = row;
  }
  json diffs = json::array();
  for (const FaceDifference& d : a.differences)
    diffs.push_back(
        {{"solid", d.solid_index},
         {"id", d.id},
         {"surface", surface_type_name(d.surface)},
         {"area", d.area},
         {"access", kAccessNames[access_index(d.mode_access)]},
         {"exact_access", kAccessNames[access_index(d.exact_access)]},
         {"accessible_fraction", d.mode_fraction},
         {"exact_accessible_fraction", d.exact_fraction},
         {"source", d.source}});
  return {{"faces", a.faces},
          {"agree", a.agree},
          {"face_agreement", a.face_agreement()},
          {"area", a.area},
          {"agree_area", a.agree_area},
          {"area_agreement", a.area_agreement()},
          {"missed_undercuts", a.missed_undercuts},
          {"missed_undercut_area", a.missed_undercut_area},
          {"false_undercuts", a.false_undercuts},
          {"false_undercut_area", a.false_undercut_area},
          {"confusion", confusion},
          {"differences", diffs}};
}

void print_agreement(std::ostream& out, const char* name,
                     const ModeAgreement& a) {
  out << "\n"
      << name << " vs exact: " << a.agree << "/" << a.faces << " faces agree ("
      << std::fixed << std::setprecision(2) << 100.0 * a.face_agreement()
      << "%), by area " << std::setprecision(3) << 100.0 * a.area_agreement()
      << "%\n"
      << std::defaultfloat;
  out << "  missed undercuts (exact not fully accessible, " << name
      << " fully accessible): " << a.missed_undercuts << " faces, "
      << a.missed_undercut_area << " mm2\n";
  out << "  false undercuts (exact fully accessible, " << name
      << " not): " << a.false_undercuts << " faces, " << a.false_undercut_area
      << " mm2\n";
  out << "  confusion (rows " << name
      << ", columns exact; FA fully "
         "accessible, FI fully inaccessible, PA partially, ? unknown): FA FI "
         "PA ?\n";
  const char* rows[4] = {"FA", "FI", "PA", "? "};
  for (int m = 0; m < 4; ++m) {
    out << "    " << rows[m];
    for (int e = 0; e < 4; ++e) out << " " << std::setw(5) << a.confusion[m][e];
    out << "\n";
  }
  if (!a.differences.empty()) {
    out << "  " << std::left << std::setw(6) << "solid" << std::setw(6)
        << "face" << std::setw(11) << "surface" << std::right << std::setw(12)
        << "area mm2"
        << "  " << std::left << std::setw(22) << name << std::setw(22)
        << "exact" << std::right << std::setw(8) << "free" << std::setw(8)
        << "exact"
        << "\n";
    for (const FaceDifference& d : a.differences)
      out << "  " << std::left << std::setw(6) << d.solid_index << std::setw(6)
          << d.id << std::setw(11) << surface_type_name(d.surface) << std::right
          << std::setw(12) << std::fixed << std::setprecision(2) << d.area
          << "  " << std::left << std::setw(22)
          << kAccessNames[access_index(d.mode_access)] << std::setw(22)
          << kAccessNames[access_index(d.exact_access)] << std::right
          << std::setw(8) << std::setprecision(3) << d.mode_fraction
          << std::setw(8) << d.exact_fraction << "\n"
          << std::defaultfloat;
  }
}

}  // namespace

void accumulate_agreement(int32_t solid_index, const AccessResult& mode,
                          const AccessResult& exact,
                          const std::vector<bool>& resolved,
                          ModeAgreement& out) {
  for (size_t i = 0; i < exact.faces.size() && i < mode.faces.size(); ++i) {
    if (!resolved[i]) continue;
    const FaceAccess& m = mode.faces[i];
    const FaceAccess& e = exact.faces[i];
    ++out.faces;
    out.area += e.area;
    ++out.confusion[access_index(m.access)][access_index(e.access)];
    if (m.access == e.access) {
      ++out.agree;
      out.agree_area += e.area;
      continue;
    }
    if (m.access == Access::kFullyAccessible) {
      ++out.missed_undercuts;
      out.missed_undercut_area += e.area;
    } else if (e.access == Access::kFullyAccessible) {
      ++out.false_undercuts;
      out.false_undercut_area += e.area;
    }
    out.differences.push_back({solid_index, e.id, e.surface, e.area, m.access,
                               e.access, m.accessible_fraction,
                               e.accessible_fraction, m.source});
  }
}

namespace {

// `p` with a run's own budgets (seconds) where they are given (>= 0).
ExactParams with_budgets(ExactParams p, double face_timeout_s,
                         double part_timeout_s) {
  if (face_timeout_s >= 0) p.face_timeout_s = face_timeout_s;
  if (part_timeout_s >= 0) p.part_timeout_s = part_timeout_s;
  return p;
}

}  // namespace

CompareReport compare_file(const std::string& path, const Vec3& direction,
                           AnalyzeParams params, const NaiveBaseline& naive,
                           const HybridBudgets& hybrid_budgets) {
  CompareReport report;
  report.input = path;
  report.direction = normalized(direction);
  params.recognize_features = false;
  if (is_mesh_path(path))
    throw Error(ErrorKind::kBadParameter,
                "compare needs a B-rep (STEP, IGES, BREP): '" + path +
                    "' is a mesh, which has no exact path to compare with");
  LoadResult loaded = load_part(path, params.load);
  if (loaded.solids.empty())
    throw Error(ErrorKind::kInvalidShape, "no solid could be analyzed");

  // One pass per mode over all solids, as analyze_file runs its stages, so
  // that no mode is timed in the wake of another. Each exact check forks a
  // worker, and after a fork every page the parent writes first costs a
  // fault: run solid by solid, the exact run's forks would slow the next
  // solid's rays, and fast mode's time would not be its own.
  struct SolidRun {
    AccessResult fast, hybrid, exact;
    double fast_ms = 0;
  };
  std::vector<SolidRun> runs(loaded.solids.size());
  params.mode = Mode::kFast;
  for (size_t s = 0; s < loaded.solids.size(); ++s) {
    SolidReport fast =
        analyze_solid(loaded.solids[s], report.direction, params);
    runs[s].fast_ms =
        fast.timings.bvh + fast.timings.rays + fast.timings.classify;
    runs[s].fast = std::move(fast.access);
    report.fast_ms += runs[s].fast_ms;
  }
  // A mode's exact checks on the rays' result of every solid, in one worker
  // (apply_exact on many solids); each solid's time is its rays' and its
  // checks'.
  auto run_mode = [&](AccessResult SolidRun::*result, Mode mode,
                      const ExactParams& exact_params, double& ms) {
    std::vector<ExactSolid> solids;
    for (size_t s = 0; s < loaded.solids.size(); ++s) {
      runs[s].*result = runs[s].fast;
      solids.push_back({&loaded.solids[s], &(runs[s].*result)});
    }
    const std::vector<ExactStats> stats =
        apply_exact(solids, mode, exact_params, params.exact_worker);
    for (size_t s = 0; s < loaded.solids.size(); ++s)
      ms += runs[s].fast_ms + stats[s].ms;
    return stats;
  };
  // Hybrid: the same rays, then the exact path on the ambiguous faces.
  const ExactParams hybrid_exact =
      with_budgets(params.exact, hybrid_budgets.face_timeout_s,
                   hybrid_budgets.part_timeout_s);
  for (const ExactStats& s : run_mode(&SolidRun::hybrid, Mode::kHybrid,
                                      hybrid_exact, report.hybrid_ms))
    report.hybrid_sent += s.sent;
  // Exact: every face (the rays are its orientation hints and fall-back).
  run_mode(&SolidRun::exact, Mode::kExact, params.exact, report.exact_ms);
  for (size_t s = 0; s < loaded.solids.size(); ++s) {
    const SolidRun& run = runs[s];
    std::vector<bool> resolved(run.exact.faces.size());
    for (size_t i = 0; i < run.exact.faces.size(); ++i) {
      resolved[i] = run.exact.faces[i].source == "exact";
      report.exact_unresolved += !resolved[i];
    }
    report.faces += static_cast<int>(run.exact.faces.size());
    const int32_t solid = loaded.solids[s].solid_index;
    accumulate_agreement(solid, run.fast, run.exact, resolved, report.fast);
    accumulate_agreement(solid, run.hybrid, run.exact, resolved, report.hybrid);
  }

  if (naive.run) {
    report.naive_run = true;
    ExactParams np =
        with_budgets(params.exact, naive.face_timeout_s, naive.part_timeout_s);
    np.naive = true;
    // Face k of the part's n (all solids in order) is in the sample when
    // floor(k m / n) steps up: m faces, evenly spaced.
    const int n = report.faces;
    const int m = naive.sample > 0 ? std::min(naive.sample, n) : n;
    // In one worker for all solids, as the exact run (run_exact_tasks).
    std::vector<ExactTask> tasks;
    int k = 0;
    for (size_t s = 0; s < loaded.solids.size(); ++s) {
      ExactTask task;
      task.part = &loaded.solids[s];
      task.direction = report.direction;
      task.params = np;
      for (const FaceAccess& f : runs[s].fast.faces) {
        if (static_cast<int64_t>(k + 1) * m / n >
            static_cast<int64_t>(k) * m / n)
          task.jobs.push_back({f.id, nullptr});
        ++k;
      }
      report.naive_faces += static_cast<int>(task.jobs.size());
      if (!task.jobs.empty()) tasks.push_back(std::move(task));
    }
    const auto start = Clock::now();
    for (const std::vector<ExactFaceResult>& results :
         run_exact_tasks(tasks, nullptr, nullptr, params.exact_worker))
      for (const ExactFaceResult& r : results)
        report.naive_unresolved += r.timed_out || r.failed;
    report.naive_ms = ms_since(start);
  }
  return report;
}

std::string compare_json(const CompareReport& r, int indent) {
  json j;
  j["schema"] = "demold.compare/1";
  j["input"] = r.input;
  j["direction"] = {r.direction.x, r.direction.y, r.direction.z};
  j["faces"] = r.faces;
  j["exact_unresolved"] = r.exact_unresolved;
  j["fast_vs_exact"] = agreement_json(r.fast);
  j["hybrid_vs_exact"] = agreement_json(r.hybrid);
  j["hybrid_sent"] = r.hybrid_sent;
  j["timings_ms"] = {
      {"fast", r.fast_ms}, {"hybrid", r.hybrid_ms}, {"exact", r.exact_ms}};
  j["speedup_exact_over_fast"] = r.speedup();
  j["speedup_exact_over_hybrid"] = r.hybrid_speedup();
  if (r.naive_run) {
    j["timings_ms"]["naive"] = r.naive_ms;
    j["naive_faces"] = r.naive_faces;
    j["naive_estimate_ms"] = r.naive_estimate_ms();
    j["naive_unresolved"] = r.naive_unresolved;
    j["naive_over_exact"] = r.naive_ratio();
  }
  return j.dump(indent);
}

void print_compare(std::ostream& out, const CompareReport& r) {
  out << "demold compare: " << r.input << "  direction (" << r.direction.x
      << ", " << r.direction.y << ", " << r.direction.z << ")  " << r.faces
      << " faces, " << r.exact_unresolved << " unresolved by exact\n";
  print_agreement(out, "fast", r.fast);
  print_agreement(out, "hybrid", r.hybrid);
  out << std::fixed << std::setprecision(1) << "\ntimes ms: fast " << r.fast_ms
      << ", hybrid " << r.hybrid_ms << " (" << r.hybrid_sent
      << " faces sent), exact " << r.exact_ms;
  if (r.naive_run) {
    out << ", naive " << r.naive_ms;
    if (r.naive_faces < r.faces)
      out << " on " << r.naive_faces << " faces (" << r.naive_estimate_ms()
          << " on all, estimated)";
  }
  out << "\nspeedup: exact/fast " << std::setprecision(1) << r.speedup()
      << "x, exact/hybrid " << r.hybrid_speedup() << "x";
  if (r.naive_run) out << ", naive/exact " << r.naive_ratio() << "x";
  out << "\n" << std::defaultfloat;
}

}  // namespace demold
