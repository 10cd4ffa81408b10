// --mesh-out: every solid's tagged mesh in one file, with the classes and
// features of each triangle's face as integer face properties.
#include "demold/mesh.hpp"
#include "demold/visual.hpp"

namespace demold {

void write_mesh_out(const AnalysisReport& report, const std::string& path) {
  TaggedMesh all;
  TriangleProperties props;
  std::vector<int>&solid = props["solid"], &element = props["element"],
  &shown = props["shown_as"], &access = props["access"],
  &orientation = props["orientation"], &feature = props["feature_id"];
  for (const SolidReport& s : report.solids) {
    const TaggedMesh& m = s.part.mesh;
    const uint32_t base = static_cast<uint32_t>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), m.vertices.begin(),
                        m.vertices.end());
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& tr = m.triangles[t];
      all.triangles.push_back({tr[0] + base, tr[1] + base, tr[2] + base});
      const FaceId f = m.triangle_face[t];
      all.triangle_face.push_back(f);
      solid.push_back(s.part.solid_index);
      const bool known =
          f >= 1 && f <= static_cast<FaceId>(s.access.faces.size());
      const FaceAccess* fa = known ? &s.access.faces[f - 1] : nullptr;
      element.push_back(static_cast<int>(fa ? fa->element : Element::kUnknown));
      shown.push_back(
          static_cast<int>(fa ? display_element(s, f) : Element::kUnknown));
      access.push_back(static_cast<int>(fa ? fa->access : Access::kUnknown));
      orientation.push_back(
          static_cast<int>(fa ? fa->orientation : Orientation::kUnknown));
      feature.push_back(
          f >= 1 && f <= static_cast<FaceId>(s.features.face_feature.size())
              ? s.features.face_feature[f - 1]
              : 0);
    }
  }
  write_tagged_mesh(path, all, props);
}

}  // namespace demold
