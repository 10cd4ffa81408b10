// The fast path gives every labelled part of datasets/ its expected classes:
// the paper's Fig. 2 and Fig. 4 surfaces, side holes, pockets, bosses, a
// dual cylinder, an oblique direction...
#include <gtest/gtest.h>

#include <algorithm>

#include "brep/prepare.hpp"
#include "demold/analyze.hpp"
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
    EXPECT_EQ(orientation_name(got.orientation), want.orientation);
    EXPECT_EQ(access_name(got.access), want.access)
        << "accessible fraction " << got.accessible_fraction;
    if (!want.element.empty()) {
      EXPECT_EQ(element_name(got.element), want.element);
    }
    if (want.boundary) {
      EXPECT_EQ(boundary_name(got.boundary), *want.boundary);
    }
    if (want.inaccessible_type) {
      EXPECT_EQ(got.inaccessible_type, *want.inaccessible_type);
    }
    if (!want.regions.empty()) {
      // Compare per orientation class; ignore perpendicular slivers.
      for (const auto& [orientation, access] : want.regions) {
        std::vector<std::string> seen;
        for (const RegionAccess& reg : got.regions)
          if (orientation_name(reg.orientation) == orientation)
            seen.push_back(access_name(reg.access));
        ASSERT_FALSE(seen.empty()) << "no " << orientation << " region";
        // Regions of one orientation united: fully accessible only if all
        // are, fully inaccessible only if all are.
        const bool all_full =
            std::all_of(seen.begin(), seen.end(),
                        [](auto& a) { return a == "fully_accessible"; });
        const bool all_none =
            std::all_of(seen.begin(), seen.end(),
                        [](auto& a) { return a == "fully_inaccessible"; });
        const std::string united = all_full   ? "fully_accessible"
                                   : all_none ? "fully_inaccessible"
                                              : "partially_accessible";
        EXPECT_EQ(united, access) << orientation << " region";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Datasets, LabelledClasses,
                         ::testing::ValuesIn(datasets::labelled_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace demold
