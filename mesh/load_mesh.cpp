// load_mesh, the mesh layer's entry point: read and repair with OpenMesh,
// reject a mesh that bounds no volume, grow patches, build PartData.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "demold/error.hpp"
#include "demold/file_format.hpp"
#include "mesh/mesh_detail.hpp"

namespace demold {
namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now() - t)
      .count();
}

std::string percent(double share) {
  std::ostringstream o;
  o.precision(3);
  o << 100 * share << " %";
  return o.str();
}

/// The repairs and defects worth telling the user, one line each.
std::vector<std::string> repair_warnings(const mesh_detail::RepairReport& r) {
  std::vector<std::string> out;
  auto n = [](size_t k) { return std::to_string(k); };
  if (r.merged_vertices)
    out.push_back("merged " + n(r.merged_vertices) + " duplicate vertices");
  if (r.dropped_degenerate)
    out.push_back("dropped " + n(r.dropped_degenerate) +
                  " degenerate triangles (a repeated corner)");
  if (r.dropped_duplicate)
    out.push_back("dropped " + n(r.dropped_duplicate) + " repeated triangles");
  if (r.flipped_triangles)
    out.push_back("flipped normals: " + n(r.flipped_triangles) +
                  " triangles wound against their neighbours, reoriented");
  if (r.inverted_components)
    out.push_back("flipped normals: " + n(r.inverted_components) +
                  " closed shells faced inwards, turned outward");
  if (r.nonmanifold_edges || r.nonmanifold_triangles)
    out.push_back("non-manifold: " + n(r.nonmanifold_edges) +
                  " edges shared by more than two triangles, " +
                  n(r.nonmanifold_triangles) +
                  " triangles detached from their neighbours");
  if (r.hole_loops)
    out.push_back("holes: " + n(r.hole_loops) + " boundary loops (" +
                  percent(r.area > 0 ? r.hole_area / r.area : 0) +
                  " of the area missing)");
  return out;
}

}  // namespace

bool is_mesh_path(const std::string& path) {
  return is_mesh_format(file_format_of(path));
}

LoadResult load_mesh(const std::string& path, const LoadParams& load,
                     const MeshParams& params) {
  using namespace mesh_detail;
  LoadResult result;
  const auto read_start = std::chrono::steady_clock::now();
  TriMesh mesh;
  read_with_openmesh(path, result.format, mesh);
  result.timings.read = ms_since(read_start);

  const auto repair_start = std::chrono::steady_clock::now();
  RepairReport report;
  repair_mesh(mesh, result.format != "stl", report);
  result.timings.heal = ms_since(repair_start);
  const std::string where = "'" + path + "': ";
  if (mesh.n_faces() == 0)
    throw Error(ErrorKind::kNoSolid, where + "the mesh holds no triangles");
  BBox box;
  for (auto v : mesh.vertices()) box.add(to_vec3(mesh.point(v)));
  const double size = box.diagonal();
  if (report.area > 0 &&
      report.hole_area > params.max_hole_area_share * report.area)
    throw Error(ErrorKind::kNoSolid,
                where + "the mesh is open (" +
                    std::to_string(report.hole_loops) + " boundary loops, " +
                    percent(report.hole_area / report.area) +
                    " of its area missing): it bounds no volume");
  if (!(std::abs(report.volume) > 1e-9 * size * size * size))
    throw Error(ErrorKind::kNoSolid, where + "the mesh bounds no volume");
  std::vector<std::string> warnings = repair_warnings(report);

  const auto patch_start = std::chrono::steady_clock::now();
  int32_t patch_count = 0;
  const std::vector<int32_t> patch =
      grow_patches(mesh, params.patch_angle_deg, patch_count);
  result.timings.tessellate = ms_since(patch_start);
  const auto part_start = std::chrono::steady_clock::now();
  PartData part = build_part(mesh, patch, patch_count, load, params);
  result.timings.sample = ms_since(part_start);
  part.warnings = warnings;
  for (const std::string& w : warnings)
    result.warnings.push_back("solid 1: " + w);
  result.solids.push_back(std::move(part));
  return result;
}

}  // namespace demold
