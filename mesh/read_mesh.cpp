// Reading a mesh file with OpenMesh's IO, and the repairs that are safe: exact
// duplicate vertices merged, degenerate and repeated triangles dropped,
// orientation made consistent across manifold edges, closed shells turned
// outward (positive signed volume). A well-formed file (OpenMesh added every
// triangle, no duplicate vertex, every outer shell outward) keeps the mesh
// OpenMesh read; anything else goes through the triangle soup and the
// half-edge mesh is built again.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <numeric>

#include "demold/error.hpp"
#include "mesh/mesh_detail.hpp"

namespace demold::mesh_detail {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// A binary STL holds an 80-byte header, a count and 50 bytes a triangle.
bool binary_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[84];
  if (!in.read(header, 84)) return false;
  uint32_t count = 0;
  std::copy(header + 80, header + 84, reinterpret_cast<char*>(&count));
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return !ec && size == 84 + 50ull * count;
}

/// Adds a triangle; one OpenMesh refuses (its edge or vertex would become
/// non-manifold) goes on copies of its corners, flagged fixed_nonmanifold,
/// as OpenMesh's importer does.
void add_triangle(TriMesh& mesh, TriMesh::VertexHandle a,
                  TriMesh::VertexHandle b, TriMesh::VertexHandle c) {
  if (mesh.add_face(a, b, c).is_valid()) return;
  TriMesh::VertexHandle copy[3];
  const TriMesh::VertexHandle corner[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    // A copy: add_vertex may move the points point() refers to.
    const TriMesh::Point p = mesh.point(corner[k]);
    copy[k] = mesh.add_vertex(p);
  }
  const auto f = mesh.add_face(copy[0], copy[1], copy[2]);
  if (f.is_valid()) mesh.status(f).set_fixed_nonmanifold(true);
}

/// Binary STL without OpenMesh's reader, which spends most of its time in
/// an ordered map merging the corners (scripts/bench-mesh.sh): the corners
/// are merged by their exact coordinates in a hash table, as OpenMesh's
/// reader merges equal points, and the triangles go to the half-edge mesh
/// in file order. Degenerate triangles (a repeated corner) are skipped, as
/// OpenMesh's importer skips them.
bool read_binary_stl(const std::string& path, TriMesh& mesh) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size < 84) return false;
  // Not value-initialised: zeroing 50 MB first costs as much as reading it.
  const std::unique_ptr<char[]> buffer(new char[size]);
  const char* bytes = buffer.get();
  std::ifstream in(path, std::ios::binary);
  if (!in.read(buffer.get(), static_cast<std::streamsize>(size))) return false;
  uint32_t n = 0;
  std::memcpy(&n, bytes + 80, 4);
  if (size != 84 + 50ull * n) return false;
  size_t slots = 1;
  while (slots < 4ull * n) slots <<= 1;
  std::vector<uint32_t> table(slots, UINT32_MAX);
  std::vector<std::array<uint32_t, 3>> keys;
  keys.reserve(n / 2 + 8);
  std::vector<uint32_t> corners(3ull * n);
  for (uint32_t t = 0; t < n; ++t) {
    const char* rec = bytes + 84 + 50ull * t + 12;
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 * k, 12);
      std::array<uint32_t, 3> key;
      for (int i = 0; i < 3; ++i) {
        if (xyz[i] == 0.0f) xyz[i] = 0.0f;  // -0 and +0 are one point
        std::memcpy(&key[i], &xyz[i], 4);
      }
      uint64_t h = key[0] * 0x9E3779B97F4A7C15ull;
      h = (h ^ key[1]) * 0xC2B2AE3D27D4EB4Full;
      h = (h ^ key[2]) * 0x165667B19E3779F9ull;
      size_t slot = (h >> 20) & (slots - 1);
      while (table[slot] != UINT32_MAX && keys[table[slot]] != key)
        slot = (slot + 1) & (slots - 1);
      if (table[slot] == UINT32_MAX) {
        table[slot] = static_cast<uint32_t>(keys.size());
        keys.push_back(key);
      }
      corners[3ull * t + k] = table[slot];
    }
  }
  table = {};
  mesh.reserve(keys.size(), 3ull * n / 2, n);
  std::vector<TriMesh::VertexHandle> vh(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    float xyz[3];
    std::memcpy(xyz, keys[i].data(), 12);
    vh[i] = mesh.add_vertex({xyz[0], xyz[1], xyz[2]});
  }
  for (uint32_t t = 0; t < n; ++t) {
    const uint32_t a = corners[3ull * t], b = corners[3ull * t + 1],
                   c = corners[3ull * t + 2];
    if (a == b || b == c || a == c) continue;
    add_triangle(mesh, vh[a], vh[b], vh[c]);
  }
  return true;
}

}  // namespace

void read_with_openmesh(const std::string& path, std::string& format,
                        TriMesh& mesh) {
  static std::once_flag silenced;
  std::call_once(silenced, [] {
    omerr().disable();
    omlog().disable();
    omout().disable();
  });
  const std::string ext =
      lower(std::filesystem::path(path).extension().string());
  format = ext.empty() ? "" : ext.substr(1);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(ErrorKind::kUnreadableFile, "cannot read '" + path + "'");
  mesh.clear();
  OpenMesh::IO::Options options;
  bool ok = false;
  if (format == "stl" && binary_stl(path) &&
      !std::getenv("DEMOLD_OPENMESH_STL")) {
    ok = read_binary_stl(path, mesh);
  } else if (std::filesystem::path(path).extension().string() == ext) {
    ok = OpenMesh::IO::read_mesh(mesh, path, options);
  } else {
    // OpenMesh picks its reader by the file name's extension as written:
    // an upper-case one goes through a stream with the lower-case name.
    std::ifstream in(path, std::ios::binary);
    if (format == "stl" && binary_stl(path))
      options += OpenMesh::IO::Options::Binary;
    ok = in && OpenMesh::IO::read_mesh(mesh, in, ext, options);
  }
  if (!ok)
    throw Error(ErrorKind::kUnreadableFile,
                "cannot parse '" + path + "' as " + format);
}

namespace {

/// Exact duplicates of a point get the index of its first copy. Returns
/// how many were merged.
size_t merge_exact_duplicates(Soup& soup) {
  const size_t n = soup.points.size();
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  auto less = [&](uint32_t a, uint32_t b) {
    const Vec3 &p = soup.points[a], &q = soup.points[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<uint32_t> to(n);
  size_t merged = 0;
  for (size_t k = 0; k < n; ++k) {
    const uint32_t i = order[k];
    if (k > 0) {
      const uint32_t j = order[k - 1];
      const Vec3 &p = soup.points[i], &q = soup.points[j];
      if (p.x == q.x && p.y == q.y && p.z == q.z) {
        to[i] = to[j];
        ++merged;
        continue;
      }
    }
    to[i] = i;
  }
  for (auto& t : soup.triangles)
    for (uint32_t& c : t) c = to[c];
  return merged;
}

/// Drops triangles with a repeated corner and repeats of a triangle (the
/// same corners in any order).
void drop_bad_triangles(Soup& soup, RepairReport& report) {
  std::vector<std::array<uint32_t, 3>> kept;
  kept.reserve(soup.triangles.size());
  for (const auto& t : soup.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++report.dropped_degenerate;
      continue;
    }
    kept.push_back(t);
  }
  std::vector<std::pair<std::array<uint32_t, 3>, uint32_t>> keys(kept.size());
  for (uint32_t i = 0; i < kept.size(); ++i) {
    auto k = kept[i];
    std::sort(k.begin(), k.end());
    keys[i] = {k, i};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<char> drop(kept.size(), 0);
  for (size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first) drop[keys[i].second] = 1;
  soup.triangles.clear();
  for (size_t i = 0; i < kept.size(); ++i) {
    if (drop[i])
      ++report.dropped_duplicate;
    else
      soup.triangles.push_back(kept[i]);
  }
}

Vec3 center_of(const BBox& b) {
  return b.empty() ? Vec3{} : (b.lo + b.hi) * 0.5;
}

double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c,
                     const Vec3& o) {
  return dot(a - o, cross(b - o, c - o)) / 6.0;
}

/// Components of triangles joined by edges (given as neighbour lists) and,
/// per component, its bounding box and signed volume.
struct Components {
  std::vector<uint32_t> of;  ///< component of each triangle
  std::vector<BBox> box;
  std::vector<double> volume;
};

/// Whether component c lies inside another one's bounding box (a void or a
/// part inside a hollow): such shells keep the file's orientation.
std::vector<char> inner_components(const Components& comps) {
  const size_t n = comps.box.size();
  std::vector<char> inner(n, 0);
  if (n > 2000) return inner;  // junk meshes: every shell on its own
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n && !inner[i]; ++j) {
      if (i == j) continue;
      const BBox &a = comps.box[i], &b = comps.box[j];
      inner[i] = a.lo.x > b.lo.x && a.lo.y > b.lo.y && a.lo.z > b.lo.z &&
                 a.hi.x < b.hi.x && a.hi.y < b.hi.y && a.hi.z < b.hi.z;
    }
  return inner;
}

void measure_components(const Soup& soup, Components& comps) {
  const size_t n = comps.box.size();
  comps.volume.assign(n, 0.0);
  for (size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto& tr = soup.triangles[t];
    const uint32_t c = comps.of[t];
    for (uint32_t v : tr) comps.box[c].add(soup.points[v]);
  }
  // The volume about each box's centre keeps the rounding small.
  for (size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto& tr = soup.triangles[t];
    const uint32_t c = comps.of[t];
    comps.volume[c] +=
        signed_volume(soup.points[tr[0]], soup.points[tr[1]],
                      soup.points[tr[2]], center_of(comps.box[c]));
  }
}

/// Consistent orientation across manifold edges (breadth first, each
/// component keeping the winding of most of its triangles), then closed
/// outer shells turned outward.
void orient_soup(Soup& soup, RepairReport& report) {
  const size_t m = soup.triangles.size();
  struct Use {
    uint64_t key;
    uint32_t tri;
    bool forward;
    bool operator<(const Use& o) const { return key < o.key; }
  };
  std::vector<Use> uses;
  uses.reserve(3 * m);
  for (uint32_t t = 0; t < m; ++t)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = soup.triangles[t][k],
                     b = soup.triangles[t][(k + 1) % 3];
      uses.push_back(
          {(uint64_t(std::min(a, b)) << 32) | std::max(a, b), t, a < b});
    }
  std::sort(uses.begin(), uses.end());
  // Neighbours across manifold edges: (triangle, same winding direction on
  // the edge, i.e. inconsistent).
  std::vector<std::vector<std::pair<uint32_t, bool>>> next(m);
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i == 2) {
      const bool same = uses[i].forward == uses[i + 1].forward;
      next[uses[i].tri].push_back({uses[i + 1].tri, same});
      next[uses[i + 1].tri].push_back({uses[i].tri, same});
    } else if (j - i > 2) {
      ++report.nonmanifold_edges;
    }
    i = j;
  }
  Components comps;
  comps.of.assign(m, UINT32_MAX);
  std::vector<char> flip(m, 0);
  std::vector<uint32_t> stack, members;
  for (uint32_t seed = 0; seed < m; ++seed) {
    if (comps.of[seed] != UINT32_MAX) continue;
    const uint32_t c = static_cast<uint32_t>(comps.box.size());
    comps.box.emplace_back();
    members.clear();
    comps.of[seed] = c;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const uint32_t t = stack.back();
      stack.pop_back();
      members.push_back(t);
      for (const auto& [u, same] : next[t]) {
        if (comps.of[u] != UINT32_MAX) continue;
        comps.of[u] = c;
        flip[u] = flip[t] ^ static_cast<char>(same);
        stack.push_back(u);
      }
    }
    size_t flipped = 0;
    for (uint32_t t : members) flipped += flip[t];
    if (2 * flipped > members.size())
      for (uint32_t t : members) flip[t] ^= 1;
  }
  for (uint32_t t = 0; t < m; ++t)
    if (flip[t]) {
      std::swap(soup.triangles[t][1], soup.triangles[t][2]);
      ++report.flipped_triangles;
    }
  measure_components(soup, comps);
  const std::vector<char> inner = inner_components(comps);
  std::vector<char> invert(comps.box.size(), 0);
  for (size_t c = 0; c < invert.size(); ++c)
    if (!inner[c] && comps.volume[c] < 0) {
      invert[c] = 1;
      ++report.inverted_components;
    }
  for (uint32_t t = 0; t < m; ++t)
    if (invert[comps.of[t]])
      std::swap(soup.triangles[t][1], soup.triangles[t][2]);
}

Soup soup_of(const TriMesh& mesh) {
  Soup soup;
  soup.points.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) soup.points.push_back(to_vec3(mesh.point(v)));
  soup.triangles.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    std::array<uint32_t, 3> t{};
    int k = 0;
    for (auto v : mesh.fv_range(f))
      if (k < 3) t[k++] = static_cast<uint32_t>(v.idx());
    if (k == 3) soup.triangles.push_back(t);
  }
  return soup;
}

/// The half-edge mesh of a soup; a triangle OpenMesh refuses (its edge or
/// vertex would become non-manifold) is added on copies of its corners and
/// flagged fixed_nonmanifold.
void build_from_soup(const Soup& soup, TriMesh& mesh) {
  mesh.clear();
  mesh.reserve(soup.points.size(), 3 * soup.triangles.size() / 2,
               soup.triangles.size());
  std::vector<TriMesh::VertexHandle> vh(soup.points.size());
  for (size_t i = 0; i < soup.points.size(); ++i) {
    const Vec3& p = soup.points[i];
    vh[i] = mesh.add_vertex({p.x, p.y, p.z});
  }
  for (const auto& t : soup.triangles)
    add_triangle(mesh, vh[t[0]], vh[t[1]], vh[t[2]]);
}

/// Whether every outer shell of `mesh` already bounds a positive volume.
bool outward(const TriMesh& mesh) {
  const size_t m = mesh.n_faces();
  Components comps;
  comps.of.assign(m, UINT32_MAX);
  std::vector<uint32_t> stack;
  for (auto seed : mesh.faces()) {
    if (comps.of[seed.idx()] != UINT32_MAX) continue;
    const uint32_t c = static_cast<uint32_t>(comps.box.size());
    comps.box.emplace_back();
    comps.of[seed.idx()] = c;
    stack.assign(1, static_cast<uint32_t>(seed.idx()));
    while (!stack.empty()) {
      const auto f = mesh.face_handle(stack.back());
      stack.pop_back();
      for (auto h : mesh.fh_range(f)) {
        const auto g = mesh.opposite_face_handle(h);
        if (g.is_valid() && comps.of[g.idx()] == UINT32_MAX) {
          comps.of[g.idx()] = c;
          stack.push_back(static_cast<uint32_t>(g.idx()));
        }
      }
    }
  }
  // Boxes, then volumes about each box's centre.
  for (auto f : mesh.faces())
    for (const Vec3& p : facet_corners(mesh, f))
      comps.box[comps.of[f.idx()]].add(p);
  comps.volume.assign(comps.box.size(), 0.0);
  for (auto f : mesh.faces()) {
    const std::array<Vec3, 3> c = facet_corners(mesh, f);
    const uint32_t k = comps.of[f.idx()];
    comps.volume[k] += signed_volume(c[0], c[1], c[2], center_of(comps.box[k]));
  }
  const std::vector<char> inner = inner_components(comps);
  for (size_t c = 0; c < comps.box.size(); ++c)
    if (!inner[c] && comps.volume[c] < 0) return false;
  return true;
}

/// Holes (boundary loops not made by detached triangles), area, volume.
void measure(const TriMesh& mesh, RepairReport& report) {
  BBox box;
  for (auto v : mesh.vertices()) box.add(to_vec3(mesh.point(v)));
  const Vec3 o = center_of(box);
  for (auto f : mesh.faces()) {
    const auto [a, b, c] = facet_corners(mesh, f);
    report.area += 0.5 * norm(cross(b - a, c - a));
    report.volume += signed_volume(a, b, c, o);
    if (mesh.status(f).fixed_nonmanifold()) ++report.nonmanifold_triangles;
  }
  std::vector<char> seen(mesh.n_halfedges(), 0);
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen[h.idx()]) continue;
    Vec3 area_vector;
    bool real = false;
    auto g = h;
    size_t guard = 0;
    do {
      seen[g.idx()] = 1;
      const auto inside = mesh.face_handle(mesh.opposite_halfedge_handle(g));
      if (inside.is_valid() && !mesh.status(inside).fixed_nonmanifold())
        real = true;
      area_vector += cross(to_vec3(mesh.point(mesh.from_vertex_handle(g))) - o,
                           to_vec3(mesh.point(mesh.to_vertex_handle(g))) - o);
      g = mesh.next_halfedge_handle(g);
    } while (g != h && ++guard < mesh.n_halfedges());
    if (!real) continue;
    ++report.hole_loops;
    report.hole_area += 0.5 * norm(area_vector);
  }
}

size_t count_exact_duplicates(const TriMesh& mesh) {
  std::vector<std::array<double, 3>> p;
  p.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto& q = mesh.point(v);
    p.push_back({q[0], q[1], q[2]});
  }
  std::sort(p.begin(), p.end());
  size_t dup = 0;
  for (size_t i = 1; i < p.size(); ++i) dup += p[i] == p[i - 1];
  return dup;
}

}  // namespace

void repair_mesh(TriMesh& mesh, bool merge_vertices, RepairReport& report) {
  size_t detached = 0;
  for (auto f : mesh.faces()) detached += mesh.status(f).fixed_nonmanifold();
  const bool duplicates = merge_vertices && count_exact_duplicates(mesh) > 0;
  if (detached == 0 && !duplicates && outward(mesh)) {
    measure(mesh, report);
    return;
  }
  // OpenMesh's importer adds a triangle it cannot attach on copies of its
  // corners: merging exact duplicates puts it back in the soup.
  Soup soup = soup_of(mesh);
  report.merged_vertices = merge_exact_duplicates(soup);
  if (detached > 0 && report.merged_vertices >= 3 * detached)
    report.merged_vertices -= 3 * detached;
  drop_bad_triangles(soup, report);
  orient_soup(soup, report);
  build_from_soup(soup, mesh);
  measure(mesh, report);
}

}  // namespace demold::mesh_detail
