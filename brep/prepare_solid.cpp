// prepare_solid: chains the stages that turn one OCCT solid into PartData
// (tessellate, face data, samples, face graph) and times them.
#include <BRepTools.hxx>
#include <TopoDS_Shape.hxx>
#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "brep/prepare.hpp"
#include "brep/stages.hpp"
#include "demold/stage.hpp"

namespace demold {

using brep_detail::FaceMesh;
using brep_detail::SolidTopology;
using brep_detail::Stopwatch;

namespace {

/// Signed volume enclosed by the mesh (divergence theorem): positive when
/// the triangles are wound outwards.
double signed_volume(const TaggedMesh& mesh) {
  double six_volume = 0;
  for (const auto& t : mesh.triangles)
    six_volume += dot(mesh.vertices[t[0]],
                      cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return six_volume / 6;
}

/// Empty PartData with one FaceData per face of `topology`.
PartData empty_part(const SolidTopology& topology, int32_t solid_index) {
  PartData part;
  part.solid_index = solid_index;
  part.faces.resize(topology.faces.Extent());
  for (size_t i = 0; i < part.faces.size(); ++i)
    part.faces[i].id = static_cast<FaceId>(i + 1);
  return part;
}

}  // namespace

PartData prepare_solid(const TopoDS_Shape& solid, int32_t solid_index,
                       const LoadParams& params, LoadTimings* timings) {
  if (solid.IsNull())
    throw Error(ErrorKind::kInvalidShape, "the solid is a null shape");
  TopoDS_Shape shape = solid;
  auto topology = std::make_unique<SolidTopology>(shape);
  if (topology->faces.Extent() == 0)
    throw Error(ErrorKind::kInvalidShape, "the solid has no face");

  enter_stage(Stage::kTessellate);
  Stopwatch tessellate_watch;
  // A triangulation read with the shape (BREP files carry one) would have
  // its own deflection and maybe no UV nodes: mesh afresh.
  BRepTools::Clean(shape);
  PartData part = empty_part(*topology, solid_index);
  std::vector<FaceMesh> meshes =
      brep_detail::tessellate(shape, *topology, params, part);
  // ShapeFix orients shells, but an unhealed or invalid solid may be inside
  // out. When every face is meshed the mesh volume tells reliably; then the
  // solid is reversed and (re-using the triangulation) meshed again.
  const size_t meshed = std::count_if(
      meshes.begin(), meshes.end(),
      [](const FaceMesh& m) { return !m.triangulation.IsNull(); });
  if (meshed == meshes.size() && signed_volume(part.mesh) < 0) {
    shape.Reverse();
    topology = std::make_unique<SolidTopology>(shape);
    std::vector<std::string> warnings = std::move(part.warnings);
    part = empty_part(*topology, solid_index);
    part.warnings = std::move(warnings);
    part.warnings.push_back(
        "the solid is inside out (negative volume); it was reversed");
    meshes = brep_detail::tessellate(shape, *topology, params, part);
  }
  if (timings) timings->tessellate += tessellate_watch.ms();

  enter_stage(Stage::kSample);
  Stopwatch sample_watch;
  const brep_detail::SurfaceList surfaces =
      brep_detail::make_surfaces(*topology);
  brep_detail::compute_face_data(*topology, meshes, surfaces, part);
  brep_detail::compute_face_samples(*topology, meshes, surfaces, params, part);
  if (timings) timings->sample += sample_watch.ms();

  enter_stage(Stage::kGraph);
  Stopwatch graph_watch;
  part.graph =
      brep_detail::build_face_graph(*topology, surfaces, params, part.warnings);
  part.vertex_points = brep_detail::vertex_points(*topology);
  if (timings) timings->graph += graph_watch.ms();
  auto owner = std::make_shared<BrepSolid>();
  owner->shape = shape;
  part.solid = std::move(owner);
  return part;
}

const TopoDS_Shape& brep_shape(const PartData& part) {
  if (!part.solid)
    throw std::invalid_argument("this PartData has no B-rep solid behind it");
  return part.solid->shape;
}

}  // namespace demold
