// Procedural solids for the reference tests, each with an answer that
// follows from its geometry, and helpers to find their faces by geometry.
#pragma once

#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <filesystem>
#include <string>
#include <vector>

#include "demold/geometry.hpp"
#include "demold/reference.hpp"

namespace demold::test {

/// A fresh directory under the system temp dir, removed with its content.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string file(const std::string& name) const;

 private:
  std::filesystem::path path_;
};

/// Plate [0,w] x [0,w] x [0,t] with a blind box pocket [x0,x1] x [y0,y1]
/// of depth `depth` open at the top (z = t).
TopoDS_Shape pocket_plate(double w, double t, double x0, double x1, double y0,
                          double y1, double depth);
/// Base [0,20] x [0,10] x [0,5], a pillar [0,5] x [0,10] x [5,15] and an
/// overhang [0,cover] x [0,10] x [12,15]: the base's top face (x in [5,20])
/// is covered along +z on x in [5,cover].
TopoDS_Shape overhang_block(double cover);
/// Cube [0,20]^3 with a blind hole of radius 3 and depth 5 drilled along +x
/// from the face x = 0, centred at y = z = 10.
TopoDS_Shape side_hole_cube();

/// Block [0,10]^3 whose face x = 0 is replaced by a shallow concave
/// groove: a cylinder of radius `radius` along y cut `depth` deep into it
/// at z = 5 (its normals tilt by at most asin(5 / radius) off -x).
TopoDS_Shape shallow_groove_block(double radius, double depth);

/// Writes `shape` as an OCCT .brep file.
void write_brep(const TopoDS_Shape& shape, const std::string& path);

/// Face ids (TopExp::MapShapes order, 1-based) of the faces of `solid`
/// whose centroid lies on the plane n.x = offset and whose normal at the
/// centroid is n (planar faces only).
std::vector<FaceId> planar_faces(const TopoDS_Shape& solid, const Vec3& n,
                                 double offset);

/// The single solid of `shape` as healed by the reference's reader: the
/// same face ids (reads `path`).
TopoDS_Shape read_back(const std::string& path);

/// Area-weighted accessible fraction over `ids` of a reference solid.
double fraction_over(const ReferenceSolid& s, const std::vector<FaceId>& ids);

}  // namespace demold::test
