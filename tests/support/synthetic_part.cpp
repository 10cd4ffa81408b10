#include "synthetic_part.hpp"

#include <cmath>
#include <stdexcept>

namespace demold::testing {
namespace {

// Ear clipping of a simple counter-clockwise polygon.
std::vector<std::array<int, 3>> triangulate(const std::vector<Point2>& p) {
  std::vector<int> idx(p.size());
  for (size_t i = 0; i < p.size(); ++i) idx[i] = static_cast<int>(i);
  auto cross2 = [&](int a, int b, int c) {
    return (p[b].x - p[a].x) * (p[c].z - p[a].z) -
           (p[b].z - p[a].z) * (p[c].x - p[a].x);
  };
  auto inside = [&](int a, int b, int c, int q) {
    return cross2(a, b, q) > 0 && cross2(b, c, q) > 0 && cross2(c, a, q) > 0;
  };
  std::vector<std::array<int, 3>> out;
  while (idx.size() > 3) {
    bool clipped = false;
    for (size_t i = 0; i < idx.size(); ++i) {
      const int a = idx[(i + idx.size() - 1) % idx.size()], b = idx[i],
                c = idx[(i + 1) % idx.size()];
      if (cross2(a, b, c) <= 0) continue;
      bool ear = true;
      for (int q : idx)
        if (q != a && q != b && q != c && inside(a, b, c, q)) ear = false;
      if (!ear) continue;
      out.push_back({a, b, c});
      idx.erase(idx.begin() + static_cast<long>(i));
      clipped = true;
      break;
    }
    if (!clipped) throw std::runtime_error("profile is not simple and CCW");
  }
  out.push_back({idx[0], idx[1], idx[2]});
  return out;
}

// Adds one planar face made of `tris` (outward wound) over `verts`, with
// interior samples on a barycentric grid and wire samples on `boundary`
// (outer loop, counter-clockwise about the outward normal) moved inward.
void add_face(PartData& part, const std::vector<Vec3>& verts,
              const std::vector<std::array<int, 3>>& tris,
              const std::vector<Vec3>& boundary, int grid) {
  FaceData face;
  face.id = static_cast<FaceId>(part.faces.size() + 1);
  face.surface = SurfaceType::kPlane;
  const uint32_t base = static_cast<uint32_t>(part.mesh.vertices.size());
  for (const Vec3& v : verts) {
    part.mesh.vertices.push_back(v);
    face.bbox.add(v);
  }
  const double inset = 1e-4 * part.bbox.diagonal();
  Vec3 normal;
  for (const auto& t : tris) {
    const uint32_t ti = static_cast<uint32_t>(part.mesh.triangles.size());
    part.mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    part.mesh.triangle_face.push_back(face.id);
    normal = part.mesh.triangle_normal(ti);
    face.triangles.push_back(ti);
    face.triangle_normals.push_back(normal);
    face.area += part.mesh.triangle_area(ti);
  }
  // Interior samples: a barycentric grid in each triangle, cell centres.
  for (uint32_t ti : face.triangles) {
    const auto& tr = part.mesh.triangles[ti];
    const Vec3 a = part.mesh.vertices[tr[0]], b = part.mesh.vertices[tr[1]],
               c = part.mesh.vertices[tr[2]];
    std::vector<Vec3> pts;
    for (int i = 0; i < grid; ++i)
      for (int j = 0; i + j < grid; ++j) {
        const double u = (i + 1.0 / 3) / grid, v = (j + 1.0 / 3) / grid;
        pts.push_back(a + (b - a) * u + (c - a) * v);
      }
    const double w = part.mesh.triangle_area(ti) / pts.size();
    for (const Vec3& p : pts)
      face.samples.push_back(FaceSample{p, normal, ti, w, false});
  }
  // Wire samples: a few per boundary segment, moved inward by `inset`.
  for (size_t i = 0; i < boundary.size(); ++i) {
    const Vec3 p0 = boundary[i], p1 = boundary[(i + 1) % boundary.size()];
    const Vec3 inward = normalized(cross(normal, p1 - p0));
    for (int k = 0; k < 4; ++k) {
      const Vec3 p = p0 + (p1 - p0) * ((k + 0.5) / 4) + inward * inset;
      // The triangle holding p: the one of this face whose plane-projected
      // barycentrics are all non-negative.
      uint32_t holder = face.triangles.front();
      for (uint32_t ti : face.triangles) {
        const auto& tr = part.mesh.triangles[ti];
        const Vec3 a = part.mesh.vertices[tr[0]], b = part.mesh.vertices[tr[1]],
                   c = part.mesh.vertices[tr[2]];
        if (dot(cross(b - a, p - a), normal) >= 0 &&
            dot(cross(c - b, p - b), normal) >= 0 &&
            dot(cross(a - c, p - c), normal) >= 0)
          holder = ti;
      }
      face.samples.push_back(FaceSample{p, normal, holder, 0, true});
    }
  }
  part.faces.push_back(face);
}

// Faces sharing a boundary segment (matched by end positions) are adjacent.
void build_graph(PartData& part,
                 const std::vector<std::vector<Vec3>>& boundaries) {
  auto key = [](const Vec3& p) {
    return std::array<long, 3>{std::lround(p.x * 1e6), std::lround(p.y * 1e6),
                               std::lround(p.z * 1e6)};
  };
  std::map<std::pair<std::array<long, 3>, std::array<long, 3>>, FaceId> seen;
  part.graph.face_count = static_cast<int32_t>(part.faces.size());
  part.graph.incident.assign(part.faces.size() + 1, {});
  for (size_t f = 0; f < boundaries.size(); ++f) {
    const auto& b = boundaries[f];
    for (size_t i = 0; i < b.size(); ++i) {
      auto k0 = key(b[i]), k1 = key(b[(i + 1) % b.size()]);
      auto k = k0 < k1 ? std::make_pair(k0, k1) : std::make_pair(k1, k0);
      auto it = seen.find(k);
      if (it == seen.end()) {
        seen[k] = static_cast<FaceId>(f + 1);
        continue;
      }
      GraphEdge e;
      e.id = static_cast<EdgeId>(part.graph.edges.size() + 1);
      e.face_a = std::min<FaceId>(it->second, static_cast<FaceId>(f + 1));
      e.face_b = std::max<FaceId>(it->second, static_cast<FaceId>(f + 1));
      part.graph.incident[e.face_a].push_back(
          static_cast<uint32_t>(part.graph.edges.size()));
      part.graph.incident[e.face_b].push_back(
          static_cast<uint32_t>(part.graph.edges.size()));
      part.graph.edges.push_back(e);
    }
  }
}

}  // namespace

PartData extruded_part(const std::vector<Point2>& profile, double length,
                       int grid) {
  PartData part;
  part.solid_index = 1;
  for (const Point2& q : profile) {
    part.bbox.add({q.x, 0, q.z});
    part.bbox.add({q.x, length, q.z});
  }
  part.deflection = 1e-4 * part.bbox.diagonal();  // planar: mesh is exact
  std::vector<std::vector<Vec3>> boundaries;
  const size_t n = profile.size();
  // Side faces. Profile CCW seen from -y means, for segment a->b, the
  // outward normal is (dz, 0, -dx) normalised ... which equals
  // cross(b - a, +y) for this orientation.
  for (size_t k = 0; k < n; ++k) {
    const Point2 a = profile[(k + n - 1) % n], b = profile[k];
    const Vec3 a0{a.x, 0, a.z}, b0{b.x, 0, b.z}, a1{a.x, length, a.z},
        b1{b.x, length, b.z};
    // Quad a0, b0, b1, a1 wound so its normal is cross(b0 - a0, a1 - a0).
    std::vector<Vec3> verts{a0, b0, b1, a1};
    if (dot(cross(b0 - a0, a1 - a0), Vec3{b.z - a.z, 0, -(b.x - a.x)}) < 0)
      verts = {a0, a1, b1, b0};
    add_face(part, verts, {{0, 1, 2}, {0, 2, 3}}, verts, grid);
    boundaries.push_back(verts);
  }
  const auto tris = triangulate(profile);
  for (int cap = 0; cap < 2; ++cap) {
    const double y = cap == 0 ? 0.0 : length;
    std::vector<Vec3> verts;
    for (const Point2& q : profile) verts.push_back({q.x, y, q.z});
    std::vector<std::array<int, 3>> t = tris;
    std::vector<Vec3> boundary = verts;
    // Seen from -y the profile is CCW: the y = 0 cap's outward normal is -y,
    // and cross((1,0,0), (0,0,1)) = (0,-1,0), so CCW in (x, z) is outward
    // there; the far cap is reversed.
    if (cap == 1) {
      for (auto& tr : t) std::swap(tr[1], tr[2]);
      std::reverse(boundary.begin(), boundary.end());
    }
    add_face(part, verts, t, boundary, grid);
    boundaries.push_back(boundary);
  }
  build_graph(part, boundaries);
  return part;
}

PartData rotated(const PartData& part, const Vec3& axis_in, double angle) {
  const Vec3 k = normalized(axis_in);
  auto rot = [&](const Vec3& v) {
    return v * std::cos(angle) + cross(k, v) * std::sin(angle) +
           k * (dot(k, v) * (1 - std::cos(angle)));
  };
  PartData out = part;
  out.bbox = BBox{};
  for (Vec3& v : out.mesh.vertices) {
    v = rot(v);
    out.bbox.add(v);
  }
  for (FaceData& f : out.faces) {
    f.bbox = BBox{};
    for (uint32_t t : f.triangles)
      for (uint32_t v : out.mesh.triangles[t]) f.bbox.add(out.mesh.vertices[v]);
    for (Vec3& n : f.triangle_normals) n = rot(n);
    for (FaceSample& s : f.samples) {
      s.point = rot(s.point);
      s.normal = rot(s.normal);
    }
  }
  return out;
}

}  // namespace demold::testing
