// Features in the JSON report (README "Features") and the table.
#include "report_features.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace demold {
namespace {

using nlohmann::json;

double round_to(double v, double unit) {
  return std::round(v / unit) * unit + 0.0;  // + 0.0: no -0
}
// Directions rounded to 1e-9: no -1.35e-14 noise in a report.
json vec(const Vec3& v) {
  return json::array(
      {round_to(v.x, 1e-9), round_to(v.y, 1e-9), round_to(v.z, 1e-9)});
}
// A length or area that applies only to a feature with a release.
json with_release(const Feature& f, double v) {
  return f.has_release ? json(round_to(v, 1e-6)) : json(nullptr);
}

}  // namespace

void add_features_json(json& solid, json& faces, const FeatureResult& fr) {
  json list = json::array();
  for (const Feature& f : fr.features) {
    json dirs = json::array();
    for (const Vec3& d : f.loop_directions) dirs.push_back(vec(d));
    list.push_back({
        {"id", f.id},
        {"type", feature_type_name(f.type)},
        {"side_core", f.side_core()},
        {"faces", f.faces},
        {"loops", f.loops},
        {"release_direction",
         f.has_release ? vec(f.release_direction) : json(nullptr)},
        {"no_straight_release", f.no_straight_release},
        {"verified", f.verified},
        {"loop_directions", dirs},
        {"parent", f.parent ? json(f.parent) : json(nullptr)},
        {"children", f.children},
        {"intersects", f.intersects},
        {"child_kind",
         f.child_kind.empty() ? json(nullptr) : json(f.child_kind)},
        {"split_faces", f.split_faces},
        {"stroke", with_release(f, f.stroke)},
        {"projected_area", with_release(f, f.projected_area)},
        {"depth", with_release(f, f.depth)},
        {"side_action",
         f.side_core() ? json(side_action_name(f.side_action)) : json(nullptr)},
        {"side_action_pull", f.side_core() && f.side_action != SideAction::kNone
                                 ? vec(f.action_pull)
                                 : json(nullptr)},
        {"side_action_stroke",
         f.side_core() && f.side_action != SideAction::kNone
             ? json(round_to(f.action_stroke, 1e-6))
             : json(nullptr)},
    });
  }
  solid["features"] = list;
  solid["feature_summary"] = {{"side_cores", fr.side_cores},
                              {"side_actions",
                               {{"slider", fr.sliders},
                                {"lifter", fr.lifters},
                                {"bump_off", fr.bump_offs},
                                {"none", fr.no_action}}},
                              {"convex_hull_faces", fr.convex_hull_faces},
                              {"split_faces", fr.split_faces},
                              {"ms", fr.ms}};
  for (json& face : faces) {
    const int id = face.value("id", 0);
    const int feature =
        id >= 1 && static_cast<size_t>(id) <= fr.face_feature.size()
            ? fr.face_feature[id - 1]
            : 0;
    face["feature"] = feature ? json(feature) : json(nullptr);
  }
}

namespace {

std::string direction_text(const Vec3& v) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << "(" << v.x << ", " << v.y << ", "
    << v.z << ")";
  return o.str();
}

}  // namespace

std::vector<std::string> feature_pulls(const Feature& f) {
  std::vector<std::string> out;
  if (f.type == FeatureType::kUnboundedTypeII && !f.loop_directions.empty()) {
    // Each loop's side core pulls its share of the faces (samples_covered).
    for (const Vec3& d : f.loop_directions)
      out.push_back(direction_text(d) + " verified (its share)");
    return out;
  }
  if (f.has_release && f.verified) {
    out.push_back(direction_text(f.release_direction) + " verified");
    return out;
  }
  // The best unverified straight pull: the release the search kept, else
  // the first loop's Appendix B direction.
  if (f.has_release)
    out.push_back(direction_text(f.release_direction) + " not verified");
  else if (!f.loop_directions.empty())
    out.push_back(direction_text(f.loop_directions.front()) + " not verified");
  if (f.side_action == SideAction::kLifter ||
      f.side_action == SideAction::kBumpOff)
    out.push_back(direction_text(f.action_pull) + " " +
                  side_action_name(f.side_action) + " (over its stroke)");
  return out;
}

void print_features_table(std::ostream& out, const FeatureResult& fr) {
  if (fr.features.empty()) return;
  out << "features: " << fr.features.size() << ", side cores " << fr.side_cores
      << " (slider " << fr.sliders << ", lifter " << fr.lifters << ", bump_off "
      << fr.bump_offs << ", none " << fr.no_action << ")\n";
  for (const Feature& f : fr.features) {
    if (!f.side_core()) continue;
    out << "  side core #" << f.id << " " << feature_type_name(f.type)
        << ", faces";
    for (FaceId x : f.faces) out << " " << x;
    if (f.parent) out << ", in #" << f.parent;
    out << ": " << side_action_name(f.side_action);
    if (f.side_action != SideAction::kNone)
      out << std::fixed << std::setprecision(3) << ", stroke "
          << f.action_stroke << " mm" << std::defaultfloat;
    if (f.has_release && f.projected_area > 0)
      out << std::fixed << std::setprecision(2) << ", area " << f.projected_area
          << " mm2" << std::defaultfloat;
    if (f.no_straight_release) out << ", no straight release";
    for (int t : f.intersects) out << ", shuts off at #" << t;
    out << "\n";
    const std::vector<std::string> pulls = feature_pulls(f);
    if (pulls.empty()) out << "      pulls: none found\n";
    for (const std::string& p : pulls) out << "      pulls " << p << "\n";
  }
}

}  // namespace demold
