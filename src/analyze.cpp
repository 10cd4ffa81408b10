// The fast path end to end: load, build the BVH, classify, summarise.
#include "demold/analyze.hpp"

#include <chrono>

#include "stopwatch.hpp"

namespace demold {

SolidSummary summarize(const AccessResult& access, const FaceGraph& graph) {
  SolidSummary s;
  double side_area = 0, blocked_area = 0;
  for (const FaceAccess& f : access.faces) {
    ++s.faces;
    s.area += f.area;
    switch (f.orientation) {
      case Orientation::kPositive:
        ++s.positive;
        break;
      case Orientation::kNegative:
        ++s.negative;
        break;
      case Orientation::kPerpendicular:
        ++s.perpendicular;
        break;
      case Orientation::kDual:
        ++s.dual;
        break;
      case Orientation::kUnknown:
        break;
    }
    switch (f.access) {
      case Access::kFullyAccessible:
        ++s.fully_accessible;
        break;
      case Access::kPartiallyAccessible:
        ++s.partially_accessible;
        break;
      case Access::kFullyInaccessible:
        ++s.fully_inaccessible;
        break;
      case Access::kUnknown:
        ++s.unknown;
        break;
    }
    switch (f.element) {
      case Element::kCavity:
        ++s.cavity;
        break;
      case Element::kCore:
        ++s.core;
        break;
      case Element::kCoreCavity:
        ++s.core_cavity;
        break;
      case Element::kSideCore:
      case Element::kAdditional:
        ++s.side_core;
        break;
      case Element::kUnknown:
        break;
    }
    s.ambiguous += f.ambiguous;
    if (f.element == Element::kSideCore) side_area += f.area;
    if (f.access != Access::kUnknown)
      blocked_area += f.area * (1.0 - f.accessible_fraction);
  }
  // Side-core faces joined through the graph, each group one side core.
  std::vector<FaceId> side;
  for (const FaceAccess& f : access.faces)
    if (f.element == Element::kSideCore) side.push_back(f.id);
  s.side_core_groups = static_cast<int>(graph.components(side).size());
  if (s.area > 0) {
    s.side_core_area_share = side_area / s.area;
    s.undercut_area_share = blocked_area / s.area;
  }
  return s;
}

SolidReport analyze_solid(PartData part, const Vec3& direction,
                          const AnalyzeParams& params) {
  SolidReport out;
  out.part = std::move(part);
  RayScene scene(out.part.mesh, params.scene);
  out.timings.bvh = scene.build_ms();
  out.access =
      classify_accessibility(out.part, scene, direction, params.access);
  out.timings.rays = out.access.rays_ms;
  out.timings.classify = out.access.classify_ms;
  out.exact = apply_exact(out.part, out.access, params.mode, params.exact);
  out.timings.exact = out.exact.ms;
  out.summary = summarize(out.access, out.part.graph);
  if (params.recognize_features)
    out.features =
        recognize_features(out.part, out.access, scene, params.features);
  return out;
}

AnalysisReport analyze_file(const std::string& path, const Vec3& direction,
                            const AnalyzeParams& params) {
  const auto start = std::chrono::steady_clock::now();
  AnalysisReport report;
  report.input = path;
  report.direction = normalized(direction);
  report.params = params;
  check_mode(params.mode);
  report.mode = params.mode;
  LoadResult loaded = load_part(path, params.load);
  report.format = loaded.format;
  report.solid_errors = std::move(loaded.solid_errors);
  report.warnings = std::move(loaded.warnings);
  report.timings.read = loaded.timings.read;
  report.timings.heal = loaded.timings.heal;
  report.timings.tessellate = loaded.timings.tessellate;
  report.timings.sample = loaded.timings.sample;
  report.timings.graph = loaded.timings.graph;
  if (params.auto_direction) {
    report.auto_direction =
        choose_direction(loaded.solids, params.scene, params.access);
    report.direction = report.auto_direction.best;
  }
  for (PartData& part : loaded.solids) {
    report.solids.push_back(
        analyze_solid(std::move(part), report.direction, params));
    const StageTimings& t = report.solids.back().timings;
    report.timings.bvh += t.bvh;
    report.timings.rays += t.rays;
    report.timings.classify += t.classify;
    report.timings.exact += t.exact;
  }
  report.timings.total = ms_since(start);
  return report;
}

}  // namespace demold
