// PartData from a patched mesh: the tagged mesh (each patch on its own
// vertices, as the brep layer gives each face), one FaceData per patch with
// its fitted surface, and the samples the rays probe. Samples follow the brep
// layer's rules (brep/face_samples.cpp): interior samples spread by area
// (systematic over cumulative triangle areas, R2 sequence inside a
// triangle), and samples just inside the outer boundary with deeper twins.
// On a fitted patch the fitted surface stands for the exact one: samples are
// projected on it and take its normal, as B-rep samples lie on the exact
// surface.
#include <algorithm>
#include <cmath>
#include <map>

#include "demold/sampling.hpp"
#include "mesh/mesh_detail.hpp"

namespace demold::mesh_detail {
namespace {

/// A sample at `p` on a triangle whose facet normal is `facet`.
FaceSample sample_at(const PatchFit& fit, const Vec3& p, const Vec3& facet,
                     uint32_t triangle) {
  FaceSample s;
  s.triangle = triangle;
  s.point = p;
  s.normal = facet;
  if (fit.type != SurfaceType::kMesh) {
    const Vec3 n = fit_normal(fit, p);
    if (norm(n) > 0.5) {
      s.point = fit_project(fit, p);
      s.normal = n;
    }
  }
  return s;
}

void add_interior_samples(const TaggedMesh& mesh, const FaceData& face,
                          const PatchFit& fit, int count,
                          std::vector<FaceSample>& out) {
  const size_t n = face.triangles.size();
  if (n == 0 || count <= 0) return;
  std::vector<double> cumulative(n);
  double total = 0;
  for (size_t j = 0; j < n; ++j) {
    total += mesh.triangle_area(face.triangles[j]);
    cumulative[j] = total;
  }
  if (!(total > 0)) {
    for (size_t j = 0; j < n; ++j) cumulative[j] = static_cast<double>(j + 1);
    total = static_cast<double>(n);
  }
  size_t j = 0;
  for (int k = 0; k < count; ++k) {
    const double target = (k + 0.5) / count * total;
    while (j + 1 < n && cumulative[j] < target) ++j;
    const uint32_t t = face.triangles[j];
    const auto& c = mesh.triangles[t];
    const std::array<double, 3> w = r2_barycentric(k);
    const Vec3 p = w[0] * mesh.vertices[c[0]] + w[1] * mesh.vertices[c[1]] +
                   w[2] * mesh.vertices[c[2]];
    FaceSample sample = sample_at(fit, p, mesh.triangle_normal(t), t);
    sample.weight = face.area / count;
    out.push_back(sample);
  }
}

/// A piece of a patch's boundary: from a to b, c the third corner of the
/// triangle on it.
struct Segment {
  Vec3 a, b, c;
  uint32_t triangle;
  double length;
};

/// The boundary loops of a patch (its halfedges whose opposite lies in
/// another patch or nowhere), each in order.
std::vector<std::vector<TriMesh::HalfedgeHandle>> patch_loops(
    const TriMesh& mesh, const std::vector<int32_t>& patch,
    const std::vector<int>& faces, int32_t id) {
  auto outside = [&](TriMesh::HalfedgeHandle h) {
    const auto g = mesh.opposite_face_handle(h);
    return !g.is_valid() || patch[g.idx()] != id;
  };
  std::multimap<int, TriMesh::HalfedgeHandle> from;
  for (int fi : faces)
    for (auto h : mesh.fh_range(mesh.face_handle(fi)))
      if (outside(h)) from.emplace(mesh.from_vertex_handle(h).idx(), h);
  std::vector<std::vector<TriMesh::HalfedgeHandle>> loops;
  while (!from.empty()) {
    auto it = from.begin();
    const int start = it->first;
    std::vector<TriMesh::HalfedgeHandle> loop;
    while (it != from.end()) {
      const auto h = it->second;
      from.erase(it);
      loop.push_back(h);
      const int next = mesh.to_vertex_handle(h).idx();
      if (next == start) break;
      it = from.find(next);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

/// Wire samples (and twins) along the outer boundary: for a plane the loop
/// enclosing the most area (its holes are inner wires), for a curved patch
/// every loop (a cylinder's outer wire holds both its circles).
void add_wire_samples(const TriMesh& trimesh, const TaggedMesh& mesh,
                      const std::vector<int32_t>& patch,
                      const std::vector<uint32_t>& tagged_of,
                      const std::vector<int>& faces, const PatchFit& fit,
                      const LoadParams& params, double size, FaceData& face) {
  auto loops = patch_loops(trimesh, patch, faces, face.id);
  if (loops.empty()) return;
  auto P = [&](TriMesh::VertexHandle v) { return to_vec3(trimesh.point(v)); };
  if (fit.type == SurfaceType::kPlane && loops.size() > 1) {
    size_t best = 0;
    double best_area = -1;
    for (size_t i = 0; i < loops.size(); ++i) {
      Vec3 av;
      for (auto h : loops[i])
        av += cross(P(trimesh.from_vertex_handle(h)),
                    P(trimesh.to_vertex_handle(h)));
      if (norm(av) > best_area) {
        best_area = norm(av);
        best = i;
      }
    }
    loops = {loops[best]};
  }
  std::vector<Segment> segments;
  for (const auto& loop : loops)
    for (auto h : loop) {
      Segment s;
      s.a = P(trimesh.from_vertex_handle(h));
      s.b = P(trimesh.to_vertex_handle(h));
      s.c = P(trimesh.to_vertex_handle(trimesh.next_halfedge_handle(h)));
      s.triangle = tagged_of[trimesh.face_handle(h).idx()];
      s.length = norm(s.b - s.a);
      if (s.length > 0) segments.push_back(s);
    }
  double total = 0;
  for (const Segment& s : segments) total += s.length;
  face.outer_wire_length = total;
  const int count =
      std::max(params.min_wire_samples, params.wire_samples_per_face);
  if (segments.empty() || !(total > 0)) return;
  const double inset = params.wire_inset_relative * size;
  const double strip_inset = params.strip_inset_relative * size;
  size_t i = 0;
  double start = 0;
  for (int k = 0; k < count; ++k) {
    const double target = (k + 0.5) / count * total;
    while (i + 1 < segments.size() && start + segments[i].length < target)
      start += segments[i++].length;
    const Segment& s = segments[i];
    const double along = std::clamp((target - start) / s.length, 0.0, 1.0);
    const Vec3 on_wire = s.a + along * (s.b - s.a);
    const double to_third = norm(s.c - on_wire);
    if (!(to_third > 0)) continue;
    const Vec3 facet = mesh.triangle_normal(s.triangle);
    auto at = [&](double depth) {
      FaceSample sample =
          sample_at(fit, on_wire + (depth / to_third) * (s.c - on_wire), facet,
                    s.triangle);
      sample.inset = depth;
      return sample;
    };
    FaceSample sample = at(std::min(inset, 0.25 * to_third));
    sample.on_outer_wire = true;
    face.samples.push_back(sample);
    const double deep = std::min(strip_inset, 0.75 * to_third);
    if (deep >= 3 * sample.inset) {
      FaceSample twin = at(deep);
      twin.strip_twin = true;
      face.samples.push_back(twin);
    }
  }
}

}  // namespace

PartData build_part(const TriMesh& trimesh, const std::vector<int32_t>& patch,
                    int32_t patch_count, const LoadParams& load,
                    const MeshParams& params) {
  PartData part;
  part.solid_index = 1;
  for (auto v : trimesh.vertices()) part.bbox.add(to_vec3(trimesh.point(v)));
  const double size = part.scale();
  std::vector<std::vector<int>> faces_of(patch_count + 1);
  for (auto f : trimesh.faces()) faces_of[patch[f.idx()]].push_back(f.idx());

  std::vector<PatchFit> fits(patch_count);
  for (int32_t p = 1; p <= patch_count; ++p)
    fits[p - 1] = fit_patch(trimesh, faces_of[p], size, params);

  // Each patch on its own copies of its vertices (TaggedMesh's contract).
  TaggedMesh& mesh = part.mesh;
  mesh.vertices.reserve(trimesh.n_vertices() + trimesh.n_vertices() / 8);
  mesh.triangles.reserve(trimesh.n_faces());
  mesh.triangle_face.reserve(trimesh.n_faces());
  std::vector<uint32_t> tagged_of(trimesh.n_faces(), 0);
  std::vector<int32_t> stamp(trimesh.n_vertices(), 0);
  std::vector<uint32_t> local(trimesh.n_vertices(), 0);
  part.faces.resize(patch_count);
  double sagitta = 0;
  bool curved = false;
  for (int32_t p = 1; p <= patch_count; ++p) {
    FaceData& face = part.faces[p - 1];
    const PatchFit& fit = fits[p - 1];
    face.id = p;
    face.surface = fit.type;
    face.fitted = fit.type != SurfaceType::kMesh;
    face.fit = fit.fit;
    face.triangles.reserve(faces_of[p].size());
    face.triangle_normals.reserve(faces_of[p].size());
    for (int fi : faces_of[p]) {
      std::array<uint32_t, 3> tri{};
      int k = 0;
      for (auto v : trimesh.fv_range(trimesh.face_handle(fi))) {
        if (stamp[v.idx()] != p) {
          stamp[v.idx()] = p;
          local[v.idx()] = static_cast<uint32_t>(mesh.vertices.size());
          mesh.vertices.push_back(to_vec3(trimesh.point(v)));
        }
        if (k < 3) tri[k++] = local[v.idx()];
      }
      const uint32_t t = static_cast<uint32_t>(mesh.triangles.size());
      tagged_of[fi] = t;
      mesh.triangles.push_back(tri);
      mesh.triangle_face.push_back(p);
      face.triangles.push_back(t);
      face.area += mesh.triangle_area(t);
      for (uint32_t c : tri) face.bbox.add(mesh.vertices[c]);
      const Vec3 centroid = mesh.triangle_centroid(t);
      Vec3 n = face.fitted ? fit_normal(fit, centroid) : Vec3{};
      if (norm(n) < 0.5) n = mesh.triangle_normal(t);
      face.triangle_normals.push_back(n);
      if (face.fitted && fit.type != SurfaceType::kPlane) {
        curved = true;
        sagitta =
            std::max(sagitta, norm(fit_project(fit, centroid) - centroid));
      }
    }
  }
  // The deflection is the chordal error of the curved patches; a mesh of
  // planes has none, and takes the nominal deflection a B-rep part of its
  // size would have.
  part.deflection =
      curved ? std::max(sagitta, 1e-6 * size) : load.relative_deflection * size;

  double total_area = 0;
  for (const FaceData& f : part.faces) total_area += f.area;
  for (int32_t p = 1; p <= patch_count; ++p) {
    FaceData& face = part.faces[p - 1];
    add_interior_samples(mesh, face, fits[p - 1],
                         interior_sample_count(face.area, total_area, load),
                         face.samples);
    add_wire_samples(trimesh, mesh, patch, tagged_of, faces_of[p], fits[p - 1],
                     load, size, face);
  }
  build_patch_graph(trimesh, patch, fits, load, part);
  return part;
}

}  // namespace demold::mesh_detail
