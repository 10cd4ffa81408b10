// Features in the JSON report (README "Features") and the table.
#include "report_features.hpp"

#include <cmath>
#include <iomanip>

namespace demold {
namespace {

using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x, v.y, v.z}); }
double round_to(double v, double unit) { return std::round(v / unit) * unit; }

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
        {"stroke", round_to(f.stroke, 1e-6)},
        {"projected_area", round_to(f.projected_area, 1e-6)},
        {"depth", round_to(f.depth, 1e-6)},
    });
  }
  solid["features"] = list;
  solid["feature_summary"] = {{"side_cores", fr.side_cores},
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

void print_features_table(std::ostream& out, const FeatureResult& fr) {
  if (fr.features.empty()) return;
  out << "features: " << fr.features.size() << ", side cores " << fr.side_cores
      << "\n";
  for (const Feature& f : fr.features) {
    if (!f.side_core()) continue;
    out << "  side core #" << f.id << " " << feature_type_name(f.type)
        << ", faces";
    for (FaceId x : f.faces) out << " " << x;
    if (f.parent) out << ", in #" << f.parent;
    if (f.has_release) {
      out << std::fixed << std::setprecision(3) << ", pulls ("
          << f.release_direction.x << ", " << f.release_direction.y << ", "
          << f.release_direction.z << ")" << std::setprecision(2) << ", stroke "
          << f.stroke << " mm, area " << f.projected_area << " mm2"
          << (f.verified ? "" : " (not verified)") << std::defaultfloat;
    } else if (f.no_straight_release) {
      out << ", no straight release";
    }
    for (int t : f.intersects) out << ", shuts off at #" << t;
    out << "\n";
  }
}

}  // namespace demold
