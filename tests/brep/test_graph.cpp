// The face graph: adjacency and the convexity of every shared edge
// (Table 2 of the paper) on solids whose answer is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "brep/prepare.hpp"
#include "test_shapes.hpp"

namespace demold {
namespace {

PartData prepare(const TopoDS_Shape& solid) {
  return prepare_solid(solid, 1, LoadParams{}, nullptr);
}

int count(const FaceGraph& graph, Convexity c) {
  int n = 0;
  for (const GraphEdge& e : graph.edges) n += e.convexity == c;
  return n;
}

/// The face whose bbox satisfies `is`; fails the test unless exactly one.
FaceId find_face(const PartData& part,
                 const std::function<bool(const BBox&)>& is) {
  FaceId found = 0;
  for (const FaceData& face : part.faces)
    if (is(face.bbox)) {
      EXPECT_EQ(found, 0) << "two faces match";
      found = face.id;
    }
  EXPECT_NE(found, 0) << "no face matches";
  return found;
}

bool near(double a, double b) { return std::abs(a - b) < 1e-3; }

/// Invariants of any graph: ordered, valid ids, incidence lists.
void expect_well_formed(const PartData& part) {
  const FaceGraph& graph = part.graph;
  ASSERT_EQ(graph.incident.size(), part.faces.size() + 1);
  EXPECT_TRUE(graph.incident[0].empty());
  for (size_t i = 0; i < graph.edges.size(); ++i) {
    const GraphEdge& e = graph.edges[i];
    EXPECT_GT(e.id, 0);
    EXPECT_LT(e.face_a, e.face_b);
    EXPECT_GE(e.face_a, 1);
    EXPECT_LE(e.face_b, graph.face_count);
    EXPECT_GT(e.v1, 0);
    EXPECT_GT(e.v2, 0);
    for (FaceId f : {e.face_a, e.face_b}) {
      const auto& list = graph.incident[f];
      EXPECT_NE(std::find(list.begin(), list.end(), i), list.end());
    }
    switch (e.convexity) {
      case Convexity::kConvex:
        EXPECT_LT(e.angle_deg, 180);
        break;
      case Convexity::kConcave:
        EXPECT_GT(e.angle_deg, 180);
        break;
      case Convexity::kTangent:
        EXPECT_EQ(e.angle_deg, 180);
        break;
    }
  }
}

TEST(FaceGraph, BoxHasTwelveConvexEdges) {
  const PartData part = prepare(test::make_box(10, 20, 30));
  expect_well_formed(part);
  ASSERT_EQ(part.graph.edges.size(), 12u);
  for (const GraphEdge& e : part.graph.edges) {
    EXPECT_EQ(e.convexity, Convexity::kConvex);
    EXPECT_NEAR(e.angle_deg, 90, 1e-6);
    EXPECT_NE(e.v1, e.v2);
  }
  for (FaceId f = 1; f <= 6; ++f) {
    EXPECT_EQ(part.graph.incident[f].size(), 4u);
    EXPECT_EQ(part.graph.neighbours(f).size(), 4u);
  }
}

TEST(FaceGraph, LBlockHasOneConcaveEdgeBetweenTheInnerWalls) {
  const PartData part = prepare(test::make_l_block());
  expect_well_formed(part);
  ASSERT_EQ(part.faces.size(), 8u);
  EXPECT_EQ(part.graph.edges.size(), 18u);
  ASSERT_EQ(count(part.graph, Convexity::kConcave), 1);
  EXPECT_EQ(count(part.graph, Convexity::kConvex), 17);
  const FaceId wall_x = find_face(part, [](const BBox& b) {
    return near(b.lo.x, 10) && near(b.hi.x, 10) && near(b.lo.y, 10);
  });
  const FaceId wall_y = find_face(part, [](const BBox& b) {
    return near(b.lo.y, 10) && near(b.hi.y, 10) && near(b.lo.x, 10);
  });
  for (const GraphEdge& e : part.graph.edges)
    if (e.convexity == Convexity::kConcave) {
      EXPECT_EQ(e.face_a, std::min(wall_x, wall_y));
      EXPECT_EQ(e.face_b, std::max(wall_x, wall_y));
      EXPECT_NEAR(e.angle_deg, 270, 1e-6);
    }
}

TEST(FaceGraph, PocketBottomEdgesConcaveRimConvex) {
  const PartData part = prepare(test::make_pocket_box());
  expect_well_formed(part);
  const FaceId bottom = find_face(
      part, [](const BBox& b) { return near(b.lo.z, 5) && near(b.hi.z, 5); });
  const FaceId top = find_face(
      part, [](const BBox& b) { return near(b.lo.z, 10) && near(b.hi.z, 10); });
  int bottom_edges = 0, rim_edges = 0;
  for (const GraphEdge& e : part.graph.edges) {
    if (e.face_a == bottom || e.face_b == bottom) {
      ++bottom_edges;
      EXPECT_EQ(e.convexity, Convexity::kConcave);
      EXPECT_NEAR(e.angle_deg, 270, 1e-6);
    }
    const FaceId other = e.face_a == top ? e.face_b : e.face_a;
    if ((e.face_a == top || e.face_b == top) &&
        part.face(other).bbox.lo.x > 9 && part.face(other).bbox.hi.x < 21 &&
        part.face(other).bbox.lo.y > 9 && part.face(other).bbox.hi.y < 21) {
      ++rim_edges;
      EXPECT_EQ(e.convexity, Convexity::kConvex);
    }
  }
  EXPECT_EQ(bottom_edges, 4);
  EXPECT_EQ(rim_edges, 4);
  // 4 bottom + 4 vertical pocket corners concave; 12 outer + 4 rim convex.
  EXPECT_EQ(count(part.graph, Convexity::kConcave), 8);
  EXPECT_EQ(count(part.graph, Convexity::kConvex), 16);
}

TEST(FaceGraph, BossBaseIsConcaveAndItsTopRimConvex) {
  const PartData part = prepare(test::make_boss_box());
  expect_well_formed(part);
  FaceId wall = 0;
  for (const FaceData& face : part.faces)
    if (face.surface == SurfaceType::kCylinder) wall = face.id;
  ASSERT_NE(wall, 0);
  int concave = 0, convex = 0;
  for (uint32_t i : part.graph.incident[wall]) {
    const GraphEdge& e = part.graph.edges[i];
    const FaceId other = e.face_a == wall ? e.face_b : e.face_a;
    if (near(part.face(other).bbox.lo.z, 10)) {  // box top: boss base
      EXPECT_EQ(e.convexity, Convexity::kConcave);
      EXPECT_EQ(e.v1, e.v2);  // a closed circle
      ++concave;
    } else {  // boss top
      EXPECT_EQ(e.convexity, Convexity::kConvex);
      ++convex;
    }
  }
  EXPECT_GE(concave, 1);
  EXPECT_GE(convex, 1);
}

TEST(FaceGraph, FilletEdgesAreTangent) {
  const PartData part = prepare(test::make_filleted_box());
  expect_well_formed(part);
  FaceId fillet = 0;
  for (const FaceData& face : part.faces)
    if (face.surface == SurfaceType::kCylinder) fillet = face.id;
  ASSERT_NE(fillet, 0);
  int tangent = 0;
  for (uint32_t i : part.graph.incident[fillet]) {
    const GraphEdge& e = part.graph.edges[i];
    const FaceId other = e.face_a == fillet ? e.face_b : e.face_a;
    const BBox& b = part.face(other).bbox;
    const bool end_wall = near(b.size().y, 0);
    if (end_wall) {
      EXPECT_EQ(e.convexity, Convexity::kConvex);
    } else {
      EXPECT_EQ(e.convexity, Convexity::kTangent);
      ++tangent;
    }
  }
  EXPECT_EQ(tangent, 2);
  EXPECT_EQ(count(part.graph, Convexity::kTangent), 2);
}

TEST(FaceGraph, CylinderSeamIsLeftOut) {
  const PartData part = prepare(test::make_cylinder(5, 20));
  expect_well_formed(part);
  ASSERT_EQ(part.graph.edges.size(), 2u);
  for (const GraphEdge& e : part.graph.edges) {
    EXPECT_EQ(e.convexity, Convexity::kConvex);
    EXPECT_NEAR(e.angle_deg, 90, 1e-6);
  }
}

TEST(FaceGraph, TangentThresholdIsAParameter) {
  // With a threshold above 90 degrees every right-angle edge is tangent.
  LoadParams params;
  const PartData sharp =
      prepare_solid(test::make_l_block(), 1, params, nullptr);
  params.tangent_angle_deg = 91;
  const PartData loose =
      prepare_solid(test::make_l_block(), 1, params, nullptr);
  EXPECT_EQ(count(sharp.graph, Convexity::kTangent), 0);
  EXPECT_EQ(count(loose.graph, Convexity::kTangent),
            static_cast<int>(loose.graph.edges.size()));
}

}  // namespace
}  // namespace demold
