// recognize_features: the steps of the paper's feature recognition in its
// order (§4.1): protrusions, depressions with Type-I and Type-II
// intersections, then the groups of the remaining faces.
#include <algorithm>
#include <chrono>

#include "features_internal.hpp"
#include "stopwatch.hpp"

namespace demold {

const char* feature_type_name(FeatureType t) {
  switch (t) {
    case FeatureType::kSimpleProtrusion:
      return "simple_protrusion";
    case FeatureType::kBlindDepression:
      return "blind_depression";
    case FeatureType::kThroughDepression:
      return "through_depression";
    case FeatureType::kThroughDepressionOneSide:
      return "through_depression_one_side";
    case FeatureType::kTypeIIntersection:
      return "type_i_intersection";
    case FeatureType::kBoundedTypeII:
      return "bounded_type_ii";
    case FeatureType::kUnboundedTypeII:
      return "unbounded_type_ii";
    case FeatureType::kSplitCoreDepression:
      return "split_core_depression";
    case FeatureType::kCore:
      return "core";
    case FeatureType::kCavity:
      return "cavity";
    case FeatureType::kCoreCavity:
      return "core_cavity";
    case FeatureType::kAdditional:
      break;
  }
  return "additional";
}

const char* side_action_name(SideAction a) {
  switch (a) {
    case SideAction::kSlider:
      return "slider";
    case SideAction::kLifter:
      return "lifter";
    case SideAction::kBumpOff:
      return "bump_off";
    case SideAction::kNone:
      break;
  }
  return "none";
}

bool Feature::side_core() const {
  switch (type) {
    case FeatureType::kTypeIIntersection:
    case FeatureType::kCore:
    case FeatureType::kCavity:
    case FeatureType::kCoreCavity:
    case FeatureType::kAdditional:
      return false;
    case FeatureType::kSimpleProtrusion:
      // Moldable by the core and cavity when every face is accessible.
      return has_release || no_straight_release;
    default:
      return true;
  }
}

FeatureResult recognize_features(const PartData& part,
                                 const AccessResult& access,
                                 const RayScene& scene,
                                 const FeatureParams& params) {
  using namespace features_detail;
  const auto start = std::chrono::steady_clock::now();
  Context ctx{part, access, scene, params, normalized(access.direction),
              1,    1e-3,   {},    {}};
  ctx.size = part.scale();
  ctx.deflection = part.deflection_or_default();
  const ProbeOrigins origins(part, access.params);
  ctx.origins = &origins;
  prepare_probe_samples(ctx);

  FeatureResult result;
  const size_t n = part.faces.size();
  std::vector<int> owner(n, 0);
  std::vector<Feature>& out = result.features;

  // §5: protrusions. A protrusion whose faces are all accessible along ±d
  // is molded by the core and cavity (Appendix B); otherwise it gets a
  // release direction from its concave loop.
  const std::vector<Protrusion> protrusions = find_protrusions(ctx);
  for (const Protrusion& p : protrusions) {
    Feature f;
    f.id = static_cast<int>(out.size()) + 1;
    f.type = FeatureType::kSimpleProtrusion;
    f.faces = as_vector(p.faces);
    f.loops.push_back(loop_ids(part.graph, p.loop));
    bool all_free = true;
    for (FaceId x : p.faces)
      all_free &= ctx.fa(x).access == Access::kFullyAccessible;
    if (!all_free) {
      Vec3 r;
      if (appendix_b_direction(ctx, p.loop, p.faces, r,
                               /*away_from_loop=*/true)) {
        f.loop_directions.push_back(r);
        // The protrusion's faces free along r: the concave loop is where
        // the side core shuts off against the base.
        if (verify_or_search(ctx, p.faces, r, {}, /*single_opening=*/true)) {
          f.has_release = f.verified = true;
          f.release_direction = r;
          measure(ctx, p.faces, {p.loop}, r, f);
        } else {
          f.no_straight_release = true;
        }
      } else {
        f.no_straight_release = true;
      }
    }
    for (FaceId x : p.faces) owner[x - 1] = f.id;
    out.push_back(std::move(f));
  }

  std::vector<char> hull = convex_hull_faces(ctx);
  for (size_t i = 0; i < n; ++i)
    if (hull[i]) result.convex_hull_faces.push_back(static_cast<FaceId>(i + 1));
  FaceSet additional;
  recognize_depressions(ctx, protrusions, hull, out, owner, additional);
  group_remaining(ctx, additional, out, owner);

  result.face_feature = owner;
  for (size_t i = 0; i < n; ++i)
    if (ctx.split[i]) result.split_faces.push_back(static_cast<FaceId>(i + 1));
  assign_side_actions(ctx, out);
  for (const Feature& f : out) {
    if (!f.side_core()) continue;
    ++result.side_cores;
    result.sliders += f.side_action == SideAction::kSlider;
    result.lifters += f.side_action == SideAction::kLifter;
    result.bump_offs += f.side_action == SideAction::kBumpOff;
    result.no_action += f.side_action == SideAction::kNone;
  }
  result.ms = ms_since(start);
  return result;
}

}  // namespace demold
