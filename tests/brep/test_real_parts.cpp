// Real parts from ../shared/datasets/real (skipped when the folder is
// absent): the files that load, the files that must fail and how.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include "demold/brep.hpp"
#include "test_shapes.hpp"

namespace demold {
namespace {

#define REAL_PART_OR_SKIP(var, relative)             \
  const std::string var = test::real_part(relative); \
  if (var.empty()) GTEST_SKIP() << "no datasets/real folder"

/// The kind of error load_part fails with, or none.
std::optional<ErrorKind> load_error(const std::string& path,
                                    const LoadParams& params = {}) {
  try {
    load_part(path, params);
  } catch (const Error& e) {
    return e.kind();
  }
  return std::nullopt;
}

bool warned_about_face(const PartData& part, FaceId id) {
  const std::string prefix = "face " + std::to_string(id) + ":";
  for (const std::string& w : part.warnings)
    if (w.rfind(prefix, 0) == 0) return true;
  return false;
}

/// Every face has triangles and enough samples, or a warning naming it.
void expect_faces_usable(const LoadResult& result, const LoadParams& params) {
  for (const PartData& part : result.solids) {
    for (const FaceData& face : part.faces) {
      int interior = 0;
      for (const FaceSample& s : face.samples) interior += s.interior();
      if (face.triangles.empty() || interior < params.min_samples_per_face) {
        EXPECT_TRUE(warned_about_face(part, face.id))
            << "solid " << part.solid_index << " face " << face.id << " has "
            << face.triangles.size() << " triangles and " << interior
            << " samples, without a warning";
      }
    }
    EXPECT_GT(test::mesh_volume(part.mesh), 0) << "solid " << part.solid_index;
  }
}

void print_timings(const std::string& name, const LoadResult& r) {
  const LoadTimings& t = r.timings;
  std::printf(
      "[timing] %s: read %.0f heal %.0f mesh %.0f sample %.0f "
      "graph %.0f ms\n",
      name.c_str(), t.read, t.heal, t.tessellate, t.sample, t.graph);
}

TEST(RealParts, Screw) {
  REAL_PART_OR_SKIP(path, "occt/screw.step");
  testing::internal::CaptureStdout();
  const LoadResult result = load_part(path);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  print_timings("screw", result);
  EXPECT_EQ(result.format, "step");
  ASSERT_EQ(result.solids.size(), 1u);
  EXPECT_EQ(result.solids[0].faces.size(), 10u);
  // The manifest's box (65.96 x 66.48 x 43.12 mm) is BRepBndLib's loose one,
  // enlarged by B-spline poles: the mesh fits inside it, and the part is
  // tens of millimetres long, not metres or microns.
  const Vec3 size = result.solids[0].bbox.size();
  EXPECT_LE(size.x, 65.96 + 0.01);
  EXPECT_LE(size.y, 66.48 + 0.01);
  EXPECT_LE(size.z, 43.12 + 0.01);
  EXPECT_GT(size.z, 40);
  std::string why;
  EXPECT_TRUE(test::mesh_is_closed(result.solids[0].mesh, &why)) << why;
  expect_faces_usable(result, {});
  // Healing remarks reach both the solid and the file, prefixed there.
  for (const std::string& w : result.solids[0].warnings)
    EXPECT_NE(std::find(result.warnings.begin(), result.warnings.end(),
                        "solid 1: " + w),
              result.warnings.end())
        << w;
}

TEST(RealParts, NoRootsIsAnError) {
  REAL_PART_OR_SKIP(path, "occt/bug29241.stp");
  const std::optional<ErrorKind> code = load_error(path);
  EXPECT_TRUE(code == ErrorKind::kNoSolid || code == ErrorKind::kUnreadableFile)
      << (code ? error_kind_name(*code) : "ok");
}

TEST(RealParts, SurfacesOnlyIges) {
  REAL_PART_OR_SKIP(path, "occt/bearing.iges");
  try {
    const LoadResult result = load_part(path);
    EXPECT_EQ(result.format, "iges");
    EXPECT_FALSE(result.solids.empty());
    expect_faces_usable(result, {});
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kNoSolid) << e.what();
  }
}

TEST(RealParts, InvalidSolidRejectedUnlessAllowed) {
  REAL_PART_OR_SKIP(path, "occt/trj7_b1-ec-214.stp");
  EXPECT_EQ(load_error(path), ErrorKind::kInvalidShape);
  LoadParams params;
  params.allow_invalid = true;
  const LoadResult result = load_part(path, params);
  print_timings("trj7 (allow_invalid)", result);
  ASSERT_EQ(result.solids.size(), 1u);
  bool warned = false;
  for (const std::string& w : result.warnings)
    warned |= w.find("validity") != std::string::npos;
  EXPECT_TRUE(warned);
  expect_faces_usable(result, params);
}

TEST(RealParts, AssemblyOfEighteenSolids) {
  REAL_PART_OR_SKIP(path, "occt/as1-oc-214-mat.stp");
  const LoadResult result = load_part(path);
  print_timings("as1", result);
  EXPECT_EQ(result.solids.size(), 18u);
  EXPECT_TRUE(result.solid_errors.empty());
  for (size_t i = 0; i < result.solids.size(); ++i)
    EXPECT_EQ(result.solids[i].solid_index, static_cast<int32_t>(i + 1));
  expect_faces_usable(result, {});
}

TEST(RealParts, MfcadBlockHasElevenPlanes) {
  REAL_PART_OR_SKIP(path, "mfcad/0-0-0-0-0-23.step");
  const LoadResult result = load_part(path);
  print_timings("mfcad 0-0-0-0-0-23", result);
  ASSERT_EQ(result.solids.size(), 1u);
  const PartData& part = result.solids[0];
  ASSERT_EQ(part.faces.size(), 11u);
  for (const FaceData& face : part.faces)
    EXPECT_EQ(face.surface, SurfaceType::kPlane);
  // Manifest: 27 edges, all shared by two faces.
  EXPECT_EQ(part.graph.edges.size(), 27u);
  std::string why;
  EXPECT_TRUE(test::mesh_is_closed(part.mesh, &why)) << why;
  expect_faces_usable(result, {});
}

}  // namespace
}  // namespace demold
