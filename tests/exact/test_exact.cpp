// The exact path gives every labelled part of datasets/ its expected
// classes, dual faces included.
#include <gtest/gtest.h>

#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <algorithm>

#include "brep/prepare.hpp"
#include "demold/accessibility.hpp"
#include "demold/exact.hpp"
#include "labelled_parts.hpp"

namespace demold {
namespace {

FaceId face_at(const TopoDS_Shape& solid, const Vec3& probe) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  const TopoDS_Vertex v =
      BRepBuilderAPI_MakeVertex(gp_Pnt(probe.x, probe.y, probe.z));
  FaceId best = 0;
  double best_d = 1e300;
  for (int i = 1; i <= faces.Extent(); ++i) {
    BRepExtrema_DistShapeShape dist(v, faces(i));
    if (dist.IsDone() && dist.Value() < best_d) {
      best_d = dist.Value();
      best = i;
    }
  }
  return best;
}

class ExactLabelled : public ::testing::TestWithParam<std::string> {};

TEST_P(ExactLabelled, ExactPathGivesTheExpectedClasses) {
  const datasets::LabelledPart part = datasets::build_labelled_part(GetParam());
  const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  ExactAnalyzer exact(data, part.direction);
  for (const datasets::ExpectedFace& want : part.faces) {
    const FaceId id = face_at(part.shape, want.probe);
    ASSERT_GT(id, 0);
    const ExactFaceResult got = exact.face(id);
    SCOPED_TRACE(GetParam() + " face " + std::to_string(id) + " (" + want.name +
                 ")");
    ASSERT_FALSE(got.timed_out);
    ASSERT_FALSE(got.failed) << got.error;
    EXPECT_EQ(orientation_name(got.orientation), want.orientation);
    EXPECT_EQ(access_name(got.access), want.access)
        << "accessible fraction " << got.accessible_fraction;
    if (!want.element.empty()) {
      EXPECT_EQ(element_name(got.element), want.element);
    }
    if (want.boundary) {
      EXPECT_EQ(boundary_name(got.boundary), *want.boundary);
    }
    if (want.inaccessible_type &&
        got.orientation != Orientation::kPerpendicular) {
      EXPECT_EQ(got.inaccessible_type, *want.inaccessible_type);
    }
    for (const auto& [orientation, access] : want.regions) {
      std::vector<std::string> seen;
      for (const RegionAccess& reg : got.regions)
        if (orientation_name(reg.orientation) == orientation)
          seen.push_back(access_name(reg.access));
      ASSERT_FALSE(seen.empty()) << "no " << orientation << " region";
      const bool all_full = std::all_of(seen.begin(), seen.end(), [](auto& a) {
        return a == "fully_accessible";
      });
      const bool all_none = std::all_of(seen.begin(), seen.end(), [](auto& a) {
        return a == "fully_inaccessible";
      });
      EXPECT_EQ(all_full   ? "fully_accessible"
                : all_none ? "fully_inaccessible"
                           : "partially_accessible",
                access)
          << orientation << " region";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Datasets, ExactLabelled,
                         ::testing::ValuesIn(datasets::labelled_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace demold
