// One face's classes against its labelled expectation: shared by the tests of
// the fast path (FaceAccess) and of the exact path (ExactFaceResult), which
// report the same fields.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "demold/accessibility.hpp"
#include "labelled_parts.hpp"

namespace demold::testing {

/// Regions of one orientation united: fully accessible only if all are,
/// fully inaccessible only if all are.
inline std::string united_access(const std::vector<RegionAccess>& regions,
                                 const std::string& orientation) {
  std::vector<std::string> seen;
  for (const RegionAccess& r : regions)
    if (orientation_name(r.orientation) == orientation)
      seen.push_back(access_name(r.access));
  if (seen.empty()) return "no " + orientation + " region";
  auto all = [&](const char* a) {
    return std::all_of(seen.begin(), seen.end(),
                       [&](const std::string& s) { return s == a; });
  };
  return all("fully_accessible")     ? "fully_accessible"
         : all("fully_inaccessible") ? "fully_inaccessible"
                                     : "partially_accessible";
}

/// `check_type`: compare inaccessible_type too (where the result defines it).
template <class Result>
void expect_classes(const datasets::ExpectedFace& want, const Result& got,
                    bool check_type = true) {
  EXPECT_EQ(orientation_name(got.orientation), want.orientation);
  EXPECT_EQ(access_name(got.access), want.access)
      << "accessible fraction " << got.accessible_fraction;
  if (!want.element.empty()) {
    EXPECT_EQ(element_name(got.element), want.element);
  }
  if (want.boundary) {
    EXPECT_EQ(boundary_name(got.boundary), *want.boundary);
  }
  if (want.inaccessible_type && check_type) {
    EXPECT_EQ(got.inaccessible_type, *want.inaccessible_type);
  }
  // Per orientation class; perpendicular slivers are not listed.
  for (const auto& [orientation, access] : want.regions)
    EXPECT_EQ(united_access(got.regions, orientation), access)
        << orientation << " region";
}

}  // namespace demold::testing
