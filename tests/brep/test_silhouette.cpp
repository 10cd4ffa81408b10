// Silhouette split (paper Fig. 3) on every analytic surface type and on a
// B-spline patch: the pieces cover the face (their areas add up to it) and
// each piece is of one orientation.
#include <gtest/gtest.h>

#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <cmath>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>
#include <utility>

#include "brep/exact_detail.hpp"
#include "brep/stages.hpp"

namespace demold::brep_detail {
namespace {

constexpr double kSinBand = 0.0087265;  // sin(0.5 deg)

// Pieces of the first non-planar face of `shape` along d.
void check_split(const TopoDS_Shape& shape, const gp_Dir& d, size_t min_pieces,
                 size_t max_pieces = 1000) {
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face face = TopoDS::Face(ex.Current());
    const BRepAdaptor_Surface s(face);
    if (s.GetType() == GeomAbs_Plane) continue;
    const std::vector<SilhouettePiece> pieces =
        silhouette_split(face, d, kSinBand, 1e-7);
    ASSERT_GE(pieces.size(), min_pieces);
    EXPECT_LE(pieces.size(), max_pieces);
    double total = 0, straddling = 0;
    for (const SilhouettePiece& p : pieces) {
      total += p.area;
      EXPECT_NE(p.orientation, Orientation::kDual);
      double lo, hi;
      if (!normal_dot_range(p.face, d, 9, lo, hi)) continue;
      if (p.straddles) {
        straddling += p.area;
        continue;
      }
      if (p.orientation == Orientation::kPositive) {
        EXPECT_GE(lo, -kSinBand);
      }
      if (p.orientation == Orientation::kNegative) {
        EXPECT_LE(hi, kSinBand);
      }
    }
    // (OCCT's default integration can be off by 0.1 % on a B-spline, or on
    // a piece bounded by a silhouette curve: the face's area is measured to
    // 1e-5, and the pieces' within 1e-4.)
    const double area = face_area_precise(face);
    EXPECT_NEAR(total, area, 1e-4 * area);
    // Numeric splits stop at a depth limit: what still straddles is a thin
    // band along the silhouette.
    EXPECT_LE(straddling, 0.1 * area);
    return;
  }
  FAIL() << "no curved face";
}

TEST(SilhouetteSplit, CylinderAcrossTheDirection) {
  check_split(
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp::Origin(), gp::DX()), 5, 20).Shape(),
      gp::DZ(), 2);
}

TEST(SilhouetteSplit, CylinderAlongTheDirectionIsOnePerpendicularPiece) {
  const TopoDS_Shape cyl = BRepPrimAPI_MakeCylinder(5, 20).Shape();
  for (TopExp_Explorer ex(cyl, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face f = TopoDS::Face(ex.Current());
    if (BRepAdaptor_Surface(f).GetType() != GeomAbs_Cylinder) continue;
    const auto pieces = silhouette_split(f, gp::DZ(), kSinBand, 1e-7);
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_EQ(pieces[0].orientation, Orientation::kPerpendicular);
  }
}

// A ring 0.05 mm wide in the plane z = 0 (radii 1 and 1.05): no point of a
// coarse grid over its UV box lies in it, yet it faces +z (and -z when
// reversed), never across d.
TEST(SilhouetteSplit, ThinPlanarRingKeepsItsSide) {
  const gp_Pln plane(gp::Origin(), gp::DZ());
  BRepBuilderAPI_MakeFace mk(
      plane,
      BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(gp::XOY(), 1.05)))
          .Wire());
  mk.Add(TopoDS::Wire(
      BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(gp::XOY(), 1.0)))
          .Wire()
          .Reversed()));
  ASSERT_TRUE(mk.IsDone());
  const TopoDS_Face ring = mk.Face();
  ASSERT_NEAR(face_area_of(ring), M_PI * (1.05 * 1.05 - 1.0), 1e-6);
  double lo, hi;
  EXPECT_FALSE(normal_dot_range(ring, gp::DZ(), 3, lo, hi));
  for (const auto& [face, side] :
       {std::pair{ring, Orientation::kPositive},
        std::pair{TopoDS::Face(ring.Reversed()), Orientation::kNegative}}) {
    const auto pieces = silhouette_split(face, gp::DZ(), kSinBand, 1e-7);
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_EQ(pieces[0].orientation, side);
    const auto across = silhouette_split(face, gp::DX(), kSinBand, 1e-7);
    ASSERT_EQ(across.size(), 1u);
    EXPECT_EQ(across[0].orientation, Orientation::kPerpendicular);
  }
}

// A hole of radius 2 along x through a 10 mm block, axis at z = 5, under a
// slot from the bottom up to z = 4.93: the hole's face runs from 0.07 mm
// below its axis on one side, over the top, to the same height on the
// other. Along +z it is mostly negative, with a strip 0.07 mm high along
// each edge that faces +z: no point of an 11 x 11 grid lies in them, but
// the nodes of the face's mesh on its edges do.
TEST(SilhouetteSplit, StripsPastTheSilhouetteNarrowerThanTheGrid) {
  TopoDS_Shape s = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 10, 10).Shape();
  s = BRepAlgoAPI_Cut(
          s, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-1, 5, 5), gp::DX()), 2, 12)
                 .Shape())
          .Shape();
  s = BRepAlgoAPI_Cut(
          s,
          BRepPrimAPI_MakeBox(gp_Pnt(-1, 3, -1), gp_Pnt(11, 7, 4.93)).Shape())
          .Shape();
  BRepMesh_IncrementalMesh(s, 0.01, false, 0.3, false);
  // The hole may come as one face or as two (at its seam): all of them.
  double positive = 0, negative = 0, area = 0;
  for (TopExp_Explorer ex(s, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face f = TopoDS::Face(ex.Current());
    if (BRepAdaptor_Surface(f).GetType() != GeomAbs_Cylinder) continue;
    area += face_area_of(f);
    for (const SilhouettePiece& p :
         silhouette_split(f, gp::DZ(), kSinBand, 1e-7)) {
      if (p.orientation == Orientation::kPositive) positive += p.area;
      if (p.orientation == Orientation::kNegative) negative += p.area;
    }
  }
  ASSERT_GT(area, 0) << "no hole face";
  // Each strip: 2 mm x asin(0.035) of arc, 10 mm long.
  const double strips = 2 * 10 * 2 * std::asin(0.07 / 2);
  EXPECT_NEAR(positive, strips, 0.05 * strips);
  EXPECT_NEAR(positive + negative, area, 1e-6 * area);
}

TEST(SilhouetteSplit, ObliqueCone) {
  check_split(
      BRepPrimAPI_MakeCone(gp_Ax2(gp::Origin(), gp::DX()), 6, 2, 10).Shape(),
      gp_Dir(0.2, 0.1, 1), 2);
}

TEST(SilhouetteSplit, Sphere) {
  check_split(BRepPrimAPI_MakeSphere(7).Shape(), gp_Dir(0.3, -0.2, 1), 2);
}

TEST(SilhouetteSplit, TorusAlongItsAxis) {
  check_split(BRepPrimAPI_MakeTorus(10, 3).Shape(), gp::DZ(), 2);
}

TEST(SilhouetteSplit, TorusAcrossItsAxisNumerically) {
  check_split(BRepPrimAPI_MakeTorus(10, 3).Shape(), gp::DX(), 2);
}

// A fillet (a quarter of the minor circle, the whole major one) seen across
// its axis, its frame turned so that n.d first changes sign at 14% of the
// major circle (too near the end to cut at) and again at 64%: the bisection
// must cut at the second, not slice the face in hundreds of straddling
// strips across the minor circle (511 on such a fillet of occt/Bottom.brep).
TEST(SilhouetteSplit, TorusFilletAcrossItsAxisInFewPieces) {
  const gp_Ax2 frame(gp::Origin(), gp::DZ(),
                     gp_Dir(std::cos(-0.9), std::sin(-0.9), 0));
  const TopoDS_Shape fillet =
      BRepPrimAPI_MakeTorus(frame, 4.7, 0.5, -M_PI / 2, 0).Shape();
  check_split(fillet, gp::DY(), 2, 6);
}

TopoDS_Face bump_face();

TEST(SilhouetteSplit, BSplineBump) {
  // Sideways direction: the bump's slopes face both ways.
  check_split(bump_face(), gp_Dir(1, 0, 0.05), 2);
}

// The face's area where n.d > 0 and where n.d < 0, by a dense grid over its
// UV box (the midpoint rule on n x n cells).
std::pair<double, double> dense_signed_areas(const TopoDS_Face& face,
                                             const gp_Dir& d, int n) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  const OutwardSurface s(face);
  BRepTopAdaptor_FClass2d inside(face, 1e-9);
  double pos = 0, neg = 0;
  const double cell = (u1 - u0) * (v1 - v0) / (n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = u0 + (u1 - u0) * (i + 0.5) / n;
      const double v = v0 + (v1 - v0) * (j + 0.5) / n;
      if (inside.Perform(gp_Pnt2d(u, v)) != TopAbs_IN) continue;
      Vec3 p, nn;
      if (!s.evaluate(u, v, p, nn)) continue;
      const double w = s.area_element(u, v) * cell;
      (nn.x * d.X() + nn.y * d.Y() + nn.z * d.Z() > 0 ? pos : neg) += w;
    }
  return {pos, neg};
}

TopoDS_Face bump_face() {
  TColgp_Array2OfPnt pts(1, 7, 1, 7);
  for (int i = 1; i <= 7; ++i)
    for (int j = 1; j <= 7; ++j) {
      const double x = (i - 4) * 3.0, y = (j - 4) * 3.0;
      pts(i, j) = gp_Pnt(x, y, 2.0 * std::sin(0.25 * x) * std::cos(0.2 * y));
    }
  return BRepBuilderAPI_MakeFace(GeomAPI_PointsToBSplineSurface(pts).Surface(),
                                 1e-7);
}

TEST(SilhouetteContours, PointsLieOnTheSilhouette) {
  const gp_Dir d(1, 0, 0.05);
  const TopoDS_Face face = bump_face();
  const std::vector<UvPolyline> lines = silhouette_contours(face, d, 32);
  ASSERT_FALSE(lines.empty());
  const OutwardSurface s(face);
  size_t points = 0;
  for (const UvPolyline& line : lines) {
    EXPECT_GE(line.points.size(), 2u);
    for (const gp_Pnt2d& uv : line.points) {
      Vec3 p, n;
      ASSERT_TRUE(s.evaluate(uv.X(), uv.Y(), p, n));
      EXPECT_NEAR(n.x * d.X() + n.y * d.Y() + n.z * d.Z(), 0, 1e-4);
      ++points;
    }
  }
  // A curve across the patch, not a point or two.
  EXPECT_GE(points, 20u);
}

TEST(SilhouetteContours, ATorusLoopAcrossItsAxisIsFound) {
  // Across its axis, a torus's silhouette crosses both of its seams: the
  // curves are open chains ending on the UV box, each point on n.d = 0.
  const TopoDS_Shape torus = BRepPrimAPI_MakeTorus(10, 3).Shape();
  const TopoDS_Face face =
      TopoDS::Face(TopExp_Explorer(torus, TopAbs_FACE).Current());
  const std::vector<UvPolyline> lines = silhouette_contours(face, gp::DX(), 32);
  ASSERT_GE(lines.size(), 2u);
  const OutwardSurface s(face);
  for (const UvPolyline& line : lines)
    for (const gp_Pnt2d& uv : line.points) {
      Vec3 p, n;
      ASSERT_TRUE(s.evaluate(uv.X(), uv.Y(), p, n));
      EXPECT_NEAR(n.x, 0, 1e-4);
    }
}

// A silhouette that is no iso-line: one cut along its curve, where a
// bisection stair-steps along it and labels each step by its majority (on
// B-spline fillets of occt/Bottom.brep that put up to 6 % of a face on the
// wrong side). The pieces' areas by side are those of a dense grid.
TEST(SilhouetteSplit, BSplineBumpIsCutAlongItsSilhouetteCurve) {
  const gp_Dir d(1, 0, 0.05);
  const TopoDS_Face face = bump_face();
  const std::vector<SilhouettePiece> pieces =
      silhouette_split(face, d, kSinBand, 1e-7);
  double pos = 0, neg = 0;
  for (const SilhouettePiece& p : pieces) {
    EXPECT_FALSE(p.straddles);
    if (p.orientation == Orientation::kPositive) pos += p.area;
    if (p.orientation == Orientation::kNegative) neg += p.area;
  }
  EXPECT_LE(pieces.size(), 8u);
  const auto [dense_pos, dense_neg] = dense_signed_areas(face, d, 400);
  const double area = dense_pos + dense_neg;
  EXPECT_NEAR(pos, dense_pos, 2e-3 * area);
  EXPECT_NEAR(neg, dense_neg, 2e-3 * area);
}

}  // namespace
}  // namespace demold::brep_detail
