// Hybrid never worse than the rays (src/hybrid/sweep_overrule.cpp): a change of
// class by the sweeps against the rays stands only if exact lines from the
// face's samples do not all side with the rays.
#include <gtest/gtest.h>

#include "brep/prepare.hpp"
#include "demold/analyze.hpp"
#include "demold/exact.hpp"
#include "demold/hybrid.hpp"
#include "labelled_parts.hpp"

namespace demold {
namespace {

const double kBand = AccessParams{}.perpendicular_band_deg;

struct Fixture {
  datasets::LabelledPart part;
  PartData data;
  SolidReport fast;
  explicit Fixture(const std::string& name)
      : part(datasets::build_local_depth_part(name)),
        data(prepare_solid(part.shape, 1, LoadParams{}, nullptr)) {
    AnalyzeParams p;
    p.recognize_features = false;
    fast = analyze_solid(data, part.direction, p);
  }
  FaceAccess face(const std::string& name) const {
    for (const datasets::ExpectedFace& f : part.faces)
      if (f.name == name)
        return fast.access.faces.at(static_cast<size_t>(
            datasets::face_at_probe(part.shape, f.probe, 1e-4) - 1));
    ADD_FAILURE() << "no face " << name;
    return {};
  }
};

ExactFaceResult sweeps_say(Access a, double fraction) {
  ExactFaceResult r;
  r.access = a;
  r.accessible_fraction = fraction;
  return r;
}

TEST(SweepChange, OpensClosesOrNeither) {
  FaceAccess closed;
  closed.access = Access::kFullyInaccessible;
  FaceAccess open;
  open.access = Access::kFullyAccessible;
  EXPECT_EQ(sweep_change(closed, sweeps_say(Access::kFullyAccessible, 1)),
            SweepChange::kOpens);
  EXPECT_EQ(
      sweep_change(closed, sweeps_say(Access::kPartiallyAccessible, 0.03)),
      SweepChange::kNone);
  EXPECT_EQ(sweep_change(closed, sweeps_say(Access::kPartiallyAccessible, 0.3)),
            SweepChange::kNone);
  EXPECT_EQ(sweep_change(open, sweeps_say(Access::kFullyInaccessible, 0)),
            SweepChange::kCloses);
  EXPECT_EQ(sweep_change(open, sweeps_say(Access::kPartiallyAccessible, 0.97)),
            SweepChange::kNone);
  EXPECT_EQ(sweep_change(open, sweeps_say(Access::kFullyAccessible, 1)),
            SweepChange::kNone);
}

// The floor of a 0.05 mm pocket on a 300 mm plate, which the rays find
// fully inaccessible: sweeps that would open it (as the offset body of 5e-4
// of the diagonal did) are overruled, every line from its samples being
// blocked. The plate's top, free both ways: sweeps that would close it are
// overruled; sweeps that would open it, were the rays to call it closed,
// stand (its lines are free).
TEST(SweepsOverruled, ByLinesFromTheFacesSamples) {
  const Fixture fx("shallow_pocket_0p05_plate300");
  ExactLines lines(fx.data);
  const Vec3 d = fx.part.direction;
  const FaceAccess floor = fx.face("pocket_floor");
  ASSERT_EQ(floor.access, Access::kFullyInaccessible);
  int cast = 0;
  EXPECT_TRUE(sweeps_overruled(fx.data, lines, floor, SweepChange::kOpens, d,
                               24, &cast, kBand));
  EXPECT_GE(cast, kOverruleLines);
  FaceAccess top = fx.face("plate_top");
  ASSERT_EQ(top.access, Access::kFullyAccessible);
  EXPECT_TRUE(sweeps_overruled(fx.data, lines, top, SweepChange::kCloses, d, 24,
                               &cast, kBand));
  top.access = Access::kFullyInaccessible;
  EXPECT_FALSE(
      sweeps_overruled(fx.data, lines, top, SweepChange::kOpens, d, 24, &cast, kBand));
  EXPECT_FALSE(sweeps_overruled(fx.data, lines, floor, SweepChange::kNone, d,
                                24, &cast, kBand));
}

// Directed faces: the end wall at +x faces -d and is closed by the other
// end; sweeps that would open it are overruled.
TEST(SweepsOverruled, DirectedFace) {
  const Fixture fx("shallow_pocket_0p3_plate30");
  ExactLines lines(fx.data);
  const FaceAccess end = fx.face("pocket_end_xhi");
  ASSERT_EQ(end.access, Access::kFullyInaccessible);
  EXPECT_TRUE(sweeps_overruled(fx.data, lines, end, SweepChange::kOpens,
                               fx.part.direction, 24, nullptr, kBand));
  FaceAccess wall = fx.face("plate_xw");  // faces +d, free
  EXPECT_TRUE(sweeps_overruled(fx.data, lines, wall, SweepChange::kCloses,
                               fx.part.direction, 24, nullptr, kBand));
  wall.access = Access::kFullyInaccessible;
  EXPECT_FALSE(sweeps_overruled(fx.data, lines, wall, SweepChange::kOpens,
                                fx.part.direction, 24, nullptr, kBand));
}

}  // namespace
}  // namespace demold
