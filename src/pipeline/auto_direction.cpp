// Candidate parting directions and their ranking by the fast path.
#include "demold/auto_direction.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>

#include "demold/accessibility.hpp"
#include "demold/features.hpp"
#include "demold/parting_line.hpp"
#include "demold/rays.hpp"
#include "demold/summary.hpp"

namespace demold {
namespace {

// ±d is one direction: keep the sign that makes the largest component
// positive, so that duplicates compare equal.
Vec3 fold_sign(const Vec3& v) {
  const Vec3 d = normalized(v);
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  const double lead = ax >= ay && ax >= az ? d.x : (ay >= az ? d.y : d.z);
  return lead < 0 ? -d : d;
}

void add_candidate(std::vector<DirectionCandidate>& out, const Vec3& v,
                   const std::string& source) {
  if (!(norm(v) > 1e-12)) return;
  const Vec3 d = fold_sign(v);
  const double same = std::cos(2.0 * M_PI / 180.0);
  for (const DirectionCandidate& c : out)
    if (std::abs(dot(c.direction, d)) > same) return;
  DirectionCandidate c;
  c.direction = d;
  c.source = source;
  out.push_back(c);
}

Vec3 column(const Eigen::Matrix3d& m, int i) {
  return {m(0, i), m(1, i), m(2, i)};
}

// Principal axes of the solid bounded by the closed, outward mesh: the
// second moments by the divergence theorem over tetrahedra to the centroid.
Eigen::Matrix3d inertia_axes(const TaggedMesh& mesh) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Vec3& v : mesh.vertices) c += Eigen::Vector3d(v.x, v.y, v.z);
  if (!mesh.vertices.empty()) c /= static_cast<double>(mesh.vertices.size());
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // ∫ x xᵀ dV
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = mesh.vertices[t[k]];
      p[k] = Eigen::Vector3d(v.x, v.y, v.z) - c;
    }
    const double vol6 = p[0].dot(p[1].cross(p[2]));
    // ∫ over the tetrahedron (0, p0, p1, p2) of x xᵀ.
    const Eigen::Vector3d s = p[0] + p[1] + p[2];
    Eigen::Matrix3d m = s * s.transpose();
    for (int k = 0; k < 3; ++k) m += p[k] * p[k].transpose();
    second += vol6 / 120.0 * m;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(second);
  return eig.eigenvectors();
}

// The axis of a cylinder or cone face: the direction its normals are most
// nearly perpendicular to (least eigenvector of Σ a n nᵀ).
Vec3 revolution_axis(const PartData& part, const FaceData& face) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < face.triangles.size(); ++k) {
    const Vec3 n = exact_normal_at(part.mesh, face, k);
    const Eigen::Vector3d e(n.x, n.y, n.z);
    m += part.mesh.triangle_area(face.triangles[k]) * e * e.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
  return column(eig.eigenvectors(), 0);
}

double off_axis_deg(const Vec3& d) {
  const double lead =
      std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}) / norm(d);
  return std::acos(std::clamp(lead, -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace

int mold_cost(int sliders, int lifters, int bump_offs, int no_action) {
  (void)bump_offs;  // stripped off: no moving core
  return sliders + 2 * lifters + 4 * no_action;
}

std::vector<DirectionCandidate> candidate_directions(const PartData& part) {
  std::vector<DirectionCandidate> out;
  add_candidate(out, {0, 0, 1}, "axis");
  add_candidate(out, {0, 1, 0}, "axis");
  add_candidate(out, {1, 0, 0}, "axis");
  const Eigen::Matrix3d axes = inertia_axes(part.mesh);
  for (int i = 0; i < 3; ++i) add_candidate(out, column(axes, i), "inertia");
  std::vector<const FaceData*> by_area;
  for (const FaceData& f : part.faces)
    if (!f.triangles.empty()) by_area.push_back(&f);
  std::sort(
      by_area.begin(), by_area.end(),
      [](const FaceData* a, const FaceData* b) { return a->area > b->area; });
  int planes = 0, revolutions = 0;
  constexpr int kPlanes = 4, kRevolutions = 3;
  for (const FaceData* f : by_area) {
    if (f->surface == SurfaceType::kPlane && planes < kPlanes) {
      ++planes;
      add_candidate(out,
                    f->triangle_normals.empty()
                        ? part.mesh.triangle_normal(f->triangles.front())
                        : f->triangle_normals.front(),
                    "plane");
    } else if ((f->surface == SurfaceType::kCylinder ||
                f->surface == SurfaceType::kCone) &&
               revolutions < kRevolutions) {
      ++revolutions;
      add_candidate(out, revolution_axis(part, *f),
                    f->surface == SurfaceType::kCylinder ? "cylinder" : "cone");
    }
  }
  return out;
}

AutoDirection choose_direction(const std::vector<PartData>& solids,
                               const SceneParams& scene_params,
                               const AccessParams& access,
                               const FeatureParams& features) {
  AutoDirection out;
  out.used = true;
  std::vector<DirectionCandidate> candidates;
  for (const PartData& part : solids)
    for (const DirectionCandidate& c : candidate_directions(part))
      add_candidate(candidates, c.direction, c.source);
  std::vector<std::unique_ptr<RayScene>> scenes;
  double area = 0;
  for (const PartData& part : solids) {
    scenes.push_back(std::make_unique<RayScene>(part.mesh, scene_params));
    for (const FaceData& f : part.faces) area += f.area;
  }
  for (DirectionCandidate& c : candidates) {
    double blocked = 0;
    c.planar_parting = true;
    for (size_t s = 0; s < solids.size(); ++s) {
      const AccessResult r =
          classify_accessibility(solids[s], *scenes[s], c.direction, access);
      const SolidSummary m = summarize(r, solids[s].graph);
      c.side_core_groups += m.side_core_groups;
      blocked += m.undercut_area_share * m.area;
      const FeatureResult fr =
          recognize_features(solids[s], r, *scenes[s], features);
      c.sliders += fr.sliders;
      c.lifters += fr.lifters;
      c.bump_offs += fr.bump_offs;
      c.no_action += fr.no_action;
      const PartingLine pl = find_parting_line(solids[s], r);
      c.planar_parting &= !pl.loops.empty() &&
                          pl.planar_loops == static_cast<int>(pl.loops.size());
    }
    c.undercut_area_share = area > 0 ? blocked / area : 0;
    c.cost = mold_cost(c.sliders, c.lifters, c.bump_offs, c.no_action);
    c.off_axis_deg = off_axis_deg(c.direction);
  }
  std::stable_sort(
      candidates.begin(), candidates.end(),
      [](const DirectionCandidate& a, const DirectionCandidate& b) {
        if (a.cost != b.cost) return a.cost < b.cost;
        // Shares within 1e-3 tie (sampling noise, a sliver of a face).
        const long ua = std::llround(a.undercut_area_share * 1e3),
                   ub = std::llround(b.undercut_area_share * 1e3);
        if (ua != ub) return ua < ub;
        const long xa = std::lround(a.off_axis_deg),
                   xb = std::lround(b.off_axis_deg);
        if (xa != xb) return xa < xb;
        return a.planar_parting && !b.planar_parting;
      });
  out.ranked = std::move(candidates);
  out.best = out.ranked.empty() ? Vec3{0, 0, 1} : out.ranked.front().direction;
  return out;
}

}  // namespace demold
