// The exact path gives every labelled part of datasets/ its expected
// classes, dual faces included.
#include <gtest/gtest.h>

#include <algorithm>

#include "../datasets/expect_classes.hpp"
#include "brep/prepare.hpp"
#include "demold/accessibility.hpp"
#include "demold/exact.hpp"
#include "labelled_parts.hpp"

namespace demold {
namespace {

class ExactLabelled : public ::testing::TestWithParam<std::string> {};

TEST_P(ExactLabelled, ExactPathGivesTheExpectedClasses) {
  const datasets::LabelledPart part = datasets::build_labelled_part(GetParam());
  const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  ExactAnalyzer exact(data, part.direction);
  for (const datasets::ExpectedFace& want : part.faces) {
    const FaceId id = datasets::face_at_probe(part.shape, want.probe, 1e-3);
    ASSERT_GT(id, 0);
    const ExactFaceResult got = exact.face(id);
    SCOPED_TRACE(GetParam() + " face " + std::to_string(id) + " (" + want.name +
                 ")");
    ASSERT_FALSE(got.timed_out);
    ASSERT_FALSE(got.failed) << got.error;
    // The exact path gives perpendicular faces no type (§3.3 defines none).
    testing::expect_classes(want, got,
                            got.orientation != Orientation::kPerpendicular);
  }
}

INSTANTIATE_TEST_SUITE_P(Datasets, ExactLabelled,
                         ::testing::ValuesIn(datasets::labelled_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace demold
