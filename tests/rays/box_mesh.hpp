// Procedural tagged meshes for the ray-layer tests.
#pragma once

#include "demold/part.hpp"

namespace demold::testing {

/// Appends the box [lo, hi] as 12 outward-wound triangles; face ids
/// first_id + 0..5 in the order -x, +x, -y, +y, -z, +z.
inline void add_box(TaggedMesh& m, const Vec3& lo, const Vec3& hi,
                    FaceId first_id) {
  auto quad = [&m](Vec3 a, Vec3 b, Vec3 c, Vec3 d, FaceId id) {
    const uint32_t base = static_cast<uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), {a, b, c, d});
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
    m.triangle_face.insert(m.triangle_face.end(), {id, id});
  };
  const double x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
  quad({x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, first_id);
  quad({x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, first_id + 1);
  quad({x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, first_id + 2);
  quad({x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, first_id + 3);
  quad({x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}, first_id + 4);
  quad({x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, first_id + 5);
}

/// The box alone, face ids 1..6.
inline TaggedMesh box_mesh(const Vec3& lo, const Vec3& hi) {
  TaggedMesh m;
  add_box(m, lo, hi, 1);
  return m;
}

}  // namespace demold::testing
