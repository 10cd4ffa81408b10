// inaccessible_type (the rays' Eq. 2) on procedural extruded profiles, with
// columns placed by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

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
// make the floor type 2 (the exact path finds such a floor type 1).
TEST(InaccessibleType, AColumnThatRunsOutIsNoPathOfTheFace) {
  const PartData part = extruded_part(notch(), 20);
  const RayScene scene(part.mesh);
  std::vector<SweepColumn> columns = floor_columns(3.2, 9.8);
  columns.push_back({{10.05, 10.0, 3.01}});
  EXPECT_EQ(inaccessible_type(scene, part.mesh, columns, up()), 1);
}

// Every column free: none is a path of the face's free space, and the sweep
// tells neither type (0). One column that meets the arm is again evidence.
TEST(InaccessibleType, ColumnsThatAllRunOutTellNoType) {
  const PartData part = extruded_part(notch(), 20);
  const RayScene scene(part.mesh);
  std::vector<SweepColumn> columns;
  for (int j = 0; j <= 18; ++j) columns.push_back({{10.5, 1.0 + j, 3.01}});
  EXPECT_EQ(inaccessible_type(scene, part.mesh, columns, up()), 0);
  EXPECT_EQ(inaccessible_type(scene, part.mesh, {}, up()), 0);
  columns.push_back(floor_columns(3.2, 9.8).front());
  EXPECT_EQ(inaccessible_type(scene, part.mesh, columns, up()), 1);
}

// A floor (z = 0, x 0..10) under a ceiling on its left half (z = 6) and a
// lip on its right (z 2..3, free above), with a wall between them (x 5..5.5,
// z 2..8) that joins the lip to the ceiling, extruded along y by 20:
//
//   z=8  ___________
//       |     |  |
//   z=6 |  ___|  |
//       | |   |  |_____   lip: z 2..3, x 5.5..10
//   z=2 | |   |________|
//       | |________________ floor: z=0
//   z=-1|__________________|
//      x=-1 0  5 5.5    10
//
// The free space over the floor cannot reach the top: the lip closes its
// right part, the ceiling its left, and the wall parts the left from the
// space above the lip: type 1. Rays along z do not see the wall: the left
// columns' free space overlaps, in height, the space above the lip of the
// right ones, and linked so it made the floor type 2.
std::vector<Point2> ceiling_wall_lip() {
  return {{-1, -1}, {10, -1}, {10, 0}, {0, 0},   {0, 6},   {5, 6},
          {5, 2},   {10, 2},  {10, 3}, {5.5, 3}, {5.5, 8}, {-1, 8}};
}

TEST(InaccessibleType, AWallAlongTheSweepPartsTheColumnsBesideIt) {
  const PartData part = extruded_part(ceiling_wall_lip(), 20);
  const RayScene scene(part.mesh);
  std::vector<SweepColumn> columns;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j)
      columns.push_back({{0.25 + 0.5 * i, 1.0 + 2.0 * j, 0.01}});
  SweepParams p = up();
  EXPECT_EQ(inaccessible_type(scene, part.mesh, columns, p), 1);
  p.lateral_check = false;  // as before: the wall unseen
  EXPECT_EQ(inaccessible_type(scene, part.mesh, columns, p), 2);
}

// A floor (z = 0, x 0..10) under two overhangs: block A (z 4..6) from the
// left wall to x = 5, block B (z 8..10) from the right wall to x = 5,
// extruded along y by 20:
//
//   z=12 _
//   z=10| |     _____
//       | |  B |     |
//   z=8 | |    |___  |
//   z=6 | |____    | |
//       |  A   |   | |
//   z=4 | |____|   | |
//   z=0 | |________| |
//   z=-1|____________|
//     x=-1 0   5  10 11
//
// Every column of the floor meets a block, but its free space runs from
// under B, between the blocks (z 6..8), to above A and out: type 2, found
// only past A (the third interval of the columns under it). The columns
// under A alone are cut off: type 1.
std::vector<Point2> two_overhangs() {
  return {{-1, -1}, {11, -1}, {11, 10}, {5, 10}, {5, 8}, {10, 8}, {10, 0},
          {0, 0},   {0, 4},   {5, 4},   {5, 6},  {0, 6}, {0, 12}, {-1, 12}};
}

std::vector<SweepColumn> floor_between(double x0, double x1) {
  std::vector<SweepColumn> out;
  for (int i = 0; i <= 9; ++i)
    for (int j = 0; j <= 9; ++j)
      out.push_back({{x0 + (x1 - x0) * i / 9.0, 1.0 + 2.0 * j, 0.01}});
  return out;
}

TEST(InaccessibleType, FreeSpaceRoundAnOverhangReachesTheTop) {
  const PartData part = extruded_part(two_overhangs(), 20);
  const RayScene scene(part.mesh);
  const std::vector<SweepColumn> floor = floor_between(0.3, 9.7);
  SweepParams p = up();
  EXPECT_EQ(inaccessible_type(scene, part.mesh, floor, p), 2);
  EXPECT_EQ(inaccessible_type(scene, part.mesh, floor_between(0.3, 4.7), p), 1);
  // Traced no further than A, the columns under it end in material: the
  // path above A is not seen.
  p.max_layers = 1;
  EXPECT_EQ(inaccessible_type(scene, part.mesh, floor, p), 1);
}

// The notch of notch() with a comb of 18 slats (0.1 thick, 0.1 apart,
// z 3.1..6.6) from its inner wall to x = 8, under the upper arm (raised to
// z = 7.2, clear of the top slat): the floor's
// free space is cut off (type 1), but a column under the slats meets 36
// faces before the arm. Cut short by max_layers in the free space between
// two slats, such a column took that space for a path to infinity, and the
// floor for type 2 (17 faces of sparkfun/M.2-E.step along +x, 14 of them
// the ends of pins in a row, all type 1 by the exact path).
std::vector<Point2> notch_with_comb() {
  std::vector<Point2> out = {{0, 0}, {10, 0}, {10, 3}, {3, 3}};
  for (int k = 0; k < 18; ++k) {
    const double bottom = 3.1 + 0.2 * k, top = bottom + 0.1;
    for (const Point2& q :
         std::vector<Point2>{{3, bottom}, {8, bottom}, {8, top}, {3, top}})
      out.push_back(q);
  }
  for (const Point2& q :
       std::vector<Point2>{{3, 7.2}, {10, 7.2}, {10, 10}, {0, 10}})
    out.push_back(q);
  return out;
}

TEST(InaccessibleType, AColumnCutShortBetweenLayersIsNoPathOut) {
  const PartData part = extruded_part(notch_with_comb(), 20);
  const RayScene scene(part.mesh);
  const std::vector<SweepColumn> floor = floor_columns(3.2, 9.8);
  SweepParams p = up();
  ASSERT_EQ(p.max_layers, 32);  // fewer than the 37 faces over the floor
  EXPECT_EQ(inaccessible_type(scene, part.mesh, floor, p), 1);
  p.max_layers = 3;
  EXPECT_EQ(inaccessible_type(scene, part.mesh, floor, p), 1);
  p.max_layers = 100;
  EXPECT_EQ(inaccessible_type(scene, part.mesh, floor, p), 1);
}

// The columns over the notch's floor (face 4: x 3..10 at z = 3) stay; one
// past its open end (x > 10, over nothing) and one beside it (x < 3, in the
// material, whose ray back meets the bottom, face 2) go. With none over the
// face, all stay.
TEST(KeepColumnsOverFace, DropsColumnsBesideTheSweep) {
  const PartData part = extruded_part(notch(), 20);
  const RayScene scene(part.mesh);
  std::vector<SweepColumn> columns = floor_columns(3.2, 9.8);
  const size_t over = columns.size();
  columns.push_back({{10.5, 10, 3.01}});
  columns.insert(columns.begin(), {{2.5, 10, 3.01}});
  keep_columns_over_face(scene, columns, {0, 0, 1}, 4);
  ASSERT_EQ(columns.size(), over);
  for (const SweepColumn& c : columns) {
    EXPECT_GT(c.origin.x, 3.0);
    EXPECT_LT(c.origin.x, 10.0);
  }
  std::vector<SweepColumn> beside = {{{10.5, 10, 3.01}}, {{11, 5, 3.01}}};
  keep_columns_over_face(scene, beside, {0, 0, 1}, 4);
  EXPECT_EQ(beside.size(), 2u);
}

// Wire columns move in across the sweep's axis, towards the nearest
// interior column, by the given distance or half the way; interior columns
// and the coordinate along the axis stay.
TEST(InsetWireColumns, MoveEdgeColumnsInAcrossTheAxisOnly) {
  // A 4 x 2 face at z = 0 swept along +z: a ring of wire columns on its
  // edge, interior ones 0.5 inside.
  std::vector<SweepColumn> columns;
  std::vector<bool> wire;
  for (int i = 0; i <= 8; ++i) {
    columns.push_back({{0.5 * i, 0, 0.01 * i}});
    wire.push_back(true);
    columns.push_back({{0.5 * i, 2, 0}});
    wire.push_back(true);
  }
  for (int i = 1; i <= 7; ++i) {
    columns.push_back({{0.5 * i, 1, 0}});
    wire.push_back(false);
  }
  const std::vector<SweepColumn> before = columns;
  inset_wire_columns(columns, wire, {0, 0, 2}, 0.1);
  for (size_t c = 0; c < columns.size(); ++c) {
    const Vec3 a = before[c].origin, b = columns[c].origin;
    EXPECT_DOUBLE_EQ(b.z, a.z) << c;  // along the axis: unmoved
    if (!wire[c]) {
      EXPECT_EQ(b.x, a.x);
      EXPECT_EQ(b.y, a.y);
      continue;
    }
    EXPECT_NEAR(std::hypot(b.x - a.x, b.y - a.y), 0.1, 1e-12) << c;
    EXPECT_GT(b.y, 0.05) << c;  // inside the face, off both long edges
    EXPECT_LT(b.y, 1.95) << c;
  }
  // Half the way at most: a wire column 0.1 from an interior one.
  std::vector<SweepColumn> close = {{{0, 0, 0}}, {{0.1, 0, 0}}};
  inset_wire_columns(close, {true, false}, {0, 0, 1}, 1.0);
  EXPECT_NEAR(close[0].origin.x, 0.05, 1e-12);
  // No interior column: nothing to move towards.
  std::vector<SweepColumn> only_wire = {{{0, 0, 0}}, {{1, 0, 0}}};
  inset_wire_columns(only_wire, {true, true}, {0, 0, 1}, 0.1);
  EXPECT_EQ(only_wire[0].origin.x, 0);
  EXPECT_EQ(only_wire[1].origin.x, 1);
}

// The sweeps of a part are traced in one bundle: each keeps its own
// columns, parameters and answer.
TEST(InaccessibleType, SweepsTracedTogetherKeepTheirOwnTypes) {
  const PartData part = extruded_part(two_overhangs(), 20);
  const RayScene scene(part.mesh);
  std::vector<SweepJob> jobs;
  jobs.push_back({floor_between(0.3, 4.7), up()});
  jobs.push_back({floor_between(0.3, 9.7), up()});
  jobs.push_back({floor_between(0.3, 9.7), up()});
  jobs.back().params.max_layers = 1;
  // Under A's bottom face, swept down: the floor below cuts it off.
  SweepParams down = up();
  down.direction = {0, 0, -1};
  std::vector<SweepColumn> under_a;
  for (const SweepColumn& c : floor_between(0.3, 4.7))
    under_a.push_back({{c.origin.x, c.origin.y, 3.99}});
  jobs.push_back({under_a, down});
  const std::vector<int> types = inaccessible_types(scene, part.mesh, jobs);
  ASSERT_EQ(types.size(), jobs.size());
  EXPECT_EQ(types, (std::vector<int>{1, 2, 1, 1}));
  for (size_t j = 0; j < jobs.size(); ++j)
    EXPECT_EQ(types[j], inaccessible_type(scene, part.mesh, jobs[j].columns,
                                          jobs[j].params))
        << j;
}

// The lateral links against a brute-force search, on point sets the grid
// finds hard: uniform, on a line (a perpendicular face's columns), on a
// coarse lattice with duplicates and ties, in two far clusters, and tiny.
TEST(NearestNeighbours, AreTheExactSymmetricKNearestOnHardLayouts) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int layout = 0; layout < 5; ++layout)
    for (const size_t n : {size_t{2}, size_t{9}, size_t{40}, size_t{700}}) {
      std::vector<std::pair<double, double>> q(n);
      for (auto& [x, y] : q) {
        x = u(rng);
        y = u(rng);
        if (layout == 1) y = 0.25;
        if (layout == 2) x = std::round(x * 6) / 6, y = std::round(y * 6) / 6;
        if (layout == 3 && u(rng) < 0.5) x = 1e3 + 1e-3 * x, y *= 1e-3;
        if (layout == 4) x *= 1e-6;
      }
      const size_t k = std::min<size_t>(8, n - 1);
      const auto links = nearest_neighbours(q, k);
      ASSERT_EQ(links.size(), n);
      // Brute force: each point's k nearest by (squared distance, index).
      std::vector<std::vector<uint32_t>> knn(n);
      for (size_t a = 0; a < n; ++a) {
        std::vector<std::pair<double, uint32_t>> all;
        for (size_t b = 0; b < n; ++b) {
          if (b == a) continue;
          const double dx = q[a].first - q[b].first,
                       dy = q[a].second - q[b].second;
          all.push_back({dx * dx + dy * dy, static_cast<uint32_t>(b)});
        }
        std::sort(all.begin(), all.end());
        for (size_t j = 0; j < k; ++j) knn[a].push_back(all[j].second);
      }
      for (size_t a = 0; a < n; ++a) {
        // Its own k nearest, and once more each point it is a k nearest of.
        std::set<uint32_t> expected(knn[a].begin(), knn[a].end());
        size_t count = k;
        for (size_t b = 0; b < n; ++b)
          if (std::count(knn[b].begin(), knn[b].end(), a)) {
            expected.insert(static_cast<uint32_t>(b));
            ++count;
          }
        EXPECT_EQ(links[a].size(), count);
        const std::set<uint32_t> got(links[a].begin(), links[a].end());
        EXPECT_EQ(got, expected)
            << "layout " << layout << " n " << n << " point " << a;
      }
    }
}

}  // namespace
}  // namespace demold
