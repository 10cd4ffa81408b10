// Every valid part of ../shared/datasets/real analyzes along ±x, ±y, ±z with
// every face classified, and the invariants of the classes hold. Skips when
// ../shared is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>

#include "demold/analyze.hpp"
#include "real_parts.hpp"

namespace demold {
namespace {

namespace fs = std::filesystem;

Element swapped(Element e) {
  return e == Element::kCavity ? Element::kCore
         : e == Element::kCore ? Element::kCavity
                               : e;
}

Orientation flipped(Orientation o) {
  return o == Orientation::kPositive   ? Orientation::kNegative
         : o == Orientation::kNegative ? Orientation::kPositive
                                       : o;
}

TEST(RealParts, EveryValidPartClassifiesAlongSixDirections) {
  const fs::path dir = fs::path(DEMOLD_SHARED_DIR) / "datasets" / "real";
  if (!fs::exists(dir / "MANIFEST.tsv")) GTEST_SKIP() << "no " << dir;
  const std::vector<testing::RealPart> parts = testing::valid_real_parts(dir);
  ASSERT_GE(parts.size(), 10u);
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  // The fast path's classification: test_features_real_parts covers
  // recognition, tests/exact the exact path.
  AnalyzeParams params;
  params.mode = Mode::kFast;
  params.recognize_features = false;
  for (const testing::RealPart& rp : parts) {
    SCOPED_TRACE(rp.file);
    LoadResult loaded;
    ASSERT_NO_THROW(loaded = load_part((dir / rp.file).string()));
    EXPECT_EQ(loaded.solids.size() + loaded.solid_errors.size(),
              static_cast<size_t>(rp.solids));
    ASSERT_FALSE(loaded.solids.empty());
    for (const PartData& part : loaded.solids) {
      for (const Vec3& axis : axes) {
        const SolidReport plus = analyze_solid(part, axis, params);
        const SolidReport minus = analyze_solid(part, -axis, params);
        ASSERT_EQ(plus.access.faces.size(), part.faces.size());
        for (size_t i = 0; i < part.faces.size(); ++i) {
          const FaceAccess& a = plus.access.faces[i];
          const FaceAccess& b = minus.access.faces[i];
          EXPECT_EQ(a.id, static_cast<FaceId>(i + 1));
          // Classified, unless the face has no triangles (then flagged).
          if (part.faces[i].triangles.empty()) {
            EXPECT_TRUE(a.ambiguous);
            EXPECT_EQ(a.orientation, Orientation::kUnknown);
            EXPECT_EQ(a.element, Element::kUnknown);
          } else {
            EXPECT_NE(a.access, Access::kUnknown) << "face " << a.id;
          }
          EXPECT_GE(a.accessible_fraction, 0.0);
          EXPECT_LE(a.accessible_fraction, 1.0);
          EXPECT_EQ(a.inaccessible_type != 0,
                    a.access == Access::kFullyInaccessible);
          // Flipping d: same sweeps, so the same access, with core and
          // cavity swapped.
          EXPECT_EQ(b.orientation, flipped(a.orientation)) << "face " << a.id;
          EXPECT_EQ(b.access, a.access) << "face " << a.id;
          EXPECT_EQ(b.element, swapped(a.element)) << "face " << a.id;
        }
      }
    }
  }
}

// A real part's file under ../shared/datasets/real.
fs::path real_part(const char* name) {
  return fs::path(DEMOLD_SHARED_DIR) / "datasets" / "real" / name;
}

// The fast path's classification of the one solid of `file` along +x:
// each face of `ids` fully inaccessible, of type 1.
void expect_type_one_along_x(const fs::path& file,
                             std::initializer_list<FaceId> ids) {
  const LoadResult loaded = load_part(file.string());
  ASSERT_EQ(loaded.solids.size(), 1u);
  AnalyzeParams params;
  params.mode = Mode::kFast;
  params.recognize_features = false;
  const SolidReport r = analyze_solid(loaded.solids[0], {1, 0, 0}, params);
  for (FaceId id : ids) {
    const FaceAccess& f = r.access.faces.at(static_cast<size_t>(id - 1));
    EXPECT_EQ(f.access, Access::kFullyInaccessible) << "face " << id;
    EXPECT_EQ(f.inaccessible_type, 1) << "face " << id;
  }
}

// sparkfun/M.2-E.step along +x: the end faces of contacts in a row of pins
// (0.01-0.1 mm2 each). Each is shadowed by the next pin, and the exact
// path finds each fully inaccessible of type 1 (Eq. 2). Their sweeps' rays
// run through more pins than the layers they follow: cut short in the free
// space between two pins, a ray was taken for a path out, and all were
// type 2.
TEST(RealParts, PinEndsInARowOfPinsAreTypeOne) {
  const fs::path file = real_part("sparkfun/M.2-E.step");
  if (!fs::exists(file)) GTEST_SKIP() << "no " << file;
  expect_type_one_along_x(file, {640, 645, 658, 663, 676, 681, 685, 690, 791,
                                 792, 809, 810, 827, 828});
}

// sparkfun/MagJack_PoE_RJ45.step along +x: two walls of slots (0.2 x 8
// mm), each with an edge on the part's side plane (y = 17.3, face 189). The
// exact path finds both fully inaccessible of type 1. The rays of their wire
// samples on that edge graze face 189, and the gaps they saw there, linked
// into the flood, made both type 2 until the wire columns moved in off the
// edge.
TEST(RealParts, SlotWallsWithAnEdgeOnTheSidePlaneAreTypeOne) {
  const fs::path file = real_part("sparkfun/MagJack_PoE_RJ45.step");
  if (!fs::exists(file)) GTEST_SKIP() << "no " << file;
  expect_type_one_along_x(file, {346, 354});
}

// occt/r103ec.stp along +x: a torus and a cylinder (faces 48 and 50) that
// the exact path finds fully inaccessible of type 1. Their rays start off
// the surface along its normal, which near a silhouette points across d:
// those columns stood beside the sweep, not in it, and their free space
// made both faces type 2 until only the columns over the face were kept.
TEST(RealParts, CurvedFacesKeepOnlyTheColumnsOverThem) {
  const fs::path file = real_part("occt/r103ec.stp");
  if (!fs::exists(file)) GTEST_SKIP() << "no " << file;
  expect_type_one_along_x(file, {48, 50});
}

}  // namespace
}  // namespace demold
