#include "reference_shapes.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepGProp.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <GProp_GProps.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <atomic>
#include <gp_Ax2.hxx>

#include "brep/prepare.hpp"

namespace demold::test {

ScratchDir::ScratchDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("demold-reference-test-" + std::to_string(::getpid()) + "-" +
           std::to_string(counter++));
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string ScratchDir::file(const std::string& name) const {
  return (path_ / name).string();
}

namespace {

TopoDS_Shape unify(const TopoDS_Shape& s) {
  ShapeUpgrade_UnifySameDomain u(s, true, true, false);
  u.Build();
  return u.Shape();
}

}  // namespace

TopoDS_Shape pocket_plate(double w, double t, double x0, double x1, double y0,
                          double y1, double depth) {
  const TopoDS_Shape plate = BRepPrimAPI_MakeBox(w, w, t).Shape();
  const TopoDS_Shape pocket =
      BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, t - depth), gp_Pnt(x1, y1, t + 1))
          .Shape();
  return unify(BRepAlgoAPI_Cut(plate, pocket).Shape());
}

TopoDS_Shape overhang_block(double cover) {
  TopoDS_Shape s = BRepPrimAPI_MakeBox(20, 10, 5).Shape();
  s = BRepAlgoAPI_Fuse(
          s, BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 5), gp_Pnt(5, 10, 15)).Shape())
          .Shape();
  s = BRepAlgoAPI_Fuse(
          s,
          BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 12), gp_Pnt(cover, 10, 15)).Shape())
          .Shape();
  return unify(s);
}

TopoDS_Shape side_hole_cube() {
  const TopoDS_Shape cube = BRepPrimAPI_MakeBox(20, 20, 20).Shape();
  const TopoDS_Shape drill =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-1, 10, 10), gp_Dir(1, 0, 0)), 3.0,
                               6.0)
          .Shape();
  return unify(BRepAlgoAPI_Cut(cube, drill).Shape());
}

TopoDS_Shape shallow_groove_block(double radius, double depth) {
  const TopoDS_Shape block =
      BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(10, 10, 10)).Shape();
  const gp_Ax2 axis(gp_Pnt(depth - radius, -1, 5), gp_Dir(0, 1, 0));
  const TopoDS_Shape cyl = BRepPrimAPI_MakeCylinder(axis, radius, 12).Shape();
  return BRepAlgoAPI_Cut(block, cyl).Shape();
}

void write_brep(const TopoDS_Shape& shape, const std::string& path) {
  ASSERT_TRUE(BRepTools::Write(shape, path.c_str())) << path;
}

std::vector<FaceId> planar_faces(const TopoDS_Shape& solid, const Vec3& n,
                                 double offset) {
  std::vector<FaceId> out;
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  for (int i = 1; i <= faces.Extent(); ++i) {
    const TopoDS_Face& f = TopoDS::Face(faces(i));
    BRepAdaptor_Surface s(f);
    if (s.GetType() != GeomAbs_Plane) continue;
    GProp_GProps props;
    BRepGProp::SurfaceProperties(f, props);
    const gp_Pnt c = props.CentreOfMass();
    gp_Dir normal = s.Plane().Axis().Direction();
    if (f.Orientation() == TopAbs_REVERSED) normal.Reverse();
    const double on = n.x * c.X() + n.y * c.Y() + n.z * c.Z() - offset;
    if (std::abs(on) < 1e-6 && normal.Dot(gp_Dir(n.x, n.y, n.z)) > 0.999999)
      out.push_back(i);
  }
  return out;
}

TopoDS_Shape read_back(const std::string& path) {
  LoadParams load;
  LoadResult info;
  const std::vector<FileSolid> solids = read_solids(path, load, info);
  EXPECT_EQ(solids.size(), 1u);
  return solids.empty() ? TopoDS_Shape() : solids.front().shape;
}

double fraction_over(const ReferenceSolid& s, const std::vector<FaceId>& ids) {
  double area = 0, free = 0;
  for (FaceId id : ids) {
    const ReferenceFace& f = s.faces.at(id - 1);
    area += f.area;
    free += f.area * f.accessible_fraction;
  }
  return area > 0 ? free / area : -1;
}

}  // namespace demold::test
