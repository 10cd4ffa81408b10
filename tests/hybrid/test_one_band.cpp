// One perpendicular band reaches every stage: AccessParams::
// perpendicular_band_deg (--band) is the band of the rays, of the exact path
// (apply_exact) and of the features. A wall 1.5 degrees off perpendicular is
// perpendicular for both paths with a 2 degree band, and positive for both
// with the default 0.5.
#include <gtest/gtest.h>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <cmath>

#include "brep/prepare.hpp"
#include "demold/analyze.hpp"

namespace demold {
namespace {

// A 20 x 10 x 10 block (x, y, z) whose +x wall leans inwards by 1.5
// degrees: its outward normal has n.z = sin(1.5 deg) along +z.
PartData leaning_wall_block() {
  const double lean = 10.0 * std::tan(1.5 * M_PI / 180.0);
  BRepBuilderAPI_MakePolygon outline(gp_Pnt(0, 0, 0), gp_Pnt(20, 0, 0),
                                     gp_Pnt(20 - lean, 0, 10), gp_Pnt(0, 0, 10),
                                     true);
  const TopoDS_Face section = BRepBuilderAPI_MakeFace(outline.Wire());
  const TopoDS_Shape solid =
      BRepPrimAPI_MakePrism(section, gp_Vec(0, 10, 0)).Shape();
  return prepare_solid(solid, 1, LoadParams{}, nullptr);
}

FaceId leaning_wall(const PartData& part) {
  for (const FaceData& f : part.faces)
    for (const FaceSample& s : f.samples)
      if (s.normal.x > 0.9) return f.id;
  return 0;
}

Orientation wall_orientation(const PartData& part, Mode mode, double band) {
  AnalyzeParams p;
  p.mode = mode;
  p.access.perpendicular_band_deg = band;
  p.exact.face_timeout_s = 30;
  p.exact.part_timeout_s = 60;
  const SolidReport r = analyze_solid(part, {0, 0, 1}, p);
  EXPECT_EQ(r.access.params.perpendicular_band_deg, band);
  const FaceAccess& wall = r.access.faces.at(leaning_wall(part) - 1);
  if (mode == Mode::kExact) {
    EXPECT_EQ(wall.source, "exact");
  }
  return wall.orientation;
}

TEST(OneBand, ReachesTheRaysAndTheExactPath) {
  const PartData part = leaning_wall_block();
  ASSERT_GT(leaning_wall(part), 0);
  for (Mode mode : {Mode::kFast, Mode::kExact}) {
    EXPECT_EQ(wall_orientation(part, mode, 2.0), Orientation::kPerpendicular)
        << mode_name(mode);
    EXPECT_EQ(wall_orientation(part, mode, 0.5), Orientation::kPositive)
        << mode_name(mode);
  }
}

}  // namespace
}  // namespace demold
