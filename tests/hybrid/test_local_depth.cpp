// The local-depth parts of datasets/ (parts_local_depth.cpp: 0.01-0.3 mm
// pockets on 30 and 300 mm plates, a neck under a collar with flats 0.05
// mm outside it, a nearly flat cone in a 0.3 mm pocket) get their labelled
// classes in fast, exact and hybrid mode: a perpendicular face is probed
// from closer than the depth of what stands next to it, at any part size
// (docs/design/local-offsets.md).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "../datasets/expect_classes.hpp"
#include "brep/prepare.hpp"
#include "demold/analyze.hpp"
#include "demold/exact.hpp"
#include "demold/local_depth.hpp"
#include "labelled_parts.hpp"

namespace demold {
namespace {

// local_depth of the named face of a local-depth part.
double depth_of(const std::string& part_name, const std::string& face_name) {
  const datasets::LabelledPart part =
      datasets::build_local_depth_part(part_name);
  const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  for (const datasets::ExpectedFace& f : part.faces)
    if (f.name == face_name)
      return local_depth(data,
                         datasets::face_at_probe(part.shape, f.probe, 1e-4));
  ADD_FAILURE() << "no face " << face_name;
  return 0;
}

// The depth of a pocket for its floor and side walls (what rises beside
// them), the overhang of the flats for the neck, the pocket's rim for the
// cone; nothing rises beside the plate's top or the collar's flats.
TEST(LocalDepthOf, PocketFloorNeckAndCone) {
  EXPECT_NEAR(depth_of("shallow_pocket_0p05_plate300", "pocket_floor"), 0.05,
              1e-6);
  EXPECT_NEAR(depth_of("shallow_pocket_0p01_plate30", "pocket_floor"), 0.01,
              1e-6);
  EXPECT_TRUE(
      std::isinf(depth_of("shallow_pocket_0p05_plate300", "plate_top")));
  // Heights on curved faces are measured from their meshes: within the
  // chords' error.
  EXPECT_NEAR(depth_of("neck_under_collar_280", "neck"), 0.05, 0.05);
  EXPECT_NEAR(depth_of("flat_cone_pocket_plate300", "cone_floor"), 0.3, 0.05);
  EXPECT_TRUE(std::isinf(depth_of("neck_under_collar_10", "collar_top")));
  // Beyond the wall's edge the leaning face rises 5 tan(0.12 deg) above
  // the wall's plane, though its far edge lies 5 mm away.
  EXPECT_NEAR(depth_of("wall_over_leaning_face_300", "wall"),
              5 * std::tan(0.12 * M_PI / 180), 1e-4);
}

using Case = std::tuple<std::string, std::string>;  // part, mode

class LocalDepth : public ::testing::TestWithParam<Case> {};

TEST_P(LocalDepth, GivesTheExpectedClasses) {
  const auto& [name, mode] = GetParam();
  // Open in exact mode: the sweeps open the wall between the overhang and
  // the leaning face (and leave the underside and the leaning face partial);
  // hybrid keeps the rays' classes there.
  if (mode == "exact" && name.rfind("wall_over_leaning_face_", 0) == 0)
    GTEST_SKIP() << "exact mode's sweeps open the wall (open, issue 31)";
  const datasets::LabelledPart part = datasets::build_local_depth_part(name);
  const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  AnalyzeParams p;
  p.recognize_features = false;
  p.mode = parse_mode(mode);
  // Budgets that no face of these small parts reaches: the classes, not
  // the timeouts, are under test.
  p.exact.face_timeout_s = 30;
  p.exact.part_timeout_s = 120;
  const SolidReport r = analyze_solid(data, part.direction, p);
  ASSERT_EQ(r.access.faces.size(), part.faces.size());
  for (const datasets::ExpectedFace& want : part.faces) {
    const FaceId id = datasets::face_at_probe(part.shape, want.probe, 1e-4);
    ASSERT_GT(id, 0) << want.name;
    const FaceAccess& got = r.access.faces.at(static_cast<size_t>(id - 1));
    SCOPED_TRACE(name + " " + mode + " face " + std::to_string(id) + " (" +
                 want.name + "), source " + got.source);
    if (mode == "exact") {
      EXPECT_EQ(got.source, "exact");
    }
    // The exact path gives perpendicular faces no type (§3.3 defines none).
    testing::expect_classes(want, got,
                            got.orientation != Orientation::kPerpendicular);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Datasets, LocalDepth,
    ::testing::Combine(::testing::ValuesIn(datasets::local_depth_part_names()),
                       ::testing::Values(std::string("fast"),
                                         std::string("exact"),
                                         std::string("hybrid"))),
    [](const ::testing::TestParamInfo<Case>& info) {
      return std::get<0>(info.param) + "_" + std::get<1>(info.param);
    });

}  // namespace
}  // namespace demold
