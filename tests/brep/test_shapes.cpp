// Procedural test solids and mesh checks for the brep tests.
#include "test_shapes.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBndLib.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <Bnd_Box.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <atomic>
#include <gp_Ax2.hxx>
#include <map>
#include <tuple>

namespace demold::test {

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("demold-brep-test-" + std::to_string(::getpid()) + "-" +
           std::to_string(counter++));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::file(const std::string& name) const {
  return (path_ / name).string();
}

TopoDS_Shape make_box(double dx, double dy, double dz) {
  return BRepPrimAPI_MakeBox(dx, dy, dz).Shape();
}

TopoDS_Shape make_cylinder(double r, double h) {
  return BRepPrimAPI_MakeCylinder(r, h).Shape();
}

TopoDS_Shape make_l_block() {
  const TopoDS_Shape block = make_box(20, 20, 10);
  const TopoDS_Shape quarter =
      BRepPrimAPI_MakeBox(gp_Pnt(10, 10, -1), gp_Pnt(21, 21, 11)).Shape();
  return BRepAlgoAPI_Cut(block, quarter).Shape();
}

TopoDS_Shape make_pocket_box() {
  const TopoDS_Shape block = make_box(30, 30, 10);
  const TopoDS_Shape pocket =
      BRepPrimAPI_MakeBox(gp_Pnt(10, 10, 5), gp_Pnt(20, 20, 11)).Shape();
  return BRepAlgoAPI_Cut(block, pocket).Shape();
}

TopoDS_Shape make_boss_box() {
  const TopoDS_Shape block = make_box(20, 20, 10);
  const TopoDS_Shape boss =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(10, 10, 10), gp_Dir(0, 0, 1)), 4,
                               5)
          .Shape();
  return BRepAlgoAPI_Fuse(block, boss).Shape();
}

TopoDS_Shape make_filleted_box() {
  const TopoDS_Shape block = make_box(20, 20, 10);
  BRepFilletAPI_MakeFillet fillet(block);
  for (TopExp_Explorer it(block, TopAbs_EDGE); it.More(); it.Next()) {
    const BBox box = exact_bbox(it.Current());
    if (std::abs(box.lo.x - 20) < 1e-6 && std::abs(box.hi.x - 20) < 1e-6 &&
        std::abs(box.lo.z - 10) < 1e-6 && std::abs(box.hi.z - 10) < 1e-6) {
      fillet.Add(2.0, TopoDS::Edge(it.Current()));
      break;
    }
  }
  return fillet.Shape();
}

void write_shape(const TopoDS_Shape& shape, const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".brep") {
    ASSERT_TRUE(BRepTools::Write(shape, path.c_str())) << path;
  } else if (ext == ".step" || ext == ".stp") {
    STEPControl_Writer writer;
    ASSERT_EQ(writer.Transfer(shape, STEPControl_AsIs), IFSelect_RetDone);
    ASSERT_EQ(writer.Write(path.c_str()), IFSelect_RetDone) << path;
  } else if (ext == ".iges" || ext == ".igs") {
    IGESControl_Controller::Init();
    // BRep mode: solids are written as manifold solid B-rep objects.
    IGESControl_Writer writer("MM", 1);
    ASSERT_TRUE(writer.AddShape(shape));
    writer.ComputeModel();
    ASSERT_TRUE(writer.Write(path.c_str())) << path;
  } else {
    FAIL() << "unknown extension " << ext;
  }
}

BBox exact_bbox(const TopoDS_Shape& shape) {
  Bnd_Box box;
  BRepBndLib::AddOptimal(shape, box, /*useTriangulation=*/false,
                         /*useShapeTolerance=*/false);
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  BBox out;
  out.add({x0, y0, z0});
  out.add({x1, y1, z1});
  return out;
}

bool mesh_is_closed(const TaggedMesh& mesh, std::string* why) {
  std::map<std::tuple<double, double, double>, uint32_t> ids;
  std::vector<uint32_t> merged(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    merged[i] = ids.emplace(std::make_tuple(v.x, v.y, v.z),
                            static_cast<uint32_t>(ids.size()))
                    .first->second;
  }
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (const auto& t : mesh.triangles) {
    // Triangles collapsed by the merge (at a pole or an apex, where one
    // point has many UV nodes) have no area and close nothing.
    const uint32_t a = merged[t[0]], b = merged[t[1]], c = merged[t[2]];
    if (a == b || b == c || c == a) continue;
    for (int k = 0; k < 3; ++k) {
      uint32_t from = merged[t[k]], to = merged[t[(k + 1) % 3]];
      if (from > to) std::swap(from, to);
      ++uses[{from, to}];
    }
  }
  for (const auto& [edge, count] : uses)
    if (count != 2) {
      if (why)
        *why = "an edge is used by " + std::to_string(count) + " triangles";
      return false;
    }
  return !uses.empty();
}

double mesh_volume(const TaggedMesh& mesh) {
  double six = 0;
  for (const auto& t : mesh.triangles)
    six += dot(mesh.vertices[t[0]],
               cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return six / 6;
}

double distance_to_triangle(const TaggedMesh& mesh, uint32_t t, const Vec3& p) {
  // Closest point on a triangle (Ericson, Real-Time Collision Detection).
  const Vec3& a = mesh.vertices[mesh.triangles[t][0]];
  const Vec3& b = mesh.vertices[mesh.triangles[t][1]];
  const Vec3& c = mesh.vertices[mesh.triangles[t][2]];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return norm(p - a);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return norm(p - b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return norm(p - (a + (d1 / (d1 - d3)) * ab));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return norm(p - c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return norm(p - (a + (d2 / (d2 - d6)) * ac));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return norm(p - (b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)));
  const double denom = 1 / (va + vb + vc);
  return norm(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

std::string real_part(const std::string& relative) {
  const std::filesystem::path dir =
      std::filesystem::path(DEMOLD_SHARED_DIR) / "datasets" / "real";
  if (!std::filesystem::is_directory(dir)) return {};
  return (dir / relative).string();
}

}  // namespace demold::test
