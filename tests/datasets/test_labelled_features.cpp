// Feature recognition on the feature parts of datasets/ (parts_features.cpp):
// every expected feature is found with its faces and its release direction
// (within its tolerance, verified), and the invariants hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "../features/feature_invariants.hpp"
#include "brep/prepare.hpp"
#include "demold/analyze.hpp"
#include "feature_parts.hpp"
#include "labelled_parts.hpp"

namespace demold {
namespace {

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(dot(normalized(a), normalized(b)), -1.0, 1.0)) *
         180.0 / M_PI;
}

std::string describe(const FeatureResult& fr) {
  std::ostringstream o;
  for (const Feature& f : fr.features) {
    o << "  #" << f.id << " " << feature_type_name(f.type) << " faces";
    for (FaceId x : f.faces) o << " " << x;
    o << " loops " << f.loops.size();
    if (f.has_release)
      o << " r (" << f.release_direction.x << "," << f.release_direction.y
        << "," << f.release_direction.z << ")" << (f.verified ? " ok" : "");
    if (f.no_straight_release) o << " no_straight_release";
    if (f.parent) o << " parent " << f.parent;
    if (!f.child_kind.empty()) o << " " << f.child_kind;
    for (FaceId x : f.split_faces) o << " split " << x;
    o << " stroke " << f.stroke << " area " << f.projected_area << "\n";
  }
  return o.str();
}

class LabelledFeatures : public ::testing::TestWithParam<std::string> {};

TEST_P(LabelledFeatures, RecognizesThePapersFeatures) {
  const datasets::FeaturePart part = datasets::build_feature_part(GetParam());
  const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  const SolidReport r = analyze_solid(data, part.direction);
  const FeatureResult& fr = r.features;
  SCOPED_TRACE(GetParam() + "\n" + describe(fr));
  if (std::getenv("DEMOLD_TEST_VERBOSE"))
    std::cout << GetParam() << " (" << fr.ms << " ms)\n" << describe(fr);
  RayScene scene(r.part.mesh);
  testing::check_feature_invariants(r.part, r.access, scene, fr);
  for (const datasets::ExpectedFeature& want : part.features) {
    std::vector<FaceId> probes;
    for (const Vec3& p : want.probes) {
      probes.push_back(datasets::face_at_probe(part.shape, p, 1e-3));
      ASSERT_GT(probes.back(), 0) << "probe off the part";
    }
    const Feature* found = nullptr;
    for (const Feature& f : fr.features) {
      if (feature_type_name(f.type) != want.type) continue;
      bool all = true;
      for (FaceId x : probes)
        all &= std::count(f.faces.begin(), f.faces.end(), x) > 0;
      if (all && !(found && want.has_release && f.has_release &&
                   angle_deg(found->release_direction, want.release) <
                       angle_deg(f.release_direction, want.release)))
        found = found && !want.has_release ? found : &f;
    }
    if (want.absent) {
      EXPECT_EQ(found, nullptr)
          << "a rejected face group is reported as " << want.type
          << " (feature " << (found ? found->id : 0) << ")";
      continue;
    }
    ASSERT_NE(found, nullptr) << "no " << want.type << " feature";
    for (const Vec3& p : want.split_probes) {
      const FaceId x = datasets::face_at_probe(part.shape, p, 1e-3);
      ASSERT_GT(x, 0) << "split probe off the part";
      EXPECT_EQ(std::count(found->faces.begin(), found->faces.end(), x), 1)
          << "split face " << x << " not in the feature";
      EXPECT_EQ(
          std::count(found->split_faces.begin(), found->split_faces.end(), x),
          1)
          << "face " << x << " not split";
    }
    if (!want.parent_type.empty()) {
      ASSERT_GE(found->parent, 1) << "no parent";
      EXPECT_EQ(feature_type_name(fr.features[found->parent - 1].type),
                want.parent_type);
      const std::vector<int>& kids = fr.features[found->parent - 1].children;
      EXPECT_EQ(std::count(kids.begin(), kids.end(), found->id), 1)
          << "not among its parent's children";
    }
    if (want.has_release) {
      EXPECT_TRUE(found->has_release);
      EXPECT_TRUE(found->verified);
      double a = angle_deg(found->release_direction, want.release);
      if (want.either_sign) a = std::min(a, 180.0 - a);
      EXPECT_LE(a, want.tolerance_deg) << "release direction";
      EXPECT_GT(found->stroke, 0);
      EXPECT_GT(found->projected_area, 0);
    } else if (want.tolerance_deg >= 0) {
      EXPECT_TRUE(found->no_straight_release);
    }
    for (const Vec3& ld : want.loop_directions) {
      double best = 180;
      for (const Vec3& g : found->loop_directions)
        best = std::min(best, angle_deg(g, ld));
      EXPECT_LE(best, want.tolerance_deg < 0 ? 5.0 : want.tolerance_deg)
          << "loop direction (" << ld.x << "," << ld.y << "," << ld.z << ")";
    }
  }
  if (part.side_cores >= 0) {
    EXPECT_EQ(fr.side_cores, part.side_cores);
  }
  for (const auto& [type, count] : part.type_counts) {
    int n = 0;
    for (const Feature& f : fr.features) n += feature_type_name(f.type) == type;
    EXPECT_EQ(n, count) << type << " features";
  }
}

// The T-slot of labelled part t_slot (an 80 x 40 block, slot x 20..60, z
// 15..30, neck x 30..50, through along y) is bounded by one saddle loop:
// down one end of the slot, along an edge parallel to the release, back up
// the other end. Its projection folds onto itself; the side core's
// cross-section is the slot's below the neck, 40 x 15.
TEST(LabelledFeaturesTSlot, SaddleLoopGivesTheSlotCrossSection) {
  const datasets::LabelledPart part = datasets::build_labelled_part("t_slot");
  const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  const SolidReport r = analyze_solid(data, part.direction);
  const FaceId floor = datasets::face_at_probe(part.shape, {40, 20, 15}, 1e-3);
  ASSERT_GT(floor, 0);
  const Feature* found = nullptr;
  for (const Feature& f : r.features.features)
    if (std::count(f.faces.begin(), f.faces.end(), floor)) found = &f;
  ASSERT_NE(found, nullptr);
  SCOPED_TRACE(describe(r.features));
  ASSERT_TRUE(found->has_release);
  const double a = angle_deg(found->release_direction, {0, 1, 0});
  EXPECT_LE(std::min(a, 180 - a), 5) << "release along the slot";
  EXPECT_NEAR(found->projected_area, 600, 600 * 0.02);
}

INSTANTIATE_TEST_SUITE_P(Datasets, LabelledFeatures,
                         ::testing::ValuesIn(datasets::feature_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace demold
