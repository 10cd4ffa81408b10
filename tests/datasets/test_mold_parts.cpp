// The answers a mold designer asks after the classes, on the labelled parts
// of datasets/parts_mold.cpp: each face's draft class and range, each
// side-core feature's side action and pull, the parting line's loops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "brep/prepare.hpp"
#include "demold/analyze.hpp"
#include "labelled_parts.hpp"
#include "mold_parts.hpp"

namespace demold {
namespace {

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(dot(normalized(a), normalized(b)), -1.0, 1.0)) *
         180.0 / M_PI;
}

std::string describe(const SolidReport& r) {
  std::ostringstream o;
  for (const FaceDraft& d : r.draft.faces)
    o << "  face " << d.id << " " << draft_class_name(d.cls) << " " << d.min_deg
      << ".." << d.max_deg << " "
      << element_name(r.access.faces[d.id - 1].element) << "\n";
  for (const PartingLoop& l : r.parting_line.loops) {
    o << "  parting loop: edges";
    for (EdgeId e : l.edges) o << " " << e;
    o << " silhouettes " << l.silhouette_faces.size() << " length " << l.length
      << (l.closed ? " closed" : " open") << (l.planar ? " planar" : "");
    double lo = 1e300, hi = -1e300;  // extent along the loop's plane normal
    for (const Vec3& p : l.points) {
      lo = std::min(lo, dot(p, l.plane_normal));
      hi = std::max(hi, dot(p, l.plane_normal));
    }
    o << " thickness " << hi - lo << "\n";
  }
  for (const Feature& f : r.features.features) {
    if (!f.side_core()) continue;
    o << "  #" << f.id << " " << feature_type_name(f.type) << " faces";
    for (FaceId x : f.faces) o << " " << x;
    o << " " << side_action_name(f.side_action) << " pull (" << f.action_pull.x
      << "," << f.action_pull.y << "," << f.action_pull.z << ") stroke "
      << f.action_stroke << "\n";
  }
  return o.str();
}

class MoldParts : public ::testing::TestWithParam<std::string> {};

TEST_P(MoldParts, DraftSideActionsAndPartingLine) {
  const datasets::MoldPart part = datasets::build_mold_part(GetParam());
  const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  const SolidReport r = analyze_solid(data, part.direction);
  SCOPED_TRACE(GetParam() + "\n" + describe(r));
  if (std::getenv("DEMOLD_TEST_VERBOSE")) std::cout << describe(r);
  for (const datasets::ExpectedDraft& want : part.drafts) {
    const FaceId id = datasets::face_at_probe(part.shape, want.probe, 1e-3);
    ASSERT_GT(id, 0) << "probe off the part";
    const FaceDraft& got = r.draft.faces.at(id - 1);
    EXPECT_EQ(draft_class_name(got.cls), want.cls) << "face " << id;
    EXPECT_NEAR(got.min_deg, want.min_deg, want.tolerance_deg) << "face " << id;
    EXPECT_NEAR(got.max_deg, want.max_deg, want.tolerance_deg) << "face " << id;
  }
  for (const datasets::ExpectedSideAction& want : part.actions) {
    const FaceId id = datasets::face_at_probe(part.shape, want.probe, 1e-3);
    ASSERT_GT(id, 0) << "probe off the part";
    const int fid = r.features.face_feature.at(id - 1);
    ASSERT_GT(fid, 0) << "face " << id << " in no feature";
    const Feature& f = r.features.features.at(fid - 1);
    ASSERT_TRUE(f.side_core()) << "face " << id << " in feature " << fid;
    EXPECT_EQ(side_action_name(f.side_action), want.action) << "#" << fid;
    if (norm(want.direction) > 0.5) {
      EXPECT_LE(angle_deg(f.action_pull, want.direction), want.tolerance_deg)
          << "#" << fid << " pull";
      EXPECT_GT(f.action_stroke, 0);
    }
  }
  const PartingLine& pl = r.parting_line;
  if (part.parting.loops >= 0) {
    EXPECT_EQ(static_cast<int>(pl.loops.size()), part.parting.loops);
    EXPECT_EQ(pl.closed_loops, part.parting.loops) << "every loop closed";
  }
  if (part.parting.planar >= 0) {
    EXPECT_EQ(pl.planar_loops, part.parting.planar);
  }
  if (part.parting.length > 0) {
    double total = 0;
    for (const PartingLoop& l : pl.loops) total += l.length;
    EXPECT_NEAR(total, part.parting.length,
                part.parting.length_tolerance * part.parting.length);
  }
  if (part.parting.planar > 0 && !pl.loops.empty() && pl.loops[0].planar) {
    EXPECT_GT(std::abs(dot(pl.loops[0].plane_normal, part.direction)), 0.999)
        << "a plane across d";
  }
  if (norm(part.auto_axis) > 0.5) {
    const AutoDirection a = choose_direction({data}, SceneParams{},
                                             AccessParams{}, FeatureParams{});
    const double c = std::abs(dot(a.best, part.auto_axis));
    EXPECT_GT(c, std::cos(M_PI / 180)) << "auto chose (" << a.best.x << ", "
                                       << a.best.y << ", " << a.best.z << ")";
    for (size_t k = 1; k < a.ranked.size(); ++k)
      EXPECT_GE(a.ranked[k].cost, a.ranked[k - 1].cost);
  }
  if (part.side_cores >= 0) {
    EXPECT_EQ(r.features.side_cores, part.side_cores);
    EXPECT_EQ(side_core_count(r), part.side_cores);
  }
}

INSTANTIATE_TEST_SUITE_P(Datasets, MoldParts,
                         ::testing::ValuesIn(datasets::mold_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace demold
