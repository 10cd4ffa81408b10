// Pictures of an analysis report (visual.hpp; the glTF is in
// gltf_export.cpp).
#include "demold/visual.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "demold/error.hpp"
#include "demold/rays.hpp"

namespace demold {

Rgb element_colour(Element e) {
  switch (e) {
    case Element::kCavity:
      return {235, 150, 55};
    case Element::kCore:
      return {65, 125, 215};
    case Element::kCoreCavity:
      return {110, 185, 95};
    case Element::kSideCore:
      return {215, 45, 50};
    case Element::kAdditional:
      return {160, 95, 200};
    case Element::kUnknown:
      break;
  }
  return {150, 150, 150};
}

Rgb blocked_colour() { return {215, 45, 50}; }

Element display_element(const SolidReport& solid, FaceId face) {
  const FaceAccess& fa = solid.access.faces.at(face - 1);
  const auto& ff = solid.features.face_feature;
  if (face - 1 < static_cast<int>(ff.size()) && ff[face - 1] > 0) {
    const Feature& f = solid.features.features.at(ff[face - 1] - 1);
    switch (f.type) {
      case FeatureType::kCore:
        return Element::kCore;
      case FeatureType::kCavity:
        return Element::kCavity;
      case FeatureType::kCoreCavity:
        return Element::kCoreCavity;
      case FeatureType::kAdditional:
        return Element::kAdditional;
      case FeatureType::kTypeIIntersection:
        break;
      default:
        if (f.side_core()) return Element::kSideCore;
    }
  }
  return fa.element;
}

std::vector<uint8_t> blocked_triangles(const SolidReport& solid,
                                       const Vec3& direction) {
  const PartData& part = solid.part;
  std::vector<uint8_t> blocked(part.mesh.triangle_count(), 0);
  bool any = false;
  for (const FaceAccess& fa : solid.access.faces)
    any |= fa.access == Access::kPartiallyAccessible;
  if (!any) return blocked;
  const Vec3 d = normalized(direction);
  const AccessParams ap{};
  const double size = part.scale();
  const double deflection = part.deflection_or_default();
  const double offset =
      std::max(ap.origin_offset_deflections * deflection, 1e-7 * size);
  const double perp_offset =
      std::max(3.0 * deflection, ap.perpendicular_offset_relative * size);
  RayScene scene(part.mesh);
  for (const FaceAccess& fa : solid.access.faces) {
    if (fa.access != Access::kPartiallyAccessible) continue;
    const FaceData& face = part.face(fa.id);
    for (const RegionAccess& region : fa.regions) {
      // Regions of one access are blocked or free as a whole.
      if (region.access != Access::kPartiallyAccessible) {
        for (uint32_t t : region.triangles)
          blocked[t] = region.access == Access::kFullyInaccessible;
        continue;
      }
      std::vector<uint8_t> in_region(part.mesh.triangle_count(), 0);
      for (uint32_t t : region.triangles) in_region[t] = 1;
      // Rays of the region's samples, as the classification traced them.
      std::vector<Ray> rays;
      std::vector<size_t> owner;
      std::vector<Vec3> points;
      const bool perp = region.orientation == Orientation::kPerpendicular;
      for (const FaceSample& s : face.samples) {
        if (s.triangle >= in_region.size() || !in_region[s.triangle]) continue;
        const size_t k = points.size();
        points.push_back(s.point);
        if (perp) {
          for (double sign : {1.0, -1.0}) {
            Ray r;
            r.origin = s.point + s.normal * perp_offset;
            r.direction = d * sign;
            rays.push_back(r);
            owner.push_back(k);
          }
        } else {
          Ray r;
          r.origin = s.point + s.normal * offset;
          r.direction = region.orientation == Orientation::kNegative ? -d : d;
          rays.push_back(r);
          owner.push_back(k);
        }
      }
      if (points.empty()) continue;
      std::vector<RayHit> hits;
      scene.intersect(rays, hits);
      // Perpendicular samples are free when either way is free.
      std::vector<int> hit_count(points.size(), 0), ray_count(points.size(), 0);
      for (size_t i = 0; i < rays.size(); ++i) {
        ++ray_count[owner[i]];
        hit_count[owner[i]] += hits[i].hit();
      }
      for (uint32_t t : region.triangles) {
        const Vec3 c = part.mesh.triangle_centroid(t);
        size_t best = 0;
        double best_d = 1e300;
        for (size_t k = 0; k < points.size(); ++k) {
          const Vec3 q = points[k] - c;
          const double dd = dot(q, q);
          if (dd < best_d) {
            best_d = dd;
            best = k;
          }
        }
        blocked[t] = hit_count[best] == ray_count[best];
      }
    }
  }
  return blocked;
}

std::vector<Rgb> triangle_colours(const SolidReport& solid,
                                  const Vec3& /*direction*/,
                                  const std::vector<uint8_t>& blocked) {
  const PartData& part = solid.part;
  std::vector<Rgb> colours(part.mesh.triangle_count(),
                           element_colour(Element::kUnknown));
  for (const FaceAccess& fa : solid.access.faces) {
    const Element shown = display_element(solid, fa.id);
    const FaceData& face = part.face(fa.id);
    for (uint32_t t : face.triangles) colours[t] = element_colour(shown);
    if (fa.access != Access::kPartiallyAccessible) continue;
    // The free part of a partial face: the side that frees it.
    for (const RegionAccess& r : fa.regions) {
      Element free_side = Element::kCoreCavity;
      if (r.orientation == Orientation::kPositive) free_side = Element::kCavity;
      if (r.orientation == Orientation::kNegative) free_side = Element::kCore;
      if (r.orientation == Orientation::kPerpendicular)
        free_side =
            r.free_plus_fraction > 0 && r.free_minus_fraction <= 0
                ? Element::kCavity
                : (r.free_minus_fraction > 0 && r.free_plus_fraction <= 0
                       ? Element::kCore
                       : Element::kCoreCavity);
      for (uint32_t t : r.triangles)
        colours[t] = blocked[t] ? blocked_colour() : element_colour(free_side);
    }
  }
  return colours;
}

std::vector<std::string> parse_views(const std::string& text) {
  std::vector<std::string> views;
  std::stringstream in(text);
  std::string v;
  while (std::getline(in, v, ',')) {
    if (v == "d" || v == "+d" || v == "-d" || v == "iso" || v == "iso-" ||
        v == "draft")
      views.push_back(v == "d" ? "+d" : v);
    else
      throw Error(ErrorKind::kBadParameter,
                  "unknown view '" + v + "' (iso, iso-, +d, -d, draft)");
  }
  if (views.empty()) throw Error(ErrorKind::kBadParameter, "no views given");
  return views;
}

void parse_size(const std::string& text, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 ||
      (x != 'x' && x != 'X') || w < 64 || h < 48 || w > 8192 || h > 8192)
    throw Error(
        ErrorKind::kBadParameter,
        "--size must be WxH with 64 <= W, 48 <= H, both <= 8192, not '" + text +
            "'");
  width = w;
  height = h;
}

namespace {

// All solids in one mesh; face keys made unique across solids.
struct Combined {
  TaggedMesh mesh;
  std::vector<Rgb> colours;
  std::vector<uint8_t> hatched, probe;
};

Vec3 feature_anchor(const SolidReport& s, const Feature& f) {
  Vec3 sum;
  double area = 0;
  for (FaceId id : f.faces)
    for (uint32_t t : s.part.face(id).triangles) {
      const double a = s.part.mesh.triangle_area(t);
      sum += s.part.mesh.triangle_centroid(t) * a;
      area += a;
    }
  return area > 0 ? sum / area : Vec3{};
}

const Rgb kReleaseColour{120, 0, 110}, kNoReleaseColour{200, 30, 40};

// More side cores than this crowd the views: they are numbered 1..n in
// the views, and a list beside the views says which feature each is.
constexpr int kCrowdedSideCores = 6;

// Every side core of the report: an arrow along its release, or a ring
// when it has no straight release; numbered and listed when crowded.
struct SideCoreMarks {
  std::vector<Arrow> arrows;
  std::vector<Marker> markers;
  std::vector<std::string> list;
};

SideCoreMarks side_core_marks(const AnalysisReport& report, double diag) {
  int count = 0;
  for (const SolidReport& s : report.solids)
    for (const Feature& f : s.features.features) count += f.side_core();
  const bool crowded = count > kCrowdedSideCores;
  SideCoreMarks out;
  if (crowded) out.list.push_back("side cores:");
  int k = 0;
  struct Run {
    int solid = 0, first_k = 0, first_feature = 0, last_feature = 0, count = 0;
  } run;
  for (const SolidReport& s : report.solids)
    for (const Feature& f : s.features.features) {
      if (!f.side_core()) continue;
      const std::string feature =
          (report.solids.size() > 1
               ? "S" + std::to_string(s.part.solid_index) + " "
               : "") +
          "F" + std::to_string(f.id);
      const std::string label = crowded ? std::to_string(++k) : feature;
      if (f.has_release) {
        Arrow a;
        a.from = feature_anchor(s, f);
        a.direction = normalized(f.release_direction);
        a.length = std::min(std::max(0.25 * diag, f.stroke), 0.45 * diag);
        a.colour = kReleaseColour;
        a.label = label;
        out.arrows.push_back(a);
      } else {
        out.markers.push_back({feature_anchor(s, f), label, kNoReleaseColour});
      }
      if (!crowded) continue;
      const Vec3 r = normalized(f.release_direction);
      char line[160];
      if (f.has_release) {
        std::snprintf(line, sizeof line, "%2s %s %s (%.2g,%.2g,%.2g)",
                      label.c_str(), feature.c_str(),
                      side_action_name(f.side_action), r.x + 0.0, r.y + 0.0,
                      r.z + 0.0);
        out.list.push_back(line);
        run = {};
        continue;
      }
      // Side cores in a row without a release, of features in a row: one
      // line ("3-9 F3-F9 no straight release").
      if (run.count > 0 && run.solid == s.part.solid_index &&
          run.last_feature + 1 == f.id) {
        out.list.pop_back();
      } else {
        run = {s.part.solid_index, k, f.id, 0, 0};
      }
      run.last_feature = f.id;
      ++run.count;
      const std::string prefix =
          report.solids.size() > 1
              ? "S" + std::to_string(s.part.solid_index) + " "
              : "";
      if (run.count == 1)
        std::snprintf(line, sizeof line, "%2s %s no straight release",
                      label.c_str(), feature.c_str());
      else
        std::snprintf(line, sizeof line, "%d-%d %sF%d-F%d no straight release",
                      run.first_k, k, prefix.c_str(), run.first_feature, f.id);
      out.list.push_back(line);
    }
  return out;
}

}  // namespace

Rgb draft_colour(DraftClass c) {
  switch (c) {
    case DraftClass::kDraftOk:
      return {70, 165, 80};
    case DraftClass::kRequiresDraft:
      return {240, 190, 40};
    case DraftClass::kNegative:
      return {215, 45, 50};
    case DraftClass::kStraddle:
      return {160, 70, 200};
    case DraftClass::kUnknown:
      break;
  }
  return {160, 160, 160};
}

Image render_report(const AnalysisReport& report, const PictureOptions& given) {
  // "draft" among the views colours every view by the faces' draft class.
  PictureOptions opts = given;
  const bool by_draft =
      std::count(opts.views.begin(), opts.views.end(), "draft") > 0;
  opts.views.erase(std::remove(opts.views.begin(), opts.views.end(), "draft"),
                   opts.views.end());
  if (opts.views.empty()) opts.views = PictureOptions{}.views;
  const Vec3 d = normalized(report.direction);
  Combined all;
  BBox box;
  int32_t face_offset = 0;
  RenderInput in;
  bool any_blocked = false;
  std::map<Element, bool> present;
  double probe_offset = 0;
  for (const SolidReport& s : report.solids) {
    // Partial faces: regions of one access are blocked or free as a whole;
    // partial regions are decided per pixel by shadow probes along their
    // direction(s) (+d for positive, -d for negative, both ways for
    // perpendicular regions: blocked when both are).
    std::vector<uint8_t> blocked(s.part.mesh.triangle_count(), 0);
    std::vector<uint8_t> probe(s.part.mesh.triangle_count(), 0);
    for (const FaceAccess& fa : s.access.faces) {
      if (fa.access != Access::kPartiallyAccessible) continue;
      for (const RegionAccess& r : fa.regions)
        for (uint32_t t : r.triangles) {
          if (r.access == Access::kFullyInaccessible) blocked[t] = 1;
          if (r.access != Access::kPartiallyAccessible) continue;
          probe[t] = r.orientation == Orientation::kPositive   ? 1
                     : r.orientation == Orientation::kNegative ? 2
                                                               : 3;
          any_blocked = true;
        }
    }
    const double size = s.part.scale();
    const double deflection = s.part.deflection_or_default();
    probe_offset =
        std::max(probe_offset, std::max(3.0 * deflection, 1e-3 * size));
    if (by_draft) {
      std::fill(blocked.begin(), blocked.end(), 0);
      std::fill(probe.begin(), probe.end(), 0);
    }
    std::vector<Rgb> colours = triangle_colours(s, d, blocked);
    if (by_draft)
      for (const FaceDraft& fd : s.draft.faces)
        for (uint32_t t : s.part.face(fd.id).triangles)
          colours[t] = draft_colour(fd.cls);
    const uint32_t base = static_cast<uint32_t>(all.mesh.vertices.size());
    for (const Vec3& p : s.part.mesh.vertices) {
      all.mesh.vertices.push_back(p);
      box.add(p);
    }
    for (size_t t = 0; t < s.part.mesh.triangle_count(); ++t) {
      const auto& tr = s.part.mesh.triangles[t];
      all.mesh.triangles.push_back({tr[0] + base, tr[1] + base, tr[2] + base});
      all.mesh.triangle_face.push_back(s.part.mesh.triangle_face[t] +
                                       face_offset);
      all.colours.push_back(colours[t]);
      all.hatched.push_back(blocked[t]);
      all.probe.push_back(probe[t]);
      any_blocked |= blocked[t] != 0;
    }
    face_offset += static_cast<int32_t>(s.part.faces.size()) + 1;
    for (const FaceAccess& fa : s.access.faces)
      present[display_element(s, fa.id)] = true;
  }
  const double diag = box.empty() ? 1.0 : std::max(box.diagonal(), 1e-6);
  if (!box.empty()) {
    // The parting direction from the top of the part (along d).
    const Vec3 c = (box.lo + box.hi) * 0.5;
    double top = -1e300;
    for (const Vec3& p : all.mesh.vertices) top = std::max(top, dot(p - c, d));
    Arrow a;
    a.from = c + d * top;
    a.direction = d;
    a.length = 0.3 * diag;
    a.colour = {20, 20, 20};
    a.label = "d";
    a.thickness = 3;
    a.corner_when_along_view = true;  // off the part in the +-d views
    in.arrows.push_back(a);
  }
  const SideCoreMarks marks = side_core_marks(report, diag);
  in.arrows.insert(in.arrows.end(), marks.arrows.begin(), marks.arrows.end());
  in.markers = marks.markers;
  in.side_list = marks.list;
  const bool any_release = !marks.arrows.empty();
  const std::pair<Element, const char*> legend[] = {
      {Element::kCavity, "cavity"},          {Element::kCore, "core"},
      {Element::kCoreCavity, "core/cavity"}, {Element::kSideCore, "side core"},
      {Element::kAdditional, "additional"},  {Element::kUnknown, "unknown"}};
  if (by_draft) {
    char min_draft[64];
    std::snprintf(min_draft, sizeof min_draft, "draft_ok (>= %.3g deg)",
                  report.params.draft.min_draft_deg);
    in.legend.push_back({draft_colour(DraftClass::kDraftOk), min_draft, false});
    for (DraftClass c : {DraftClass::kRequiresDraft, DraftClass::kNegative,
                         DraftClass::kStraddle})
      in.legend.push_back({draft_colour(c), draft_class_name(c), false});
  } else {
    for (const auto& [e, name] : legend)
      if (present.count(e) || e != Element::kUnknown)
        in.legend.push_back({element_colour(e), name, false});
  }
  if (any_blocked && !by_draft)
    in.legend.push_back(
        {blocked_colour(), "blocked part of a partial face", true});
  in.legend.push_back({{20, 20, 20}, "d: parting direction", false});
  if (any_release)
    in.legend.push_back({kReleaseColour,
                         marks.list.empty()
                             ? "F<n>: release direction of undercut feature n"
                             : "<k>: release direction of side core k (list)",
                         false});
  if (!marks.markers.empty())
    in.legend.push_back({kNoReleaseColour,
                         marks.list.empty()
                             ? "ring F<n>: side core without a straight release"
                             : "ring <k>: side core k, no straight release",
                         false});
  char dir[96];
  std::snprintf(dir, sizeof dir, "d = (%.3g, %.3g, %.3g)", d.x, d.y, d.z);
  std::string name = report.input;
  const size_t slash = name.find_last_of('/');
  if (slash != std::string::npos) name = name.substr(slash + 1);
  in.title = name + "   " + dir;
  int side_cores = 0;
  for (const SolidReport& s : report.solids)
    side_cores += s.features.side_cores;
  in.title += "   side cores: " + std::to_string(side_cores);
  in.mesh = &all.mesh;
  in.triangle_colour = all.colours;
  in.triangle_hatched = all.hatched;
  in.triangle_probe = all.probe;
  in.probe_direction = d;
  in.probe_offset = probe_offset;
  in.probe_blocked_colour = blocked_colour();
  RenderParams rp;
  rp.width = opts.width;
  rp.height = opts.height;
  for (const std::string& v : opts.views) rp.views.push_back(named_view(v, d));
  if (all.mesh.triangles.empty())
    return Image(opts.width, opts.height, rp.background);
  return render(in, rp);
}

}  // namespace demold
