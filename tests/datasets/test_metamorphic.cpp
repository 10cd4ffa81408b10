// Metamorphic tests of the fast path: the classes of a face do not depend on
// where the part lies, how it is turned (with d turned the same way) or its
// unit (a uniform scale), so every face of a few labelled parts keeps the
// class it has in place after a rotation, a scale by 0.1 and by 10, and a
// translation by 1e4 x the part's size.
#include <gtest/gtest.h>

#include <gp_Ax1.hxx>
#include <gp_Trsf.hxx>
#include <string>
#include <tuple>

#include "brep/prepare.hpp"
#include "demold/analyze.hpp"
#include "labelled_parts.hpp"
#include "part_builders.hpp"

namespace demold {
namespace {

enum class Motion { kRotate, kScaleDown, kScaleUp, kTranslate };

const char* motion_name(Motion m) {
  switch (m) {
    case Motion::kRotate:
      return "rotate";
    case Motion::kScaleDown:
      return "scale_0p1";
    case Motion::kScaleUp:
      return "scale_10";
    case Motion::kTranslate:
      return "translate_1e4";
  }
  return "";
}

gp_Trsf motion_trsf(Motion m, double size) {
  gp_Trsf t;
  switch (m) {
    case Motion::kRotate:
      t.SetRotation(gp_Ax1(gp_Pnt(3, -7, 11), gp_Dir(0.3, -1, 0.7)),
                    37.0 * M_PI / 180.0);
      break;
    case Motion::kScaleDown:
      t.SetScale(gp_Pnt(0, 0, 0), 0.1);
      break;
    case Motion::kScaleUp:
      t.SetScale(gp_Pnt(0, 0, 0), 10);
      break;
    case Motion::kTranslate:
      t.SetTranslation(gp_Vec(1e4 * size, -0.6e4 * size, 0.3e4 * size));
      break;
  }
  return t;
}

datasets::LabelledPart part_named(const std::string& name) {
  for (const std::string& n : datasets::labelled_part_names())
    if (n == name) return datasets::build_labelled_part(name);
  return datasets::build_local_depth_part(name);
}

SolidReport fast(const datasets::LabelledPart& part) {
  const PartData data = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  AnalyzeParams p;
  p.recognize_features = false;
  return analyze_solid(data, part.direction, p);
}

using Case = std::tuple<std::string, Motion>;

class Metamorphic : public ::testing::TestWithParam<Case> {};

TEST_P(Metamorphic, EveryFaceKeepsItsClass) {
  const auto& [name, motion] = GetParam();
  const datasets::LabelledPart part = part_named(name);
  const datasets::LabelledPart moved = datasets::detail::transformed(
      part, motion_trsf(motion, datasets::shape_size(part.shape)),
      part.name + "_moved", "moved");
  const SolidReport before = fast(part);
  const SolidReport after = fast(moved);
  ASSERT_EQ(before.access.faces.size(), after.access.faces.size());
  const double size = datasets::shape_size(moved.shape);
  for (size_t k = 0; k < part.faces.size(); ++k) {
    const FaceId a =
        datasets::face_at_probe(part.shape, part.faces[k].probe,
                                1e-6 * datasets::shape_size(part.shape) + 1e-9);
    const FaceId b = datasets::face_at_probe(moved.shape, moved.faces[k].probe,
                                             1e-6 * size + 1e-9);
    ASSERT_GT(a, 0);
    ASSERT_GT(b, 0);
    const FaceAccess& x = before.access.faces[static_cast<size_t>(a - 1)];
    const FaceAccess& y = after.access.faces[static_cast<size_t>(b - 1)];
    SCOPED_TRACE(name + " " + motion_name(motion) + " " + part.faces[k].name);
    EXPECT_EQ(orientation_name(y.orientation), orientation_name(x.orientation));
    EXPECT_EQ(access_name(y.access), access_name(x.access))
        << "fraction " << x.accessible_fraction << " -> "
        << y.accessible_fraction;
    EXPECT_EQ(element_name(y.element), element_name(x.element));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Parts, Metamorphic,
    ::testing::Combine(
        ::testing::Values(std::string("box_top_pocket"), std::string("t_slot"),
                          std::string("box_horizontal_cylinder"),
                          std::string("overhang_step_partial"),
                          std::string("shallow_pocket_0p05_plate30")),
        ::testing::Values(Motion::kRotate, Motion::kScaleDown, Motion::kScaleUp,
                          Motion::kTranslate)),
    [](const ::testing::TestParamInfo<Case>& info) {
      return std::get<0>(info.param) + "_" +
             motion_name(std::get<1>(info.param));
    });

}  // namespace
}  // namespace demold
