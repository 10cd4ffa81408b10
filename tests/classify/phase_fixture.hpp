// The C profile of test_classify_accessibility.cpp and the phases of
// classify_accessibility run on it up to a chosen one, for the phase tests.
#pragma once

#include <memory>

#include "classify_phases.hpp"
#include "demold/rays.hpp"
#include "synthetic_part.hpp"

namespace demold::testing {

// A "C" profile open towards +x, extruded along y (length 20):
//
//   z=10  8 ________
//        |   7|          face 1: x=0 left side     face 5: notch back wall
//   z=7  |    |___6___   face 2: bottom            face 6: notch ceiling
//        |   5         | face 3: lower arm's end   face 7: upper arm's end
//   z=3  |    |___4____| face 4: notch floor       face 8: top
//   z=0  |_______2_____|3   faces 9, 10: the caps at y=0, y=20
//        x=0  x=3     x=10
inline std::vector<Point2> c_profile(double upper_arm_end = 10) {
  return {{0, 0},
          {10, 0},
          {10, 3},
          {3, 3},
          {3, 7},
          {upper_arm_end, 7},
          {upper_arm_end, 10},
          {0, 10}};
}

// The part, its scene and a context along `d`; the phases' state is built
// by the tests in order.
struct PhaseFixture {
  PartData part;
  std::unique_ptr<RayScene> scene;
  AccessParams params;
  std::unique_ptr<access_phases::ClassifyContext> ctx;

  explicit PhaseFixture(PartData p, const Vec3& d = {0, 0, 1},
                        AccessParams ps = {})
      : part(std::move(p)), params(ps) {
    scene = std::make_unique<RayScene>(part.mesh);
    ctx = std::make_unique<access_phases::ClassifyContext>(part, *scene, d,
                                                           params);
  }
};

}  // namespace demold::testing
