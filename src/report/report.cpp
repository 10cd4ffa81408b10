// The JSON report (schema "demold.report/2") and the readable table.
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "demold/analyze.hpp"
#include "report_features.hpp"

namespace demold {
namespace {

using nlohmann::json;

// Directions and points rounded to 1e-9: no -1.35e-14 noise in a report.
json vec(const Vec3& v) {
  const auto r = [](double x) { return std::round(x * 1e9) / 1e9 + 0.0; };
  return json::array({r(v.x), r(v.y), r(v.z)});
}

// Rounds for readability without losing what a tolerance compares.
double round_to(double v, double unit) { return std::round(v / unit) * unit; }

json access_json(Access a) {
  return a == Access::kUnknown ? json(nullptr) : json(access_name(a));
}

json timings_json(const StageTimings& t) {
  return {{"read", t.read},
          {"heal", t.heal},
          {"tessellate", t.tessellate},
          {"sample", t.sample},
          {"graph", t.graph},
          {"direction", t.direction},
          {"bvh", t.bvh},
          {"rays", t.rays},
          {"classify", t.classify},
          {"exact", t.exact},
          {"features", t.features},
          {"total", t.total},
          {"startup", t.startup}};
}

// The JSON names of a face's reasons, in order.
json reason_names(const std::vector<Reason>& reasons) {
  json out = json::array();
  for (const Reason r : reasons) out.push_back(reason_name(r));
  return out;
}

json face_json(const FaceAccess& f) {
  json j = {
      {"id", f.id},
      {"surface", surface_type_name(f.surface)},
      {"area", f.area},
      {"orientation", f.orientation == Orientation::kUnknown
                          ? json(nullptr)
                          : json(orientation_name(f.orientation))},
      {"access", access_json(f.access)},
      {"inaccessible_type",
       f.inaccessible_type ? json(f.inaccessible_type) : json(nullptr)},
      {"boundary", f.boundary == Boundary::kNone
                       ? json(nullptr)
                       : json(boundary_name(f.boundary))},
      {"accessible_fraction", round_to(f.accessible_fraction, 1e-6)},
      {"element", f.element == Element::kUnknown
                      ? json(nullptr)
                      : json(element_name(f.element))},
      {"source", f.source},
      {"ambiguous", f.ambiguous},
      {"ambiguity", reason_names(f.ambiguity)},
      {"occluders", f.occluders},
      {"samples", f.samples},
      {"wire_samples", f.wire_samples},
      {"lines_confirmed", f.lines_confirmed},
  };
  json regions = json::array();
  if (f.regions.size() > 1 || f.orientation == Orientation::kDual) {
    for (const RegionAccess& r : f.regions) {
      json jr = {{"orientation", orientation_name(r.orientation)},
                 {"area", r.area},
                 {"access", access_json(r.access)},
                 {"accessible_fraction", round_to(r.accessible_fraction, 1e-6)},
                 {"element", element_name(r.element)},
                 {"samples", r.samples}};
      if (r.boundary != Boundary::kNone)
        jr["boundary"] = boundary_name(r.boundary);
      regions.push_back(jr);
    }
  }
  j["regions"] = regions;
  return j;
}

json draft_json(const DraftResult& dr, FaceId id) {
  if (id < 1 || static_cast<size_t>(id) > dr.faces.size() ||
      dr.faces[id - 1].cls == DraftClass::kUnknown)
    return nullptr;
  const FaceDraft& fd = dr.faces[id - 1];
  return {{"min_deg", round_to(fd.min_deg, 1e-6)},
          {"max_deg", round_to(fd.max_deg, 1e-6)},
          {"class", draft_class_name(fd.cls)}};
}

/// The table's draft column: class and range, "-" without samples.
std::string draft_cell(const DraftResult& dr, FaceId id) {
  if (id < 1 || static_cast<size_t>(id) > dr.faces.size() ||
      dr.faces[id - 1].cls == DraftClass::kUnknown)
    return "-";
  const FaceDraft& fd = dr.faces[id - 1];
  std::ostringstream o;
  o << draft_class_name(fd.cls) << std::fixed << std::setprecision(1) << " "
    << fd.min_deg << ".." << fd.max_deg;
  return o.str();
}

json parting_json(const PartingLine& pl) {
  json loops = json::array();
  for (const PartingLoop& l : pl.loops) {
    json plane = nullptr;
    if (l.planar)
      plane = {{"normal", vec(l.plane_normal)},
               {"offset", round_to(l.plane_offset, 1e-6)}};
    loops.push_back({{"edges", l.edges},
                     {"silhouette_faces", l.silhouette_faces},
                     {"length", round_to(l.length, 1e-6)},
                     {"closed", l.closed},
                     {"planar", l.planar},
                     {"plane", plane}});
  }
  return {{"loops", loops},
          {"closed_loops", pl.closed_loops},
          {"planar_loops", pl.planar_loops}};
}

json summary_json(const SolidSummary& s) {
  return {{"faces", s.faces},
          {"orientation",
           {{"positive", s.positive},
            {"negative", s.negative},
            {"perpendicular", s.perpendicular},
            {"dual", s.dual}}},
          {"access",
           {{"fully_accessible", s.fully_accessible},
            {"partially_accessible", s.partially_accessible},
            {"fully_inaccessible", s.fully_inaccessible},
            {"unknown", s.unknown}}},
          {"element",
           {{"cavity", s.cavity},
            {"core", s.core},
            {"core_cavity", s.core_cavity},
            {"side_core", s.side_core}}},
          {"ambiguous", s.ambiguous},
          {"side_core_groups", s.side_core_groups},
          {"area", s.area},
          {"side_core_area_share", s.side_core_area_share},
          {"undercut_area_share", s.undercut_area_share}};
}

}  // namespace

std::string report_json(const AnalysisReport& r, int indent) {
  json j;
  j["schema"] = "demold.report/2";
  j["input"] = r.input;
  j["format"] = r.format;
  j["direction"] = vec(r.direction);
  if (r.auto_direction.used) {
    json ranked = json::array();
    for (const DirectionCandidate& c : r.auto_direction.ranked)
      ranked.push_back({{"direction", vec(c.direction)},
                        {"source", c.source},
                        {"side_core_groups", c.side_core_groups},
                        {"cost", c.cost},
                        {"side_actions",
                         {{"slider", c.sliders},
                          {"lifter", c.lifters},
                          {"bump_off", c.bump_offs},
                          {"none", c.no_action}}},
                        {"off_axis_deg", round_to(c.off_axis_deg, 1e-6)},
                        {"planar_parting", c.planar_parting},
                        {"undercut_area_share", c.undercut_area_share}});
    j["direction_auto"] = {{"chosen", vec(r.auto_direction.best)},
                           {"candidates", ranked}};
  }
  j["mode"] = mode_name(r.mode);
  j["parameters"] = {
      {"relative_deflection", r.params.load.relative_deflection},
      {"samples_per_solid", r.params.load.samples_per_solid},
      {"perpendicular_band_deg", r.params.access.perpendicular_band_deg},
      {"min_draft_deg", r.params.draft.min_draft_deg}};
  j["warnings"] = r.warnings;
  json solids = json::array();
  for (const SolidReport& s : r.solids) {
    json js;
    js["index"] = s.part.solid_index;
    js["bbox"] = {{"min", vec(s.part.bbox.lo)}, {"max", vec(s.part.bbox.hi)}};
    js["deflection"] = s.part.deflection;
    js["triangles"] = s.part.mesh.triangle_count();
    js["rays"] = s.access.ray_count;
    js["warnings"] = s.part.warnings;
    js["summary"] = summary_json(s.summary);
    js["summary"]["side_cores"] = side_core_count(s);
    js["exact"] = {{"sent", s.exact.sent},
                   {"replaced", s.exact.replaced},
                   {"timed_out", s.exact.timed_out},
                   {"failed", s.exact.failed},
                   {"killed", s.exact.killed},
                   {"crashed", s.exact.crashed},
                   {"lines_confirmed", s.exact.lines_confirmed},
                   {"witnesses_confirmed", s.exact.witnesses_confirmed},
                   {"lines_blocked", s.exact.lines_blocked},
                   {"lines_free_alone", s.exact.lines_free_alone},
                   {"overruled", s.exact.overruled},
                   {"lines_cast", s.exact.lines_cast},
                   {"lines_ms", s.exact.lines_ms}};
    json faces = json::array();
    for (const FaceAccess& f : s.access.faces) {
      json jf = face_json(f);
      // A mesh patch's fitted surface (mesh inputs only).
      if (f.id >= 1 && f.id <= static_cast<FaceId>(s.part.faces.size()) &&
          s.part.face(f.id).fitted) {
        const SurfaceFit& fit = s.part.face(f.id).fit;
        auto v = [](const Vec3& p) { return json::array({p.x, p.y, p.z}); };
        jf["fit"] = {{"origin", v(fit.origin)},
                     {"axis", v(fit.axis)},
                     {"radius", fit.radius},
                     {"half_angle_deg", fit.half_angle_deg},
                     {"max_residual", fit.max_residual}};
      }
      jf["draft"] = draft_json(s.draft, f.id);
      faces.push_back(jf);
    }
    add_features_json(js, faces, s.features);
    js["parting_line"] = parting_json(s.parting_line);
    js["faces"] = faces;
    js["timings_ms"] = timings_json(s.timings);
    solids.push_back(js);
  }
  j["solids"] = solids;
  json errors = json::array();
  for (const SolidError& e : r.solid_errors)
    errors.push_back({{"index", e.solid_index},
                      {"error", error_kind_name(e.kind)},
                      {"message", e.message}});
  j["solid_errors"] = errors;
  j["timings_ms"] = timings_json(r.timings);
  return j.dump(indent);
}

void print_report_warnings(std::ostream& err, const AnalysisReport& r) {
  for (const std::string& w : r.warnings)
    err << "demold: warning: " << w << "\n";
  err.flush();
}

void print_report_table(std::ostream& out, const AnalysisReport& r) {
  out << "demold: " << r.input << "  direction (" << r.direction.x << ", "
      << r.direction.y << ", " << r.direction.z << ")"
      << (r.auto_direction.used ? " (auto)" : "") << "  mode "
      << mode_name(r.mode) << "\n";
  if (r.auto_direction.used) {
    // The ranking's top candidates with their scores.
    out << "direction auto: cost in sliders (bump_off 0, slider 1, lifter 2, "
           "none 4), then undercut area, axes, planar parting line\n";
    const auto& ranked = r.auto_direction.ranked;
    for (size_t k = 0; k < ranked.size() && k < 5; ++k) {
      const DirectionCandidate& c = ranked[k];
      out << std::fixed << std::setprecision(3) << "  " << k + 1 << ". ("
          << c.direction.x << ", " << c.direction.y << ", " << c.direction.z
          << ") " << c.source << ": cost " << c.cost << " (slider " << c.sliders
          << ", lifter " << c.lifters << ", bump_off " << c.bump_offs
          << ", none " << c.no_action << "), undercut " << std::setprecision(1)
          << 100.0 * c.undercut_area_share << "%, off axis " << c.off_axis_deg
          << " deg, parting " << (c.planar_parting ? "planar" : "not planar")
          << "\n"
          << std::defaultfloat;
    }
  }
  for (const SolidError& e : r.solid_errors)
    out << "solid " << e.solid_index << ": " << error_kind_name(e.kind) << ": "
        << e.message << "\n";
  for (const SolidReport& s : r.solids) {
    out << "\nsolid " << s.part.solid_index << ": " << s.access.faces.size()
        << " faces, " << s.part.mesh.triangle_count() << " triangles, "
        << s.access.ray_count << " rays\n";
    out << std::left << std::setw(6) << "face" << std::setw(11) << "surface"
        << std::right << std::setw(12) << "area mm2"
        << "  " << std::left << std::setw(14) << "orientation" << std::setw(36)
        << "access" << std::right << std::setw(7) << "free"
        << "  " << std::left << std::setw(12) << "element" << std::setw(28)
        << "draft deg"
        << "ambiguous\n";
    for (const FaceAccess& f : s.access.faces) {
      std::string access = access_name(f.access);
      if (f.inaccessible_type)
        access += " t" + std::to_string(f.inaccessible_type);
      if (f.boundary == Boundary::kOuterBoundaryInaccessible) access += " OBI";
      if (f.boundary == Boundary::kPartialOuterBoundaryAccessible)
        access += " POBA";
      std::string why;
      for (const Reason a : f.ambiguity)
        why += (why.empty() ? "" : ",") + std::string(reason_name(a));
      std::ostringstream area;
      area << std::fixed << std::setprecision(2) << f.area;
      std::ostringstream frac;
      frac << std::fixed << std::setprecision(3) << f.accessible_fraction;
      out << std::left << std::setw(6) << f.id << std::setw(11)
          << surface_type_name(f.surface) << std::right << std::setw(12)
          << area.str() << "  " << std::left << std::setw(14)
          << orientation_name(f.orientation) << std::setw(36) << access
          << std::right << std::setw(7) << frac.str() << "  " << std::left
          << std::setw(12) << element_name(f.element) << std::setw(28)
          << draft_cell(s.draft, f.id) << why << "\n";
    }
    out << "legend: free = accessible share of the face's area; t1/t2 = "
           "inaccessible type (sweep cut off / shadowed); OBI = outer boundary "
           "inaccessible, POBA = partial outer boundary accessible; draft deg "
           "= "
           "class, least..greatest signed draft; ambiguous = why rays alone "
           "may be wrong (README)\n";
    const SolidSummary& m = s.summary;
    out << "summary: " << m.faces << " faces | positive " << m.positive
        << ", negative " << m.negative << ", perpendicular " << m.perpendicular
        << ", dual " << m.dual << " | fully accessible " << m.fully_accessible
        << ", partially " << m.partially_accessible << ", fully inaccessible "
        << m.fully_inaccessible << " | cavity " << m.cavity << ", core "
        << m.core << ", core/cavity " << m.core_cavity << ", side-core faces "
        << m.side_core << " | side cores " << side_core_count(s)
        << " | ambiguous " << m.ambiguous << "\n";
    out << std::fixed << std::setprecision(1) << "side-core area share "
        << 100.0 * m.side_core_area_share << "%, undercut area share "
        << 100.0 * m.undercut_area_share << "%\n"
        << std::defaultfloat;
    print_features_table(out, s.features);
    const PartingLine& pl = s.parting_line;
    out << "parting line: " << pl.loops.size() << " loop(s), "
        << pl.closed_loops << " closed, " << pl.planar_loops << " planar\n";
    for (size_t k = 0; k < pl.loops.size(); ++k) {
      const PartingLoop& l = pl.loops[k];
      out << "  loop " << k + 1 << ": " << l.edges.size() << " edge(s)";
      if (!l.silhouette_faces.empty())
        out << ", silhouettes of " << l.silhouette_faces.size() << " face(s)";
      out << std::fixed << std::setprecision(2) << ", " << l.length << " mm, "
          << (l.closed ? "closed" : "open") << ", "
          << (l.planar ? "planar" : "not planar");
      if (l.planar)
        out << std::setprecision(3) << " (n (" << l.plane_normal.x << ", "
            << l.plane_normal.y << ", " << l.plane_normal.z << "), offset "
            << l.plane_offset << ")";
      out << std::defaultfloat << "\n";
    }
  }
  const StageTimings& t = r.timings;
  out << std::fixed << std::setprecision(1) << "\ntimings ms: read " << t.read
      << ", heal " << t.heal << ", tessellate " << t.tessellate << ", sample "
      << t.sample << ", graph " << t.graph << ", bvh " << t.bvh << ", rays "
      << t.rays << ", classify " << t.classify << ", exact " << t.exact
      << ", features " << t.features;
  if (r.auto_direction.used) out << ", direction " << t.direction;
  out << ", total " << t.total << "\n" << std::defaultfloat;
}

}  // namespace demold
