// The analytic surface of a patch, where the fit is clear: plane, cylinder,
// cone or sphere, tried in that order (the simpler first), each accepted when
// no vertex of the patch lies farther from it than the tolerance (MeshParams).
// A CAD tessellation's vertices lie on the exact surface, so the right type
// fits to the rounding of the file; a scan or a free-form patch fits none and
// stays "mesh".
//
// Plane: least squares (the smallest principal axis of the vertices).
// Sphere: the point nearest to every facet's normal line (they all cross
// the centre). Cylinder: the axis is the direction all facet normals are
// perpendicular to (the smallest eigenvector of sum n n^T); the axis line is
// the point nearest to the normal lines projected across it. Cone: the
// normals lie on a cone about the axis, so the axis is the smallest
// principal axis of the normals about their mean; the radius grows linearly
// along it.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "mesh/mesh_detail.hpp"

namespace demold::mesh_detail {
namespace {

Eigen::Vector3d E(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 V(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// Most facets and vertices a fit is estimated from: a patch of a
/// million triangles is fitted from an even stride of them, and its
/// residual is checked on every vertex only once the stride fits.
constexpr size_t kMaxEstimate = 8192;

struct PatchGeometry {
  std::vector<Vec3> points;  ///< its vertices, each once
  std::vector<Vec3> sample;  ///< an even stride of `points` (estimation)
  std::vector<Vec3> centroids, normals;  ///< of a stride of the facets
  std::vector<double> areas;
  double diagonal = 0;
};

/// The largest distance `distance(p)` over the sample, and when that is
/// within `tol`, over every vertex.
template <class F>
double worst_residual(const PatchGeometry& g, double tol, F distance) {
  double worst = 0;
  for (const Vec3& p : g.sample) worst = std::max(worst, distance(p));
  if (!(worst <= tol)) return worst;
  for (const Vec3& p : g.points) worst = std::max(worst, distance(p));
  return worst;
}

PatchGeometry gather(const TriMesh& mesh, const std::vector<int>& faces) {
  PatchGeometry g;
  std::vector<int> vertices;
  vertices.reserve(3 * faces.size());
  g.areas.reserve(faces.size());
  g.normals.reserve(faces.size());
  g.centroids.reserve(faces.size());
  BBox box;
  const size_t stride = std::max<size_t>(1, faces.size() / kMaxEstimate);
  for (size_t i = 0; i < faces.size(); ++i) {
    const auto f = mesh.face_handle(faces[i]);
    Vec3 p[3];
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      if (k < 3) p[k++] = to_vec3(mesh.point(v));
      vertices.push_back(v.idx());
    }
    if (i % stride) continue;
    const Vec3 c = cross(p[1] - p[0], p[2] - p[0]);
    const double area = 0.5 * norm(c);
    if (!(area > 0)) continue;
    g.areas.push_back(area);
    g.normals.push_back(normalized(c));
    g.centroids.push_back((p[0] + p[1] + p[2]) / 3.0);
  }
  // Each vertex once, in first-seen order (a stamp, not a sort: a patch
  // can hold most of a million triangles).
  // Cleared after use, so that a mesh of many small patches costs no
  // pass over all its vertices per patch.
  static thread_local std::vector<char> seen;
  if (seen.size() < mesh.n_vertices()) seen.assign(mesh.n_vertices(), 0);
  size_t kept = 0;
  for (int v : vertices)
    if (!seen[v]) {
      seen[v] = 1;
      vertices[kept++] = v;
    }
  vertices.resize(kept);
  for (int v : vertices) seen[v] = 0;
  g.points.reserve(vertices.size());
  for (int v : vertices) {
    g.points.push_back(to_vec3(mesh.point(mesh.vertex_handle(v))));
    box.add(g.points.back());
  }
  g.diagonal = box.diagonal();
  const size_t every = std::max<size_t>(1, g.points.size() / kMaxEstimate);
  for (size_t i = 0; i < g.points.size(); i += every)
    g.sample.push_back(g.points[i]);
  return g;
}

/// The sign that turns `geometric(centroid)` into the facets' side.
template <class F>
double outward_sign(const PatchGeometry& g, F geometric) {
  double s = 0;
  for (size_t i = 0; i < g.normals.size(); ++i)
    s += g.areas[i] * dot(g.normals[i], geometric(g.centroids[i]));
  return s < 0 ? -1.0 : 1.0;
}

bool fit_plane(const PatchGeometry& g, double tol, PatchFit& out) {
  Vec3 mean_normal, o;
  for (size_t i = 0; i < g.normals.size(); ++i)
    mean_normal += g.areas[i] * g.normals[i];
  for (const Vec3& p : g.sample) o += p;
  o = o / static_cast<double>(g.sample.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const Vec3& p : g.sample) C += E(p - o) * E(p - o).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Vec3 n = V(es.eigenvectors().col(0));
  if (dot(n, mean_normal) < 0) n = -n;
  const double worst = worst_residual(
      g, tol, [&](const Vec3& p) { return std::abs(dot(p - o, n)); });
  if (!(worst <= tol)) return false;
  out.type = SurfaceType::kPlane;
  out.fit.origin = o;
  out.fit.axis = n;
  out.fit.max_residual = worst;
  out.sign = 1;
  return true;
}

bool fit_sphere(const PatchGeometry& g, double tol, PatchFit& out) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < g.normals.size(); ++i) {
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() -
                              E(g.normals[i]) * E(g.normals[i]).transpose();
    M += g.areas[i] * P;
    rhs += g.areas[i] * P * E(g.centroids[i]);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
  if (!(es.eigenvalues()(0) > 1e-4 * es.eigenvalues()(2))) return false;
  const Vec3 c = V(M.ldlt().solve(rhs));
  double r = 0;
  for (const Vec3& p : g.sample) r += norm(p - c);
  r /= static_cast<double>(g.sample.size());
  const double worst = worst_residual(
      g, tol, [&](const Vec3& p) { return std::abs(norm(p - c) - r); });
  if (!(worst <= tol) || !(r > 0)) return false;
  out.type = SurfaceType::kSphere;
  out.fit.origin = c;
  out.fit.axis = {};
  out.fit.radius = r;
  out.fit.max_residual = worst;
  out.sign = outward_sign(g, [&](const Vec3& p) { return normalized(p - c); });
  return true;
}

/// The axis line through the normal lines projected across `a`: a point
/// c0 with (c0 . a) = 0. False when the normals are all parallel.
bool axis_point(const PatchGeometry& g, const Vec3& a, Vec3& c0) {
  const AxesAcross ax = axes_across(a);
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < g.normals.size(); ++i) {
    Eigen::Vector2d m(dot(g.normals[i], ax.e1), dot(g.normals[i], ax.e2));
    if (m.norm() < 1e-9) continue;
    m.normalize();
    const Eigen::Vector2d q(dot(g.centroids[i], ax.e1),
                            dot(g.centroids[i], ax.e2));
    const Eigen::Matrix2d P = Eigen::Matrix2d::Identity() - m * m.transpose();
    M += g.areas[i] * P;
    rhs += g.areas[i] * P * q;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(M);
  if (!(es.eigenvalues()(0) > 1e-6 * es.eigenvalues()(1))) return false;
  const Eigen::Vector2d x = M.ldlt().solve(rhs);
  c0 = ax.e1 * x(0) + ax.e2 * x(1);
  return true;
}

double distance_to_axis(const Vec3& p, const Vec3& c0, const Vec3& a) {
  const Vec3 q = p - c0;
  return norm(q - a * dot(q, a));
}

bool fit_cylinder(const PatchGeometry& g, double tol, double part_size,
                  PatchFit& out) {
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < g.normals.size(); ++i)
    N += g.areas[i] * E(g.normals[i]) * E(g.normals[i]).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(N);
  const Vec3 a = normalized(V(es.eigenvectors().col(0)));
  Vec3 c0;
  if (!axis_point(g, a, c0)) return false;
  double r = 0;
  for (const Vec3& p : g.sample) r += distance_to_axis(p, c0, a);
  r /= static_cast<double>(g.sample.size());
  const double worst = worst_residual(g, tol, [&](const Vec3& p) {
    return std::abs(distance_to_axis(p, c0, a) - r);
  });
  if (!(worst <= tol) || !(r > 0) || r > 100 * part_size) return false;
  out.type = SurfaceType::kCylinder;
  out.fit.origin = c0;
  out.fit.axis = a;
  out.fit.radius = r;
  out.fit.max_residual = worst;
  out.sign = outward_sign(g, [&](const Vec3& p) {
    const Vec3 q = p - c0;
    return normalized(q - a * dot(q, a));
  });
  return true;
}

bool fit_cone(const PatchGeometry& g, double tol, PatchFit& out) {
  Vec3 mean;
  double total = 0;
  for (size_t i = 0; i < g.normals.size(); ++i) {
    mean += g.areas[i] * g.normals[i];
    total += g.areas[i];
  }
  mean = mean / total;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < g.normals.size(); ++i)
    C += g.areas[i] * E(g.normals[i] - mean) *
         E(g.normals[i] - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  if (!(es.eigenvalues()(1) > 1e-6 * total)) return false;  // normals on a line
  Vec3 a = normalized(V(es.eigenvectors().col(0)));
  Vec3 c0;
  if (!axis_point(g, a, c0)) return false;
  // rho = r0 + k h by least squares over the vertices.
  double sh = 0, sr = 0, shh = 0, shr = 0;
  const double n = static_cast<double>(g.sample.size());
  for (const Vec3& p : g.sample) {
    const double h = dot(p - c0, a), rho = distance_to_axis(p, c0, a);
    sh += h;
    sr += rho;
    shh += h * h;
    shr += h * rho;
  }
  const double det = n * shh - sh * sh;
  if (!(std::abs(det) > 0)) return false;
  double k = (n * shr - sh * sr) / det;
  const double r0 = (sr - k * sh) / n;
  if (std::abs(k) < std::tan(0.5 * M_PI / 180.0)) return false;  // cylinder
  const double worst = worst_residual(g, tol, [&](const Vec3& p) {
    const double h = dot(p - c0, a), rho = distance_to_axis(p, c0, a);
    return std::abs(rho - (r0 + k * h)) / std::sqrt(1 + k * k);
  });
  if (!(worst <= tol)) return false;
  Vec3 apex = c0 + a * (-r0 / k);
  if (k < 0) {
    a = -a;
    k = -k;
  }
  out.type = SurfaceType::kCone;
  out.fit.origin = apex;
  out.fit.axis = a;
  out.fit.half_angle_deg = std::atan(k) * 180.0 / M_PI;
  out.fit.max_residual = worst;
  out.sign = 1;
  out.sign = outward_sign(g, [&](const Vec3& p) { return fit_normal(out, p); });
  return true;
}

}  // namespace

PatchFit fit_patch(const TriMesh& mesh, const std::vector<int>& faces,
                   double part_size, const MeshParams& params) {
  PatchFit out;
  const PatchGeometry g = gather(mesh, faces);
  if (g.normals.empty() || g.points.size() < 3) return out;
  const double floor = params.fit_floor_relative * part_size;
  const double plane_tol =
      std::max(params.plane_tolerance_relative * part_size, floor);
  if (fit_plane(g, plane_tol, out)) return out;
  if (g.points.size() < 6 || g.normals.size() < 3) return out;
  const double tol =
      std::max(params.fit_tolerance_relative * g.diagonal, floor);
  if (fit_cylinder(g, tol, part_size, out)) return out;
  if (fit_cone(g, tol, out)) return out;
  if (fit_sphere(g, tol, out)) return out;
  return PatchFit{};
}

Vec3 fit_normal(const PatchFit& f, const Vec3& p) {
  const Vec3& o = f.fit.origin;
  const Vec3& a = f.fit.axis;
  switch (f.type) {
    case SurfaceType::kPlane:
      return a;
    case SurfaceType::kSphere:
      return f.sign * normalized(p - o);
    case SurfaceType::kCylinder: {
      const Vec3 q = p - o;
      return f.sign * normalized(q - a * dot(q, a));
    }
    case SurfaceType::kCone: {
      const Vec3 q = p - o;
      const Vec3 u = normalized(q - a * dot(q, a));
      if (norm(u) < 0.5) return {};
      const double k = std::tan(f.fit.half_angle_deg * M_PI / 180.0);
      return f.sign * normalized(u - a * k);
    }
    default:
      return {};
  }
}

Vec3 fit_project(const PatchFit& f, const Vec3& p) {
  const Vec3& o = f.fit.origin;
  const Vec3& a = f.fit.axis;
  switch (f.type) {
    case SurfaceType::kPlane:
      return p - a * dot(p - o, a);
    case SurfaceType::kSphere: {
      const Vec3 u = normalized(p - o);
      return norm(u) > 0.5 ? o + u * f.fit.radius : p;
    }
    case SurfaceType::kCylinder: {
      const Vec3 q = p - o;
      const Vec3 foot = o + a * dot(q, a);
      const Vec3 u = normalized(p - foot);
      return norm(u) > 0.5 ? foot + u * f.fit.radius : p;
    }
    case SurfaceType::kCone: {
      const Vec3 q = p - o;
      const double h = dot(q, a);
      const Vec3 radial = q - a * h;
      const double rho = norm(radial);
      if (!(rho > 0)) return p;
      const Vec3 u = radial / rho;
      const double k = std::tan(f.fit.half_angle_deg * M_PI / 180.0);
      return p - (u - a * k) * ((rho - k * h) / (1 + k * k));
    }
    default:
      return p;
  }
}

}  // namespace demold::mesh_detail
