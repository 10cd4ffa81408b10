// Tessellation of one solid with BRepMesh into a TaggedMesh: one block of
// vertices and triangles per face, in face-id order, each triangle tagged
// with its face id and wound so that its normal points out of the material.
// The per-face triangulations are kept (FaceMesh) so that later stages can go
// from a mesh triangle back to the surface's UV space.
#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Poly_Triangle.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopoDS.hxx>
#include <cmath>
#include <gp_Trsf.hxx>
#include <string>
#include <utility>
#include <vector>

#include "brep/stages.hpp"

namespace demold {
namespace brep_detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// UV of every node of `triangulation`. BRepMesh always stores them; a
/// triangulation that came from elsewhere without them gets them by
/// projecting its nodes on the face's surface.
std::vector<gp_Pnt2d> node_uvs(const TopoDS_Face& face,
                               const Poly_Triangulation& triangulation,
                               const TopLoc_Location& location) {
  const int count = triangulation.NbNodes();
  std::vector<gp_Pnt2d> uv(count);
  if (triangulation.HasUVNodes()) {
    for (int i = 1; i <= count; ++i) uv[i - 1] = triangulation.UVNode(i);
    return uv;
  }
  ShapeAnalysis_Surface surface(BRep_Tool::Surface(face));
  const double tolerance = BRep_Tool::Tolerance(face);
  for (int i = 1; i <= count; ++i) {
    gp_Pnt p = triangulation.Node(i);
    if (!location.IsIdentity()) p.Transform(location.Transformation());
    uv[i - 1] = surface.ValueOfUV(p, tolerance);
  }
  return uv;
}

/// Linear deflection for a solid of that bounding-box diagonal. Nonsense
/// parameters fall back to the defaults rather than making BRepMesh loop
/// (zero deflection) or refuse.
double deflection_for_diagonal(double diagonal, const LoadParams& params) {
  const double relative = std::isfinite(params.relative_deflection) &&
                                  params.relative_deflection > 0
                              ? params.relative_deflection
                              : LoadParams{}.relative_deflection;
  // A degenerate box: a micrometre.
  if (!(std::isfinite(diagonal) && diagonal > 0)) return 1e-3;
  return relative * diagonal;
}

/// Runs BRepMesh on `solid` (not in parallel: OCCT is used from one thread).
void mesh_solid(const TopoDS_Shape& solid, double deflection,
                const LoadParams& params, std::vector<std::string>& warnings) {
  const double degrees = std::isfinite(params.angular_deflection_deg) &&
                                 params.angular_deflection_deg > 0
                             ? params.angular_deflection_deg
                             : LoadParams{}.angular_deflection_deg;
  const double angle = degrees * kPi / 180.0;
  try {
    BRepMesh_IncrementalMesh mesher(solid, deflection, /*isRelative=*/false,
                                    angle, /*isInParallel=*/false);
  } catch (const Standard_Failure& failure) {
    // Faces meshed before the failure keep their triangulation; the others
    // are reported one by one by tessellate.
    warnings.push_back(std::string("meshing failed: ") +
                       failure.GetMessageString());
  }
}

/// Bounding box of the nodes of every face's triangulation: within the
/// deflection of the exact box, since the nodes lie on the surfaces.
BBox triangulation_bbox(const SolidTopology& topology) {
  BBox box;
  for (FaceId id = 1; id <= topology.faces.Extent(); ++id) {
    TopLoc_Location location;
    const Handle(Poly_Triangulation)& triangulation =
        BRep_Tool::Triangulation(topology.face(id), location);
    if (triangulation.IsNull()) continue;
    const gp_Trsf transform = location.Transformation();
    for (int i = 1; i <= triangulation->NbNodes(); ++i)
      box.add(to_vec3(triangulation->Node(i).Transformed(transform).XYZ()));
  }
  return box;
}

}  // namespace

double deflection_for(const TopoDS_Shape& solid, const LoadParams& params) {
  Bnd_Box box;
  BRepBndLib::Add(solid, box, /*useTriangulation=*/false);
  const double diagonal = box.IsVoid() ? 0.0 : std::sqrt(box.SquareExtent());
  return deflection_for_diagonal(diagonal, params);
}

std::vector<FaceMesh> tessellate(const TopoDS_Shape& solid,
                                 const SolidTopology& topology,
                                 const LoadParams& params, PartData& part) {
  // BRepBndLib::Add is fast but loose: it bounds B-spline poles and
  // tolerances, twice the true size on some real parts, while the exact box
  // (AddOptimal) costs more than the meshing. So mesh with the loose box's
  // deflection, which is too coarse at worst, and mesh again, finer, when
  // the mesh shows the part to be clearly smaller.
  part.deflection = deflection_for(solid, params);
  mesh_solid(solid, part.deflection, params, part.warnings);
  const double diagonal = triangulation_bbox(topology).diagonal();
  const double tight = deflection_for_diagonal(diagonal, params);
  if (diagonal > 0 && tight < 0.9 * part.deflection) {
    BRepTools::Clean(solid);
    part.deflection = tight;
    mesh_solid(solid, part.deflection, params, part.warnings);
  }

  TaggedMesh& mesh = part.mesh;
  std::vector<FaceMesh> meshes(topology.faces.Extent());
  {
    // One allocation per array: growing them would touch (and, on a fresh
    // heap, page-fault) twice the memory.
    size_t nodes = 0, triangles = 0;
    for (FaceId id = 1; id <= topology.faces.Extent(); ++id) {
      TopLoc_Location location;
      const Handle(Poly_Triangulation)& triangulation =
          BRep_Tool::Triangulation(topology.face(id), location);
      if (triangulation.IsNull()) continue;
      nodes += triangulation->NbNodes();
      triangles += triangulation->NbTriangles();
    }
    mesh.vertices.reserve(mesh.vertices.size() + nodes);
    mesh.triangles.reserve(mesh.triangles.size() + triangles);
    mesh.triangle_face.reserve(mesh.triangle_face.size() + triangles);
  }
  for (FaceId id = 1; id <= topology.faces.Extent(); ++id) {
    const TopoDS_Face face = topology.face(id);
    FaceMesh& face_mesh = meshes[id - 1];
    FaceData& data = part.faces[id - 1];
    TopLoc_Location location;
    const Handle(Poly_Triangulation)& triangulation =
        BRep_Tool::Triangulation(face, location);
    // compute_face_data names the faces that failed, with their areas.
    if (triangulation.IsNull() || triangulation->NbTriangles() == 0) continue;
    try {
      face_mesh.uv = node_uvs(face, *triangulation, location);
    } catch (const Standard_Failure&) {
      continue;  // without UV the face is as good as unmeshed
    }
    face_mesh.triangulation = triangulation;
    face_mesh.location = location;
    face_mesh.flipped =
        (face.Orientation() == TopAbs_REVERSED) != is_mirror(location);
    face_mesh.first_vertex = static_cast<uint32_t>(mesh.vertices.size());
    face_mesh.first_triangle = static_cast<uint32_t>(mesh.triangles.size());

    const bool moved = !location.IsIdentity();
    const gp_Trsf transform = location.Transformation();
    for (int i = 1; i <= triangulation->NbNodes(); ++i) {
      gp_Pnt p = triangulation->Node(i);
      if (moved) p.Transform(transform);
      const Vec3 v = to_vec3(p.XYZ());
      mesh.vertices.push_back(v);
      data.bbox.add(v);
    }
    const uint32_t base = face_mesh.first_vertex - 1;  // nodes are 1-based
    data.triangles.reserve(triangulation->NbTriangles());
    for (int j = 1; j <= triangulation->NbTriangles(); ++j) {
      int a, b, c;
      triangulation->Triangle(j).Get(a, b, c);
      if (face_mesh.flipped) std::swap(b, c);
      data.triangles.push_back(static_cast<uint32_t>(mesh.triangles.size()));
      mesh.triangles.push_back({base + a, base + b, base + c});
      mesh.triangle_face.push_back(id);
    }
    part.bbox.add(data.bbox.lo);
    part.bbox.add(data.bbox.hi);
  }
  return meshes;
}

}  // namespace brep_detail
}  // namespace demold
