// The reference's JSON ("demold.reference/1") and table, and the verified
// releases read back from an analysis report.
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "demold/error.hpp"
#include "demold/reference.hpp"

namespace demold {
namespace {

using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x, v.y, v.z}); }
double round_to(double v, double unit) { return std::round(v / unit) * unit; }

json face_json(const ReferenceFace& f) {
  return {
      {"id", f.id},
      {"area", f.area},
      {"access", f.access == Access::kUnknown ? json(nullptr)
                                              : json(access_name(f.access))},
      {"accessible_fraction", round_to(f.accessible_fraction, 1e-6)},
      {"samples", f.samples},
      {"blocked", f.blocked},
      {"positive", f.positive},
      {"negative", f.negative},
      {"perpendicular", f.perpendicular},
      {"margin", f.margin},
      {"start_offset", f.start_offset}};
}

json release_json(const ReleaseCheck& c) {
  json faces = json::array();
  for (size_t i = 0; i < c.query.faces.size(); ++i) {
    json jf = {{"id", c.query.faces[i]}};
    if (i < c.samples.size()) {
      jf["samples"] = c.samples[i];
      jf["blocked"] = c.blocked[i];
      jf["free_fraction"] = round_to(c.free_fraction[i], 1e-6);
    }
    faces.push_back(jf);
  }
  json j = {{"label", c.query.label},
            {"solid", c.query.solid_index},
            {"feature", c.query.feature_id},
            {"direction", vec(c.query.direction)},
            {"faces", faces},
            {"free", c.free}};
  if (!c.problem.empty()) j["problem"] = c.problem;
  return j;
}

}  // namespace

std::string reference_json(const ReferenceResult& r, int indent) {
  const ReferenceParams& p = r.params;
  json j;
  j["schema"] = "demold.reference/1";
  j["input"] = r.input;
  j["direction"] = vec(r.direction);
  j["parameters"] = {{"samples_per_face", p.samples_per_face},
                     {"samples_per_solid", p.samples_per_solid},
                     {"max_samples_per_face", p.max_samples_per_face},
                     {"perpendicular_band_deg", p.perpendicular_band_deg},
                     {"margin_tolerances", p.margin_tolerances},
                     {"margin_relative", p.margin_relative},
                     {"start_tolerances", p.start_tolerances},
                     {"start_relative", p.start_relative},
                     {"release_free_share", p.release_free_share}};
  j["warnings"] = r.warnings;
  json solids = json::array();
  for (const ReferenceSolid& s : r.solids) {
    json faces = json::array();
    for (const ReferenceFace& f : s.faces) faces.push_back(face_json(f));
    solids.push_back({{"index", s.solid_index},
                      {"lines", s.lines},
                      {"ms", s.ms},
                      {"faces", faces}});
  }
  j["solids"] = solids;
  json releases = json::array();
  for (const ReleaseCheck& c : r.releases) releases.push_back(release_json(c));
  j["releases"] = releases;
  if (!r.trace.empty()) {
    json trace = json::array();
    for (const TracedLine& t : r.trace)
      trace.push_back(
          {{"point", vec(t.point)},
           {"normal", vec(t.normal)},
           {"direction", vec(t.direction)},
           {"offset", t.offset},
           {"blocked", t.blocked},
           {"hit_face", t.hit_face ? json(t.hit_face) : json(nullptr)},
           {"hit_distance", t.hit_distance}});
    j["trace"] = trace;
  }
  j["ms"] = r.ms;
  return j.dump(indent);
}

void print_reference_table(std::ostream& out, const ReferenceResult& r) {
  out << "demold reference: " << r.input << "  direction (" << r.direction.x
      << ", " << r.direction.y << ", " << r.direction.z << ")\n";
  for (const std::string& w : r.warnings) out << "warning: " << w << "\n";
  for (const ReferenceSolid& s : r.solids) {
    int counts[4] = {0, 0, 0, 0};
    for (const ReferenceFace& f : s.faces) ++counts[static_cast<int>(f.access)];
    out << "\nsolid " << s.solid_index << ": " << s.faces.size() << " faces, "
        << s.lines << " lines, " << std::fixed << std::setprecision(0) << s.ms
        << " ms | fully accessible "
        << counts[static_cast<int>(Access::kFullyAccessible)] << ", partially "
        << counts[static_cast<int>(Access::kPartiallyAccessible)]
        << ", fully inaccessible "
        << counts[static_cast<int>(Access::kFullyInaccessible)]
        << ", no samples " << counts[static_cast<int>(Access::kUnknown)]
        << std::defaultfloat << "\n";
    out << std::left << std::setw(6) << "face" << std::right << std::setw(12)
        << "area mm2"
        << "  " << std::left << std::setw(22) << "access" << std::right
        << std::setw(7) << "free" << std::setw(9) << "blocked"
        << "\n";
    for (const ReferenceFace& f : s.faces) {
      if (f.access == Access::kFullyAccessible) continue;
      std::ostringstream area, frac;
      area << std::fixed << std::setprecision(2) << f.area;
      frac << std::fixed << std::setprecision(3) << f.accessible_fraction;
      out << std::left << std::setw(6) << f.id << std::right << std::setw(12)
          << area.str() << "  " << std::left << std::setw(22)
          << (f.access == Access::kUnknown ? "no samples"
                                           : access_name(f.access))
          << std::right << std::setw(7) << frac.str() << std::setw(9)
          << (std::to_string(f.blocked) + "/" + std::to_string(f.samples))
          << "\n";
    }
  }
  if (!r.trace.empty()) {
    out << "\ntrace of face " << r.params.trace_solid << ":"
        << r.params.trace_face
        << " (point, normal, direction: hit face at mm)\n";
    for (const TracedLine& t : r.trace) {
      out << std::setprecision(6) << "  (" << t.point.x << ", " << t.point.y
          << ", " << t.point.z << ") n (" << std::setprecision(3) << t.normal.x
          << ", " << t.normal.y << ", " << t.normal.z << ") along ("
          << t.direction.x << ", " << t.direction.y << ", " << t.direction.z
          << "): ";
      if (t.blocked)
        out << "face " << t.hit_face << " at " << std::setprecision(6)
            << t.hit_distance << "\n";
      else
        out << "free\n";
    }
    out << std::defaultfloat;
  }
  if (r.releases.empty()) return;
  int free = 0;
  for (const ReleaseCheck& c : r.releases) free += c.free;
  out << "\nreleases: " << free << " of " << r.releases.size() << " free\n";
  for (const ReleaseCheck& c : r.releases) {
    if (c.free) continue;
    out << "  " << c.query.label << " solid " << c.query.solid_index
        << " feature #" << c.query.feature_id << " not free";
    for (size_t i = 0; i < c.samples.size(); ++i)
      if (c.blocked[i] > 0)
        out << ", face " << c.query.faces[i] << " " << c.blocked[i] << "/"
            << c.samples[i];
    if (!c.problem.empty()) out << " (" << c.problem << ")";
    out << "\n";
  }
}

std::vector<ReleaseQuery> verified_releases(
    const std::string& report_json_text) {
  json j;
  try {
    j = json::parse(report_json_text);
  } catch (const json::exception& e) {
    throw Error(ErrorKind::kBadParameter,
                std::string("releases: not JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("solids") || !j["solids"].is_array())
    throw Error(ErrorKind::kBadParameter,
                "releases: not a demold report (no solids[])");
  std::vector<ReleaseQuery> out;
  const std::string label = j.value("mode", std::string("report"));
  try {
    for (const json& s : j["solids"]) {
      if (!s.contains("features")) continue;
      for (const json& f : s["features"]) {
        if (!f.value("verified", false)) continue;
        const json& r = f["release_direction"];
        if (!r.is_array() || r.size() != 3) continue;
        ReleaseQuery q;
        q.label = label;
        q.solid_index = s.value("index", 0);
        q.feature_id = f.value("id", 0);
        q.direction = {r[0].get<double>(), r[1].get<double>(),
                       r[2].get<double>()};
        for (const json& id : f["faces"]) q.faces.push_back(id.get<FaceId>());
        if (f.contains("split_faces") && f["split_faces"].is_array())
          for (const json& id : f["split_faces"])
            q.split_faces.push_back(id.get<FaceId>());
        out.push_back(std::move(q));
      }
    }
  } catch (const json::exception& e) {
    throw Error(ErrorKind::kBadParameter,
                std::string("releases: bad feature entry: ") + e.what());
  }
  return out;
}

}  // namespace demold
