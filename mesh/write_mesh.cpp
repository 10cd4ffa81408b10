// The tagged mesh export (--mesh-out): OpenMesh's writers with integer face
// properties, so that any OpenMesh or PLY tool reads the faces, classes and
// features back.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "demold/error.hpp"
#include "demold/mesh.hpp"

namespace demold {

void write_tagged_mesh(const std::string& path, const TaggedMesh& tagged,
                       const TriangleProperties& properties) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".ply" && ext != ".om")
    throw Error(
        ErrorKind::kBadParameter,
        "--mesh-out '" + path + "': the tagged mesh is written as .ply or .om");
  using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;
  Mesh mesh;
  for (const Vec3& p : tagged.vertices)
    mesh.add_vertex(Mesh::Point(static_cast<float>(p.x),
                                static_cast<float>(p.y),
                                static_cast<float>(p.z)));
  // Triangles OpenMesh refuses (faces share no vertices, so only a
  // degenerate one) go on copies of their corners, keeping the order.
  for (const auto& t : tagged.triangles) {
    auto f = mesh.add_face(mesh.vertex_handle(t[0]), mesh.vertex_handle(t[1]),
                           mesh.vertex_handle(t[2]));
    if (f.is_valid()) continue;
    Mesh::VertexHandle copy[3];
    for (int k = 0; k < 3; ++k) {
      // A copy: add_vertex may move the points point() refers to.
      const Mesh::Point p = mesh.point(mesh.vertex_handle(t[k]));
      copy[k] = mesh.add_vertex(p);
    }
    f = mesh.add_face(copy[0], copy[1], copy[2]);
    if (!f.is_valid())
      throw Error(ErrorKind::kInternal, "--mesh-out: cannot add a triangle");
  }
  std::vector<std::pair<std::string, const std::vector<int>*>> all = {
      {"face_id", nullptr}};
  for (const auto& [name, values] : properties) all.push_back({name, &values});
  for (const auto& [name, values] : all) {
    OpenMesh::FPropHandleT<int> prop;
    mesh.add_property(prop, name);
    mesh.property(prop).set_persistent(true);
    for (auto f : mesh.faces()) {
      const size_t i = static_cast<size_t>(f.idx());
      int value = 0;
      if (!values)
        value = i < tagged.triangle_face.size() ? tagged.triangle_face[i] : 0;
      else if (i < values->size())
        value = (*values)[i];
      mesh.property(prop, f) = value;
    }
  }
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Custom;
  options += OpenMesh::IO::Options::Binary;
  if (!OpenMesh::IO::write_mesh(mesh, path, options))
    throw Error(ErrorKind::kWriteFailed,
                "--mesh-out: cannot write '" + path + "'");
}

}  // namespace demold
