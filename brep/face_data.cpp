// Per-face facts the analysis needs besides the mesh: the kind of surface,
// its exact area, and the exact outward normal of the surface under every
// mesh triangle (the facet normal is only an approximation on curved faces).
#include <GeomAbs_SurfaceType.hxx>
#include <Standard_Failure.hxx>
#include <cmath>
#include <cstdio>
#include <string>

#include "brep/stages.hpp"

namespace demold {
namespace brep_detail {
namespace {

SurfaceType surface_type(GeomAbs_SurfaceType type) {
  switch (type) {
    case GeomAbs_Plane:
      return SurfaceType::kPlane;
    case GeomAbs_Cylinder:
      return SurfaceType::kCylinder;
    case GeomAbs_Cone:
      return SurfaceType::kCone;
    case GeomAbs_Sphere:
      return SurfaceType::kSphere;
    case GeomAbs_Torus:
      return SurfaceType::kTorus;
    case GeomAbs_BezierSurface:
      return SurfaceType::kBezier;
    case GeomAbs_BSplineSurface:
      return SurfaceType::kBSpline;
    case GeomAbs_SurfaceOfRevolution:
      return SurfaceType::kRevolution;
    case GeomAbs_SurfaceOfExtrusion:
      return SurfaceType::kExtrusion;
    case GeomAbs_OffsetSurface:
      return SurfaceType::kOffset;
    default:
      return SurfaceType::kOther;
  }
}

}  // namespace

void compute_face_data(const SolidTopology& topology,
                       const std::vector<FaceMesh>& meshes,
                       const SurfaceList& surfaces, PartData& part) {
  const TaggedMesh& mesh = part.mesh;
  for (FaceId id = 1; id <= topology.faces.Extent(); ++id) {
    FaceData& data = part.faces[id - 1];
    const OutwardSurface& surface = *surfaces[id - 1];
    const FaceMesh& face_mesh = meshes[id - 1];
    data.surface = surface_type(surface.adaptor().GetType());

    std::string note;
    data.area = face_area(topology.face(id), face_mesh, surface, mesh, note);
    if (!note.empty())
      part.warnings.push_back("face " + std::to_string(id) + ": " + note);
    double mesh_area = 0;
    for (uint32_t t : data.triangles) mesh_area += mesh.triangle_area(t);
    // A mesh that ignores a hole (seen on real parts), or whose chords cut
    // far across a thin face, carries samples where there is no face. Below
    // a deflection-sized square the difference is noise.
    const double difference = std::abs(mesh_area - data.area);
    if (!data.triangles.empty() && difference > 0.05 * data.area &&
        difference > part.deflection * part.deflection) {
      char areas[64];
      std::snprintf(areas, sizeof areas, "%.4g mm^2 but the face has %.4g",
                    mesh_area, data.area);
      part.warnings.push_back("face " + std::to_string(id) +
                              ": the mesh covers " + areas +
                              " mm^2 (coarse or faulty mesh)");
    }
    if (face_mesh.triangulation.IsNull()) {
      char area[32];
      std::snprintf(area, sizeof area, "%.3g", data.area);
      part.warnings.push_back("face " + std::to_string(id) +
                              ": meshing failed (" +
                              surface_type_name(data.surface) + ", " + area +
                              " mm^2), the face has no triangles and no "
                              "samples");
    }

    data.triangle_normals.resize(data.triangles.size());
    for (size_t j = 0; j < data.triangles.size(); ++j) {
      const uint32_t t = data.triangles[j];
      const auto& corners = mesh.triangles[t];
      double u = 0, v = 0;
      for (uint32_t corner : corners) {
        const gp_Pnt2d& uv = face_mesh.uv[corner - face_mesh.first_vertex];
        u += uv.X();
        v += uv.Y();
      }
      Vec3 point, normal;
      if (!surface.evaluate(u / 3, v / 3, point, normal))
        normal = mesh.triangle_normal(t);  // e.g. the triangle at an apex
      data.triangle_normals[j] = normal;
    }
  }
}

}  // namespace brep_detail
}  // namespace demold
