// The mesh layer's public API (mesh/): STL, OBJ, PLY and OFF files read with
// OpenMesh into the same plain PartData the brep layer builds, so that fast
// classification and feature recognition run on meshes unchanged. OpenMesh
// hides behind it (docs/design/meshes.md).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "demold/brep.hpp"
#include "demold/part.hpp"

namespace demold {

/// How a mesh becomes faces.
struct MeshParams {
  /// Two neighbouring triangles whose normals differ by at most this angle
  /// lie in one smooth patch (one face of the part). Degrees. Default 20:
  /// above the angular step of a CAD tessellation (BRepMesh's default angular
  /// deflection is 20 degrees between a facet and the surface, about half that
  /// between neighbouring facets), below the sharp edges of molded parts.
  double patch_angle_deg = 20.0;
  /// A patch fits a cylinder, cone or sphere when no vertex lies farther
  /// from it than this fraction of the patch's bounding-box diagonal (and
  /// than fit_floor_relative of the part's). Default 1e-4: a CAD
  /// tessellation's vertices lie on the surface, and a looser tolerance takes
  /// a short band of a cylinder for a sphere.
  double fit_tolerance_relative = 1e-4;
  /// A patch is a plane when no vertex lies farther from it than this
  /// fraction of the part's diagonal. Default 1e-6 (the rounding of single
  /// precision STL coordinates): rays start 1e-5 of the diagonal off planar
  /// faces (AccessParams::planar_offset_relative), which must clear it.
  double plane_tolerance_relative = 1e-6;
  /// Tolerances never below this fraction of the part's diagonal.
  /// Default 1e-6.
  double fit_floor_relative = 1e-6;
  /// The holes of an open mesh may miss at most this share of its area (the
  /// area that would close each boundary loop, over the mesh's area) for the
  /// mesh to count as bounding a volume (with a warning). Default 0.01.
  double max_hole_area_share = 0.01;
};

/// Whether `path` names a mesh by its extension: .stl, .obj, .ply, .off
/// (any case).
bool is_mesh_path(const std::string& path);

/// Reads a mesh file with OpenMesh, repairs what is safe (exact duplicate
/// vertices merged, degenerate and duplicate triangles dropped, orientation
/// made consistent and outward), splits it into smooth patches with fitted
/// surfaces and builds one PartData (solid 1): tagged mesh, samples with
/// normals, patch graph with convexity. Lengths are taken as millimetres.
/// Non-manifold edges, holes and flipped normals become warnings.
/// `load` gives the sampling parameters (samples_per_solid, wire insets,
/// tangent_angle_deg) and relative_deflection (the nominal deflection of a
/// mesh with no curved patch). Throws demold::Error: kUnreadableFile (missing
/// or unparsable), kNoSolid (no triangles, or a mesh that bounds no volume).
LoadResult load_mesh(const std::string& path, const LoadParams& load = {},
                     const MeshParams& mesh = {});

/// One triangle property of a tagged mesh export: its name and a value per
/// triangle of the exported mesh.
using TriangleProperties = std::map<std::string, std::vector<int>>;

/// Writes `mesh` to `path` (.ply: binary PLY with the properties as face
/// properties; .om: OpenMesh's format, the properties persistent), with a
/// face property "face_id" (TaggedMesh::triangle_face) and every entry of
/// `properties` (each as long as the mesh's triangle count). Throws
/// Error(kBadOption) for another extension or a file that cannot be
/// written.
void write_tagged_mesh(const std::string& path, const TaggedMesh& mesh,
                       const TriangleProperties& properties);

}  // namespace demold
