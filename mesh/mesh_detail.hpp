// Internal to mesh/: the OpenMesh half-edge mesh and the stages that turn a
// mesh file into PartData. Never include from a translation unit that sees
// OCCT headers (OCCT's Handle macro breaks OpenMesh's).
#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "demold/mesh.hpp"
#include "demold/part.hpp"

namespace demold::mesh_detail {

struct MeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  // Faces only: fixed_nonmanifold marks a detached triangle.
  FaceAttributes(OpenMesh::Attributes::Status);
};
/// The half-edge mesh of a part, in double precision.
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

inline Vec3 to_vec3(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }

/// The corners of triangle `f`, in its winding order.
inline std::array<Vec3, 3> facet_corners(const TriMesh& mesh,
                                         TriMesh::FaceHandle f) {
  const auto h = mesh.halfedge_handle(f);
  return {
      to_vec3(mesh.point(mesh.from_vertex_handle(h))),
      to_vec3(mesh.point(mesh.to_vertex_handle(h))),
      to_vec3(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h))))};
}

/// A triangle soup: positions and corner indices.
struct Soup {
  std::vector<Vec3> points;
  std::vector<std::array<uint32_t, 3>> triangles;
};

/// What reading and repair found, for the warnings.
struct RepairReport {
  size_t merged_vertices = 0;        ///< exact duplicates merged
  size_t dropped_degenerate = 0;     ///< triangles with a repeated corner
  size_t dropped_duplicate = 0;      ///< the same three corners again
  size_t flipped_triangles = 0;      ///< wound against their neighbours
  size_t inverted_components = 0;    ///< closed shells turned outward
  size_t nonmanifold_edges = 0;      ///< edges of more than two triangles
  size_t nonmanifold_triangles = 0;  ///< detached by the half-edge mesh
  size_t hole_loops = 0;             ///< boundary loops
  double hole_area = 0;              ///< area that would close the loops, mm^2
  double area = 0;                   ///< of all triangles, mm^2
  double volume = 0;                 ///< signed, after orientation, mm^3
};

/// Reads `path` into `mesh` with OpenMesh's IO (format by extension, any
/// case; a binary STL through a faster reader of its own, read_mesh.cpp);
/// `format` gets "stl", "obj", "ply" or "off". Throws
/// Error(kUnreadableFile).
void read_with_openmesh(const std::string& path, std::string& format,
                        TriMesh& mesh);

/// The safe repairs (read_mesh.cpp): exact duplicate vertices merged (when
/// `merge_vertices`; OpenMesh's STL reader merges them itself), degenerate
/// and repeated triangles dropped, orientation made consistent across
/// manifold edges, closed outer shells turned outward. A triangle OpenMesh
/// cannot attach (a non-manifold edge or vertex) sits on its own copies of
/// its corners, flagged fixed_nonmanifold. Fills `report` (holes, area,
/// volume). In place: OpenMesh's meshes copy, they do not move.
void repair_mesh(TriMesh& mesh, bool merge_vertices, RepairReport& report);

/// The smooth patches: region growing over edges whose dihedral angle is at
/// most `max_angle_deg`. Returns the 1-based patch of every face (by face
/// index), patches numbered in the order of their first face.
std::vector<int32_t> grow_patches(const TriMesh& mesh, double max_angle_deg,
                                  int32_t& patch_count);

/// Fits plane, sphere, cylinder or cone to the vertices of `faces`
/// (surface_fit.cpp). Returns kMesh when none fits within tolerance.
/// `normal_sign` of the result makes fitted normals outward.
struct PatchFit {
  SurfaceType type = SurfaceType::kMesh;
  SurfaceFit fit;
  double sign = 1;  ///< multiplies the geometric normal to point outward
};
PatchFit fit_patch(const TriMesh& mesh, const std::vector<int>& faces,
                   double part_size, const MeshParams& params);
/// The outward normal of a fitted surface at `p` (near the surface), and
/// the foot of `p` on it.
Vec3 fit_normal(const PatchFit& f, const Vec3& p);
Vec3 fit_project(const PatchFit& f, const Vec3& p);

/// Builds PartData from the patched mesh (mesh_part.cpp): tagged mesh,
/// faces with fits and samples, deflection, then the graph (patch_graph.cpp).
PartData build_part(const TriMesh& mesh, const std::vector<int32_t>& patch,
                    int32_t patch_count, const LoadParams& load,
                    const MeshParams& params);

/// The patch adjacency graph: one arc per chain of mesh edges between two
/// patches, cut at vertices where three or more patches meet, with the
/// convexity of the dihedral angles along it; corner vertices become
/// PartData::vertex_points.
void build_patch_graph(const TriMesh& mesh, const std::vector<int32_t>& patch,
                       const std::vector<PatchFit>& fits,
                       const LoadParams& load, PartData& part);

}  // namespace demold::mesh_detail
