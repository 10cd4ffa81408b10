// The fast path gives every labelled part of datasets/ its expected classes:
// the paper's Fig. 2 and Fig. 4 surfaces, side holes, pockets, bosses, a
// dual cylinder, an oblique direction...
#include <gtest/gtest.h>

#include <algorithm>

#include "brep/prepare.hpp"
#include "demold/analyze.hpp"
#include "expect_classes.hpp"
#include "labelled_parts.hpp"

namespace demold {
namespace {

class LabelledClasses : public ::testing::TestWithParam<std::string> {};

TEST_P(LabelledClasses, FastPathGivesTheExpectedClasses) {
  const datasets::LabelledPart part = datasets::build_labelled_part(GetParam());
  const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  const SolidReport r = analyze_solid(data, part.direction);
  ASSERT_EQ(r.access.faces.size(), part.faces.size());
  for (const datasets::ExpectedFace& want : part.faces) {
    const FaceId id = datasets::face_at_probe(part.shape, want.probe, 1e-3);
    ASSERT_GT(id, 0);
    const FaceAccess& got = r.access.faces.at(static_cast<size_t>(id - 1));
    SCOPED_TRACE(GetParam() + " face " + std::to_string(id) + " (" + want.name +
                 ")");
    testing::expect_classes(want, got);
  }
}

INSTANTIATE_TEST_SUITE_P(Datasets, LabelledClasses,
                         ::testing::ValuesIn(datasets::labelled_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace demold
