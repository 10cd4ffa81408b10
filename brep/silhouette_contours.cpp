// The silhouette of a face along d as curves in its UV box, for surfaces
// whose silhouette has no closed form (B-splines, tori seen across their
// axis...): marching squares on n.d over a grid, each crossing refined on the
// surface itself. silhouette_split cuts the face along these curves in one
// split, where a bisection along iso-lines needs hundreds of pieces
// (tests/brep/test_silhouette.cpp, BSplineBumpIsCutAlongItsSilhouetteCurve).
#include <BRepTools.hxx>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include "exact_detail.hpp"
#include "stages.hpp"

namespace demold {
namespace brep_detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// n.d of the outward normal at (u, v), NaN where the normal is undefined.
struct NormalDot {
  const OutwardSurface& surface;
  gp_Dir d;
  double operator()(double u, double v) const {
    Vec3 p, n;
    if (!surface.evaluate(u, v, p, n)) return kNaN;
    return n.x * d.X() + n.y * d.Y() + n.z * d.Z();
  }
};

// The zero of f between a (value fa) and b, f(a) and f(b) of opposite signs
// (zero counts as positive): bisection, to a millionth of |b - a|.
gp_Pnt2d refine(const NormalDot& f, gp_Pnt2d a, double fa, gp_Pnt2d b) {
  for (int it = 0; it < 20; ++it) {
    const gp_Pnt2d m(0.5 * (a.X() + b.X()), 0.5 * (a.Y() + b.Y()));
    const double fm = f(m.X(), m.Y());
    if (std::isnan(fm)) break;
    if ((fm < 0) == (fa < 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return gp_Pnt2d(0.5 * (a.X() + b.X()), 0.5 * (a.Y() + b.Y()));
}

}  // namespace

std::vector<UvPolyline> silhouette_contours(const TopoDS_Face& face,
                                            const gp_Dir& d, int cells) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  const OutwardSurface surface(face);
  const NormalDot f{surface, d};
  const int n = std::max(cells, 2);
  auto at = [&](int i, int j) {
    return gp_Pnt2d(u0 + (u1 - u0) * i / n, v0 + (v1 - v0) * j / n);
  };
  std::vector<double> value(static_cast<size_t>((n + 1) * (n + 1)));
  auto node = [&](int i, int j) -> double& {
    return value[static_cast<size_t>(i * (n + 1) + j)];
  };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) node(i, j) = f(at(i, j).X(), at(i, j).Y());

  // One point per grid edge that n.d crosses, with up to two neighbours
  // (one per cell on either side of the edge).
  std::vector<gp_Pnt2d> points;
  std::vector<double> swing;  // of n.d at the edge's two nodes
  std::vector<std::array<int, 2>> next;
  std::unordered_map<long long, int> point_on_edge;
  auto crossing = [&](int i, int j, bool along_u) {
    const int i1 = along_u ? i + 1 : i, j1 = along_u ? j : j + 1;
    const double a = node(i, j), b = node(i1, j1);
    if (std::isnan(a) || std::isnan(b) || (a < 0) == (b < 0)) return -1;
    const long long key =
        (static_cast<long long>(i) * (n + 1) + j) * 2 + (along_u ? 0 : 1);
    const auto found = point_on_edge.find(key);
    if (found != point_on_edge.end()) return found->second;
    points.push_back(refine(f, at(i, j), a, at(i1, j1)));
    swing.push_back(std::max(std::abs(a), std::abs(b)));
    next.push_back({-1, -1});
    const int id = static_cast<int>(points.size()) - 1;
    point_on_edge.emplace(key, id);
    return id;
  };
  auto link = [&](int a, int b) {
    if (a < 0 || b < 0 || a == b) return;
    for (int k = 0; k < 2; ++k)
      if (next[static_cast<size_t>(a)][static_cast<size_t>(k)] < 0) {
        next[static_cast<size_t>(a)][static_cast<size_t>(k)] = b;
        break;
      }
    for (int k = 0; k < 2; ++k)
      if (next[static_cast<size_t>(b)][static_cast<size_t>(k)] < 0) {
        next[static_cast<size_t>(b)][static_cast<size_t>(k)] = a;
        break;
      }
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double c00 = node(i, j), c10 = node(i + 1, j),
                   c11 = node(i + 1, j + 1), c01 = node(i, j + 1);
      if (std::isnan(c00) || std::isnan(c10) || std::isnan(c11) ||
          std::isnan(c01))
        continue;
      const int bottom = crossing(i, j, true),
                right = crossing(i + 1, j, false),
                top = crossing(i, j + 1, true), left = crossing(i, j, false);
      const int count = (bottom >= 0) + (right >= 0) + (top >= 0) + (left >= 0);
      if (count == 2) {
        int ends[2], k = 0;
        for (int e : {bottom, right, top, left})
          if (e >= 0) ends[k++] = e;
        link(ends[0], ends[1]);
      } else if (count == 4) {
        // A saddle: the centre's sign tells which corners the contours cut
        // off.
        const gp_Pnt2d c(u0 + (u1 - u0) * (i + 0.5) / n,
                         v0 + (v1 - v0) * (j + 0.5) / n);
        const double centre = f(c.X(), c.Y());
        if ((centre < 0) == (c00 < 0)) {
          link(bottom, right);  // corner (i+1, j) cut off
          link(top, left);      // corner (i, j+1)
        } else {
          link(bottom, left);  // corner (i, j)
          link(right, top);    // corner (i+1, j+1)
        }
      }
    }

  // Chains: open ones from their ends first, then the closed loops.
  std::vector<UvPolyline> out;
  std::vector<char> seen(points.size(), 0);
  auto walk = [&](int start) {
    UvPolyline line;
    int prev = -1, cur = start;
    while (cur >= 0 && !seen[static_cast<size_t>(cur)]) {
      seen[static_cast<size_t>(cur)] = 1;
      line.points.push_back(points[static_cast<size_t>(cur)]);
      line.swing = std::max(line.swing, swing[static_cast<size_t>(cur)]);
      const std::array<int, 2>& nb = next[static_cast<size_t>(cur)];
      const int step = nb[0] != prev ? nb[0] : nb[1];
      prev = cur;
      cur = step;
    }
    // Back at the start: a loop.
    line.closed = cur == start && line.points.size() > 2;
    return line;
  };
  for (size_t k = 0; k < points.size(); ++k)
    if (!seen[k] && (next[k][0] < 0 || next[k][1] < 0)) {
      UvPolyline line = walk(static_cast<int>(k));
      if (line.points.size() >= 2) out.push_back(std::move(line));
    }
  for (size_t k = 0; k < points.size(); ++k)
    if (!seen[k]) {
      UvPolyline line = walk(static_cast<int>(k));
      if (line.points.size() >= 2) out.push_back(std::move(line));
    }
  return out;
}

}  // namespace brep_detail
}  // namespace demold
