#include "sphere_pockets.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace demold::datasets {
namespace {

/// Pockets as (polar angle, azimuth) windows, radians: two near the top pole
/// (open towards +z) and four around the equator (undercuts along z).
struct Window {
  double theta0, theta1, phi0, phi1;
};
constexpr Window kPockets[] = {{0.35, 0.75, 0.2, 0.9}, {0.35, 0.75, 3.3, 4.0},
                               {1.35, 1.75, 0.0, 0.5}, {1.35, 1.75, 1.6, 2.1},
                               {1.35, 1.75, 3.2, 3.7}, {1.35, 1.75, 4.8, 5.3}};

}  // namespace

size_t write_sphere_with_pockets(const std::string& path, long triangles,
                                 double radius, double depth) {
  // A UV sphere of rings x 2 rings segments has about 4 rings^2 triangles.
  const int rings =
      std::max(8, static_cast<int>(std::ceil(std::sqrt(triangles / 4.0))));
  const int segments = 2 * rings;
  std::vector<float> p;  // vertex positions, ring by ring, poles last
  auto r_at = [&](double t, double f) {
    for (const Window& w : kPockets)
      if (t >= w.theta0 && t <= w.theta1 && f >= w.phi0 && f <= w.phi1)
        return radius - depth;
    return radius;
  };
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double t = M_PI * i / rings, f = 2 * M_PI * j / segments;
      const double r = r_at(t, f);
      p.insert(p.end(),
               {float(r * std::sin(t) * std::cos(f)),
                float(r * std::sin(t) * std::sin(f)), float(r * std::cos(t))});
    }
  const uint32_t north = static_cast<uint32_t>(p.size() / 3);
  p.insert(p.end(), {0.f, 0.f, float(radius)});
  p.insert(p.end(), {0.f, 0.f, float(-radius)});
  const uint32_t south = north + 1;
  auto at = [&](int i, int j) {
    return static_cast<uint32_t>((i - 1) * segments + (j % segments));
  };
  std::vector<std::array<uint32_t, 3>> tris;
  for (int j = 0; j < segments; ++j) {
    tris.push_back({north, at(1, j), at(1, j + 1)});
    tris.push_back({south, at(rings - 1, j + 1), at(rings - 1, j)});
  }
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      tris.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      tris.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  std::ofstream out(path, std::ios::binary);
  char header[80] = "demold sphere with pockets (mesh benchmark)";
  out.write(header, 80);
  const uint32_t n = static_cast<uint32_t>(tris.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float rec[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      std::memcpy(rec + 3 + 3 * k, &p[3 * t[k]], 3 * sizeof(float));
    out.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
  if (!out) throw std::runtime_error("cannot write " + path);
  return tris.size();
}

}  // namespace demold::datasets
