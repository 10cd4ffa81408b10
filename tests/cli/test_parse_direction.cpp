#include <gtest/gtest.h>

#include "parse_direction.hpp"
#include "demold/error.hpp"

namespace demold {
namespace {

void expect_dir(const std::string& s, const Vec3& want) {
  const Vec3 d = parse_direction(s);
  EXPECT_NEAR(d.x, want.x, 1e-12) << s;
  EXPECT_NEAR(d.y, want.y, 1e-12) << s;
  EXPECT_NEAR(d.z, want.z, 1e-12) << s;
}

TEST(ParseDirection, Shorthands) {
  expect_dir("+z", {0, 0, 1});
  expect_dir("-y", {0, -1, 0});
  expect_dir("x", {1, 0, 0});
  expect_dir("-X", {-1, 0, 0});
}

TEST(ParseDirection, VectorsAreNormalised) {
  expect_dir("0,0,5", {0, 0, 1});
  expect_dir("1, 1, 0", {M_SQRT1_2, M_SQRT1_2, 0});
  expect_dir("-3,4,0", {-0.6, 0.8, 0});
}

TEST(ParseDirection, RejectsBadInputWithItsOwnCode) {
  for (const char* bad : {"", "0,0,0", "nan,0,1", "inf,0,0", "1,2", "1,2,3,4",
                          "a,b,c", "+w", "1,,2", "1,2,3,", "1e-300,0,0"}) {
    try {
      parse_direction(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInvalidDirection) << bad;
    }
  }
}

}  // namespace
}  // namespace demold
