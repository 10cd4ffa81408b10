// inaccessible_type (the rays' Eq. 2) on procedural extruded profiles, with
// columns placed by hand.
#include <gtest/gtest.h>

#include "demold/rays.hpp"
#include "inaccessible_type.hpp"
#include "synthetic_part.hpp"

namespace demold {
namespace {

using testing::extruded_part;
using testing::Point2;

// A notch open towards +x, extruded along y by 20:
//
//   z=10  ________
//        |        |      the notch's floor: z=3, x 3..10
//   z=7  |    ____|      its ceiling (the upper arm): z=7, x 3..10
//        |   |
//   z=3  |   |____
//   z=0  |________|
//        x=0 x=3  x=10
std::vector<Point2> notch() {
  return {{0, 0}, {10, 0}, {10, 3}, {3, 3}, {3, 7}, {10, 7}, {10, 10}, {0, 10}};
}

// Columns just above the notch's floor, on a grid over x0..x1 x 1..19.
std::vector<SweepColumn> floor_columns(double x0, double x1) {
  std::vector<SweepColumn> out;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 18; ++j)
      out.push_back({{x0 + (x1 - x0) * i / 10.0, 1.0 + j, 3.01}});
  return out;
}

SweepParams up() {
  SweepParams p;
  p.direction = {0, 0, 1};
  p.step = 1e-4;
  p.overlap = 0.01;
  return p;
}

TEST(InaccessibleType, OneArmOverTheFloorCutsItsSweepOff) {
  const PartData part = extruded_part(notch(), 20);
  const RayScene scene(part.mesh);
  EXPECT_EQ(inaccessible_type(scene, part.mesh, floor_columns(3.2, 9.8), up()),
            1);
}

// A column that runs straight out of the sweep belongs to a sample the face's
// class did not count (here one just past the floor's edge, where an offset
// wire sample lands): it is no path of the floor's free space, and must not
// make the floor type 2. It did, on 223 faces of 54 reference runs that the
// exact path finds type 1.
TEST(InaccessibleType, AColumnThatRunsOutIsNoPathOfTheFace) {
  const PartData part = extruded_part(notch(), 20);
  const RayScene scene(part.mesh);
  std::vector<SweepColumn> columns = floor_columns(3.2, 9.8);
  columns.push_back({{10.05, 10.0, 3.01}});
  EXPECT_EQ(inaccessible_type(scene, part.mesh, columns, up()), 1);
}

// Every column free: nothing cuts the sweep off.
TEST(InaccessibleType, ColumnsThatAllRunOutAreNotCutOff) {
  const PartData part = extruded_part(notch(), 20);
  const RayScene scene(part.mesh);
  std::vector<SweepColumn> columns;
  for (int j = 0; j <= 18; ++j) columns.push_back({{10.5, 1.0 + j, 3.01}});
  EXPECT_EQ(inaccessible_type(scene, part.mesh, columns, up()), 2);
}

}  // namespace
}  // namespace demold
