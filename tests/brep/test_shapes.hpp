// Helpers shared by the brep tests: procedural test solids, writing them to
// temporary STEP/IGES/BREP files, and mesh checks (closedness, volume).
#pragma once

#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <filesystem>
#include <string>

#include "demold/geometry.hpp"
#include "demold/part.hpp"

namespace demold::test {

/// A fresh directory under the system temp dir, removed with its content.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// Path of `name` inside the directory.
  std::string file(const std::string& name) const;

 private:
  std::filesystem::path path_;
};

/// Box [0,dx] x [0,dy] x [0,dz].
TopoDS_Shape make_box(double dx, double dy, double dz);
/// Cylinder of radius r along +z from the origin, height h.
TopoDS_Shape make_cylinder(double r, double h);
/// L-shaped prism: box 20 x 20 x 10 minus the quarter [10,20] x [10,20].
/// Its one concave edge is the vertical line x = y = 10.
TopoDS_Shape make_l_block();
/// Box 30 x 30 x 10 with a pocket [10,20] x [10,20] x [5,10] open at the top.
TopoDS_Shape make_pocket_box();
/// Box 20 x 20 x 10 with a cylindrical boss r = 4, h = 5 on top, centred.
TopoDS_Shape make_boss_box();
/// Box 20 x 20 x 10 with the edge x = 20, z = 10 (along y) filleted r = 2.
TopoDS_Shape make_filleted_box();

/// Writes `shape` to `path`; the format follows the extension (.step, .brep,
/// .iges). Fails the current test on error.
void write_shape(const TopoDS_Shape& shape, const std::string& path);

/// Tight bounding box of a face of the exact geometry.
BBox exact_bbox(const TopoDS_Shape& shape);

/// True when every undirected edge of the mesh (vertices merged by position,
/// exact coordinates; triangles the merge collapses skipped) is used by
/// exactly two triangles; otherwise `why` tells the first offending edge's
/// count.
bool mesh_is_closed(const TaggedMesh& mesh, std::string* why = nullptr);
/// Signed volume by the divergence theorem (positive if wound outwards).
double mesh_volume(const TaggedMesh& mesh);
/// Distance from `p` to triangle `t` of `mesh`.
double distance_to_triangle(const TaggedMesh& mesh, uint32_t t, const Vec3& p);

/// Absolute path of a real part under ${DEMOLD_SHARED_DIR}/datasets/real, or
/// "" when the dataset folder is absent.
std::string real_part(const std::string& relative);

}  // namespace demold::test
