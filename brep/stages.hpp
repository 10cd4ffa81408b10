// Private to brep/: the stages of prepare_solid (tessellate, face data,
// samples, face graph) and the small OCCT helpers they share. Each stage lives
// in its own .cpp file; prepare_solid.cpp chains them.
#pragma once

#include <BRepAdaptor_Surface.hxx>
#include <Poly_Triangulation.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <chrono>
#include <cstdint>
#include <gp_Pnt2d.hxx>
#include <gp_XYZ.hxx>
#include <memory>
#include <string>
#include <vector>

#include "demold/brep.hpp"
#include "demold/part.hpp"

namespace demold {
namespace brep_detail {

inline Vec3 to_vec3(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

/// Milliseconds since construction, for LoadTimings.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double ms() const {
    return std::chrono::duration<double, std::milli>(
               std::chrono::steady_clock::now() - start_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// Ids of the sub-shapes of one solid: index + 1 in these maps is the FaceId,
/// EdgeId or VertexId used everywhere in demold.
struct SolidTopology {
  TopTools_IndexedMapOfShape faces, edges, vertices;
  explicit SolidTopology(const TopoDS_Shape& solid);
  TopoDS_Face face(FaceId id) const;
};

/// Position of every vertex, index VertexId - 1 (PartData::vertex_points).
std::vector<Vec3> vertex_points(const SolidTopology& topology);

/// The triangulation of one face and where it went in the TaggedMesh.
struct FaceMesh {
  Handle(Poly_Triangulation) triangulation;  ///< null when meshing failed
  TopLoc_Location location;  ///< to apply to the triangulation's nodes
  /// Winding of the triangulation is flipped in the TaggedMesh: the face is
  /// REVERSED in the solid, or (exclusively) its location is a mirror.
  bool flipped = false;
  /// Triangulation node i (1-based) is mesh vertex first_vertex + i - 1;
  /// triangulation triangle j is mesh triangle first_triangle + j - 1.
  uint32_t first_vertex = 0;
  uint32_t first_triangle = 0;
  /// UV of each node, 0-based (copied from the triangulation or, when it has
  /// none, found by projecting the nodes on the surface).
  std::vector<gp_Pnt2d> uv;
  int triangle_count() const {
    return triangulation.IsNull() ? 0 : triangulation->NbTriangles();
  }
};

/// The exact surface of a face with its outward orientation: normals point
/// out of the material, i.e. Du x Dv negated on REVERSED faces.
class OutwardSurface {
 public:
  explicit OutwardSurface(const TopoDS_Face& face);
  /// Point and unit outward normal at (u, v). Returns false where the
  /// normal is undefined (a cone apex, a sphere pole) or OCCT fails; the
  /// caller then falls back to the mesh.
  bool evaluate(double u, double v, Vec3& point, Vec3& normal) const;
  /// |Du x Dv| at (u, v): the area element of the parametrisation (0 where
  /// OCCT fails).
  double area_element(double u, double v) const;
  const BRepAdaptor_Surface& adaptor() const { return surface_; }
  /// The face's location mirrors space: handedness-based rules (which side
  /// of an edge the material lies on) flip.
  bool mirrored() const { return mirrored_; }

 private:
  BRepAdaptor_Surface surface_;
  bool mirrored_;
  bool flip_;  ///< negate Du x Dv: REVERSED face xor mirrored location
  /// Planes (most faces of real parts) are evaluated here, without the
  /// adaptor's virtual calls: origin + u x_axis + v y_axis.
  bool plane_ = false;
  Vec3 origin_, x_axis_, y_axis_, plane_normal_;
};

/// Whether `location` mirrors space (negative determinant).
bool is_mirror(const TopLoc_Location& location);

/// One OutwardSurface per face, index = FaceId - 1 (held by pointer because
/// OCCT adaptors are not meant to be copied).
using SurfaceList = std::vector<std::unique_ptr<OutwardSurface>>;
SurfaceList make_surfaces(const SolidTopology& topology);

/// First guess of the linear deflection for `solid`: params.relative_deflection
/// times the diagonal of its BRepBndLib::Add box, which may be loose (never
/// zero). tessellate refines it with the mesh's own box.
double deflection_for(const TopoDS_Shape& solid, const LoadParams& params);

/// Meshes `solid` with BRepMesh_IncrementalMesh (not in parallel), with
/// params.relative_deflection times its bounding-box diagonal, and fills
/// part.mesh, part.faces[*].triangles and .bbox, part.bbox and
/// part.deflection. part.faces must already hold one entry per face. A face
/// that fails to mesh gets a FaceMesh without triangulation (named in a
/// warning by compute_face_data). Returns one FaceMesh per face, index =
/// FaceId - 1.
std::vector<FaceMesh> tessellate(const TopoDS_Shape& solid,
                                 const SolidTopology& topology,
                                 const LoadParams& params, PartData& part);

/// Area of one face, mm^2. BRepGProp::SurfaceProperties on planes; on
/// curved faces, whose Gauss integration over every knot span is slow, a
/// quadrature of |Du x Dv| over the mesh triangles in UV plus a correction
/// for the slivers between the mesh boundary and the exact pcurves (within
/// 2e-4 of BRepGProp's adaptive mode at 1e-8 on the faces of the real parts,
/// where BRepGProp's default mode errs by up to 1.5%; several times faster).
/// Falls back to BRepGProp, then to the mesh area, and says so in `note`.
double face_area(const TopoDS_Face& face, const FaceMesh& mesh,
                 const OutwardSurface& surface, const TaggedMesh& tagged,
                 std::string& note);

/// Fills surface type, exact area and triangle_normals of every face, and
/// warns about the faces that have no triangles.
void compute_face_data(const SolidTopology& topology,
                       const std::vector<FaceMesh>& meshes,
                       const SurfaceList& surfaces, PartData& part);

/// Fills the interior and outer-wire samples of every face (face data must be
/// computed first: it needs the exact areas).
void compute_face_samples(const SolidTopology& topology,
                          const std::vector<FaceMesh>& meshes,
                          const SurfaceList& surfaces, const LoadParams& params,
                          PartData& part);

/// Builds the face adjacency graph with the convexity of every edge shared by
/// two different faces.
FaceGraph build_face_graph(const SolidTopology& topology,
                           const SurfaceList& surfaces,
                           const LoadParams& params,
                           std::vector<std::string>& warnings);

}  // namespace brep_detail
}  // namespace demold
