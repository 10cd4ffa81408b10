// Invariants every feature result must satisfy, for the feature tests on
// labelled and real parts: every face in exactly one feature (the id ranges
// and links are consistent), and every verified release direction re-checks
// with all of its faces' interior samples (not only the strided ones the
// recognizer probed, and without its early stop), cast from the one
// ray-origin rule the classification and the recognizer share
// (include/demold/ray_origin.hpp). Whether those releases are free by exact
// lines is the reference's to say (scripts/bench-reference.sh).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "demold/features.hpp"
#include "demold/ray_origin.hpp"
#include "demold/rays.hpp"

namespace demold::testing {

/// Face ids of `faces` blocked along r (some interior sample faces away from
/// r or its ray hits the part outside `ignore`). Split faces are checked on
/// their samples blocked along ±d only, as the recognizer does.
inline std::set<FaceId> blocked_faces(const PartData& part,
                                      const RayScene& scene,
                                      const ProbeOrigins& origins,
                                      const std::vector<FaceId>& faces,
                                      const Vec3& r, const Vec3& d,
                                      const std::set<FaceId>& split,
                                      const std::set<FaceId>& ignore) {
  const double sin_band = std::sin(1.0 * M_PI / 180.0);
  auto hit_along = [&](FaceId f, const FaceSample& s, const Vec3& u,
                       bool perpendicular) {
    std::vector<RayHit> hits;
    origins.trace(scene, {Ray{origins.origin(f - 1, s, u, perpendicular), u}},
                  hits);
    return hits[0];
  };
  std::set<FaceId> out;
  for (FaceId f : faces) {
    for (const FaceSample& s : part.face(f).samples) {
      if (!s.interior()) continue;
      if (split.count(f)) {
        const double c = dot(s.normal, d);
        if (std::abs(c) < 1e-3) continue;
        const RayHit h = hit_along(f, s, c > 0 ? d : -d, false);
        if (!h.hit()) continue;  // the accessible part of a split face
      }
      const double c = dot(s.normal, r);
      if (c < -sin_band) {
        out.insert(f);
        break;
      }
      const RayHit h = hit_along(f, s, r, c <= sin_band);
      if (h.hit() && !ignore.count(h.face)) {
        out.insert(f);
        break;
      }
    }
  }
  return out;
}

/// Checks the invariants; returns the number of verified directions that
/// re-checked, and counts failures into `failed` (when not null) instead of
/// failing the test for them (real parts: reported, bounded by the caller).
inline int check_feature_invariants(const PartData& part,
                                    const AccessResult& access,
                                    const RayScene& scene,
                                    const FeatureResult& fr,
                                    int* failed = nullptr) {
  const ProbeOrigins origins(part, access.params);
  const size_t n = part.faces.size();
  EXPECT_EQ(fr.face_feature.size(), n);
  std::vector<int> count(n, 0);
  for (size_t i = 0; i < fr.features.size(); ++i) {
    const Feature& f = fr.features[i];
    EXPECT_EQ(f.id, static_cast<int>(i + 1));
    for (FaceId x : f.faces) {
      EXPECT_GE(x, 1);
      EXPECT_LE(x, static_cast<FaceId>(n));
      if (x >= 1 && x <= static_cast<FaceId>(n)) ++count[x - 1];
    }
    if (f.parent) {
      EXPECT_TRUE(f.parent >= 1 &&
                  f.parent <= static_cast<int>(fr.features.size()));
    }
    if (f.has_release) {
      EXPECT_NEAR(norm(f.release_direction), 1.0, 1e-9);
    }
    EXPECT_FALSE(f.has_release && f.no_straight_release);
    // Side actions (docs/design/side-actions.md): only side cores have one;
    // a slider rests on a verified release (or an unbounded Type-II's
    // covering loops), a bump-off's stroke is within the default 0.05 mm.
    if (!f.side_core()) {
      EXPECT_EQ(f.side_action, SideAction::kNone) << "feature " << f.id;
    }
    if (f.side_action == SideAction::kSlider) {
      EXPECT_TRUE(f.verified || f.type == FeatureType::kUnboundedTypeII)
          << "feature " << f.id;
    }
    if (f.side_action == SideAction::kBumpOff) {
      EXPECT_LE(f.action_stroke, FeatureParams{}.bump_off_mm + 1e-12);
    }
    if (f.side_action != SideAction::kNone) {
      EXPECT_NEAR(norm(f.action_pull), 1.0, 1e-9) << "feature " << f.id;
    }
  }
  int actions[4] = {0, 0, 0, 0};
  for (const Feature& f : fr.features)
    if (f.side_core()) ++actions[static_cast<int>(f.side_action)];
  EXPECT_EQ(actions[0] + actions[1] + actions[2] + actions[3], fr.side_cores);
  EXPECT_EQ(actions[static_cast<int>(SideAction::kSlider)], fr.sliders);
  EXPECT_EQ(actions[static_cast<int>(SideAction::kLifter)], fr.lifters);
  EXPECT_EQ(actions[static_cast<int>(SideAction::kBumpOff)], fr.bump_offs);
  EXPECT_EQ(actions[static_cast<int>(SideAction::kNone)], fr.no_action);
  for (size_t i = 0; i < n; ++i) {
    // Type-I features list core/cavity faces that also lie in their group
    // only once: each face is in exactly one feature.
    EXPECT_EQ(count[i], 1) << "face " << i + 1;
    EXPECT_GE(fr.face_feature[i], 1) << "face " << i + 1;
    if (fr.face_feature[i] < 1) continue;
    const Feature& own = fr.features[fr.face_feature[i] - 1];
    EXPECT_TRUE(std::count(own.faces.begin(), own.faces.end(),
                           static_cast<FaceId>(i + 1)) == 1)
        << "face " << i + 1;
    if (access.faces[i].element == Element::kSideCore) {
      EXPECT_NE(own.type, FeatureType::kCore);
    }
  }
  const std::set<FaceId> split(fr.split_faces.begin(), fr.split_faces.end());
  int rechecked = 0;
  for (const Feature& f : fr.features) {
    if (!f.verified) continue;
    std::set<FaceId> ignore;
    if (f.parent) {
      // A child's core rides in its parent's: parent faces do not block.
      for (FaceId x : fr.features[f.parent - 1].faces) ignore.insert(x);
      for (int c : fr.features[f.parent - 1].children)
        if (c != f.id)
          for (FaceId x : fr.features[c - 1].faces) ignore.insert(x);
    }
    const std::set<FaceId> bad =
        blocked_faces(part, scene, origins, f.faces, f.release_direction,
                      access.direction, split, ignore);
    if (bad.empty()) {
      ++rechecked;
    } else if (failed) {
      ++*failed;
    } else {
      ADD_FAILURE() << "feature " << f.id << " (" << feature_type_name(f.type)
                    << ") release does not re-check: " << bad.size()
                    << " face(s) blocked, first " << *bad.begin();
    }
  }
  return rechecked;
}

}  // namespace demold::testing
