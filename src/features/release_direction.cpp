// Appendix B: the release direction of an undercut from one of its edge
// loops, then its check with the rays (every face of the undercut fully
// accessible along it, Fig. 18g) and, when it fails, a search of the
// directions around it.
//
// Appendix B in short: at the points of the loop the normals of the faces
// inside the loop are taken in loop order; the cross product of two
// successive (non-parallel) normals is a direction along which both faces
// slide; the release direction is the "centre" of these cross products.
// The paper finds the centre by two planar projections; here it is the
// principal axis of the cross products (the unit r maximising the sum of
// (c.r)^2), which coincides with the paper's centre when the cross
// products are symmetric about it and needs no choice of planes. Loops
// whose normals never turn (fewer than two usable cross products) fall
// back on the direction most perpendicular to all the normals, and then
// on their mean. The sign points from the faces inside out through the
// loop.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

#include "features_internal.hpp"

namespace demold::features_detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d E(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 V(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// Unit vectors perpendicular to r.
void basis(const Vec3& r, Vec3& u, Vec3& v) {
  const Vec3 a = std::abs(r.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  u = normalized(cross(r, a));
  v = cross(r, u);
}

}  // namespace

void prepare_probe_samples(Context& ctx) {
  const PartData& part = ctx.part;
  const size_t n = part.faces.size();
  ctx.probe_samples.assign(n, {});
  ctx.split.assign(n, 0);
  const double sin_band =
      std::sin(ctx.access.params.perpendicular_band_deg * kPi / 180.0);
  for (size_t f = 0; f < n; ++f) {
    const auto& all = part.faces[f].samples;
    std::vector<FaceSample> interior;
    for (const FaceSample& s : all)
      if (s.interior()) interior.push_back(s);
    const FaceAccess& a = ctx.access.faces[f];
    if (ctx.params.split_poba_faces &&
        a.boundary == Boundary::kPartialOuterBoundaryAccessible &&
        !interior.empty()) {
      // Beyond the paper: the face is split into the samples blocked along
      // its own direction (the inaccessible sub-face the side core molds)
      // and the free ones (left to the core or cavity).
      std::vector<Ray> rays;
      std::vector<size_t> which;
      for (size_t i = 0; i < interior.size(); ++i) {
        const double c = dot(interior[i].normal, ctx.d);
        if (std::abs(c) < 1e-3) continue;
        const Vec3 dir = c > 0 ? ctx.d : -ctx.d;
        rays.push_back(
            Ray{ctx.origins->origin(static_cast<uint32_t>(f), interior[i], dir,
                                    std::abs(c) <= sin_band),
                dir});
        which.push_back(i);
      }
      std::vector<RayHit> hits;
      ctx.origins->trace(ctx.scene, rays, hits);
      std::vector<FaceSample> blocked;
      for (size_t k = 0; k < hits.size(); ++k)
        if (hits[k].hit()) blocked.push_back(interior[which[k]]);
      if (!blocked.empty() && blocked.size() < interior.size()) {
        interior = std::move(blocked);
        ctx.split[f] = 1;
      }
    }
    const size_t cap =
        static_cast<size_t>(std::max(1, ctx.params.verify_samples_per_face));
    if (interior.size() > cap) {
      std::vector<FaceSample> picked;
      for (size_t k = 0; k < cap; ++k)
        picked.push_back(interior[k * interior.size() / cap]);
      interior = std::move(picked);
    }
    ctx.probe_samples[f] = std::move(interior);
  }
}

bool appendix_b_direction(const Context& ctx, const std::vector<uint32_t>& loop,
                          const FaceSet& inside, Vec3& direction,
                          bool away_from_loop) {
  const FaceGraph& g = ctx.part.graph;
  std::vector<Vec3> normals;  // inside normals in loop order
  Vec3 loop_centre;
  int loop_points = 0;
  for (uint32_t ei : loop) {
    const GraphEdge& e = g.edges[ei];
    const bool a_inside = inside.count(e.face_a) > 0;
    const std::vector<Vec3>& ns = a_inside ? e.normals_a : e.normals_b;
    for (size_t k = 0; k < e.polyline.size(); ++k) {
      loop_centre += e.polyline[k];
      ++loop_points;
      if (k < ns.size() && norm(ns[k]) > 0.5) normals.push_back(ns[k]);
    }
  }
  if (normals.empty() || loop_points == 0) return false;
  loop_centre = loop_centre / loop_points;

  const double sin_parallel = std::sin(2.0 * kPi / 180.0);
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero(), N = Eigen::Matrix3d::Zero();
  int crosses = 0;
  for (size_t k = 0; k < normals.size(); ++k) {
    N += E(normals[k]) * E(normals[k]).transpose();
    const Vec3 c = cross(normals[k], normals[(k + 1) % normals.size()]);
    if (norm(c) < sin_parallel) continue;  // parallel or opposite pair
    const Eigen::Vector3d cu = E(normalized(c));
    C += cu * cu.transpose();
    ++crosses;
  }
  Vec3 r;
  if (crosses >= 2) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    r = V(es.eigenvectors().col(2));
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(N);
    const auto ev = es.eigenvalues();
    if (ev(0) < 0.05 * ev(2)) {
      r = V(es.eigenvectors().col(0));
    } else {
      Vec3 mean;
      for (const Vec3& n : normals) mean += n;
      r = normalized(mean);
    }
  }
  if (norm(r) < 0.5) return false;
  r = normalized(r);

  // Out of the faces inside, through the loop (a depression's side core
  // leaves through its opening); for a protrusion from its base loop out
  // to its faces (its side core slides off the protrusion). The faces'
  // mean normal points that way in both cases.
  Vec3 centre, mean_normal;
  double weight = 0;
  for (FaceId f : inside) {
    for (const FaceSample& s : ctx.part.face(f).samples) {
      if (!s.interior()) continue;
      centre += s.point * s.weight;
      mean_normal += s.normal * s.weight;
      weight += s.weight;
    }
  }
  double sense = 0;
  if (weight > 0) {
    centre = centre / weight;
    sense =
        dot(r, away_from_loop ? centre - loop_centre : loop_centre - centre);
    if (std::abs(sense) < 1e-3 * ctx.size) sense = dot(r, mean_normal);
  }
  direction = sense < 0 ? -r : r;
  return true;
}

std::map<FaceId, std::vector<char>> free_samples_along(
    const Context& ctx, const FaceSet& faces, const Vec3& r,
    const FaceSet& ignore, FaceSet* occluders, int max_samples) {
  const double sin_band = std::sin(ctx.params.release_band_deg * kPi / 180.0);
  std::vector<Ray> rays;
  std::vector<std::pair<FaceId, size_t>> ray_sample;
  std::map<FaceId, std::vector<char>> out;
  for (FaceId f : faces) {
    const auto& samples = ctx.probe_samples[f - 1];
    const size_t n = samples.size();
    const size_t take = max_samples > 0 ? std::min<size_t>(n, max_samples) : n;
    std::vector<char>& flags = out[f];
    flags.assign(take, 0);
    for (size_t k = 0; k < take; ++k) {
      const FaceSample& s = samples[k * n / take];
      const double c = dot(s.normal, r);
      // Facing away from r: the side core cannot mold it.
      if (c < -sin_band) continue;
      // The classification's origin rule (ray_origin.hpp): a release is
      // verified from where the classes were found.
      rays.push_back(Ray{ctx.origins->origin(f - 1, s, r, c <= sin_band), r});
      ray_sample.push_back({f, k});
    }
  }
  std::vector<RayHit> hits;
  ctx.origins->trace(ctx.scene, rays, hits);
  for (size_t i = 0; i < hits.size(); ++i) {
    const bool blocked = hits[i].hit() && !ignore.count(hits[i].face);
    if (blocked && occluders) occluders->insert(hits[i].face);
    out[ray_sample[i].first][ray_sample[i].second] = !blocked;
  }
  return out;
}

FaceSet free_faces_along(const Context& ctx, const FaceSet& faces,
                         const Vec3& r, const FaceSet& ignore,
                         FaceSet* occluders, int max_samples) {
  FaceSet out;
  for (const auto& [f, flags] :
       free_samples_along(ctx, faces, r, ignore, occluders, max_samples)) {
    const size_t p = flags.size();
    const size_t free = std::count(flags.begin(), flags.end(), 1);
    if (p == 0 || free >= ctx.params.verify_free_share * p - 1e-9)
      out.insert(f);
  }
  return out;
}

bool all_free_along(const Context& ctx, const FaceSet& faces, const Vec3& r,
                    const FaceSet& ignore, int max_samples) {
  const double sin_band = std::sin(ctx.params.release_band_deg * kPi / 180.0);
  // Per face: its probed samples (free_samples_along's stride) and how many
  // may be blocked or face away with the face still free.
  struct Probe {
    FaceId face;
    const std::vector<FaceSample>* samples;
    size_t n, take, not_free = 0;
    double allowed;
  };
  std::vector<Probe> probes;
  for (FaceId f : faces) {
    const auto& samples = ctx.probe_samples[f - 1];
    const size_t n = samples.size();
    const size_t take = max_samples > 0 ? std::min<size_t>(n, max_samples) : n;
    probes.push_back({f, &samples, n, take, 0,
                      take - ctx.params.verify_free_share * take + 1e-9});
  }
  // Rounds: every 64th probed sample, then every 16th, 4th, the rest. A
  // sample's verdict does not depend on the others, so the order only
  // changes how soon a face that is not free is found.
  constexpr size_t kStrides[] = {64, 16, 4, 1};
  std::vector<Ray> rays;
  std::vector<size_t> ray_probe;
  std::vector<RayHit> hits;
  for (size_t round = 0; round < 4; ++round) {
    rays.clear();
    ray_probe.clear();
    for (size_t i = 0; i < probes.size(); ++i) {
      Probe& p = probes[i];
      for (size_t k = 0; k < p.take; k += kStrides[round]) {
        if (round > 0 && k % kStrides[round - 1] == 0) continue;
        const FaceSample& s = (*p.samples)[k * p.n / p.take];
        const double c = dot(s.normal, r);
        if (c < -sin_band) {  // facing away from r: never free
          ++p.not_free;
          continue;
        }
        // The classification's origin rule, as free_samples_along.
        rays.push_back(
            Ray{ctx.origins->origin(p.face - 1, s, r, c <= sin_band), r});
        ray_probe.push_back(i);
      }
    }
    ctx.origins->trace(ctx.scene, rays, hits);
    for (size_t k = 0; k < hits.size(); ++k)
      if (hits[k].hit() && !ignore.count(hits[k].face))
        ++probes[ray_probe[k]].not_free;
    for (const Probe& p : probes)
      if (p.not_free > p.allowed) return false;
  }
  return true;
}

bool samples_covered(const Context& ctx, const FaceSet& faces,
                     const std::vector<Vec3>& dirs) {
  std::map<FaceId, std::vector<char>> any;
  for (const Vec3& r : dirs) {
    for (const auto& [f, flags] :
         free_samples_along(ctx, faces, r, {}, nullptr, 0)) {
      std::vector<char>& a = any[f];
      if (a.empty()) a.assign(flags.size(), 0);
      for (size_t k = 0; k < flags.size(); ++k) a[k] |= flags[k];
    }
  }
  for (const auto& [f, a] : any)
    if (std::count(a.begin(), a.end(), 0) > 0) return false;
  return !any.empty();
}

bool verify_or_search(const Context& ctx, const FaceSet& faces, Vec3& r,
                      const FaceSet& ignore, bool single_opening) {
  if (all_free_along(ctx, faces, r, ignore)) return true;
  Vec3 u, v;
  basis(r, u, v);
  // A candidate frees the faces: first on 12 samples a face (cheap
  // rejection), then on all of them.
  auto frees = [&](const Vec3& c) {
    return all_free_along(ctx, faces, c, ignore, 12) &&
           all_free_along(ctx, faces, c, ignore);
  };
  for (double deg : ctx.params.search_angles_deg) {
    const double a = deg * kPi / 180.0;
    for (int k = 0; k < ctx.params.search_azimuths; ++k) {
      const double az = 2 * kPi * k / ctx.params.search_azimuths;
      const Vec3 c =
          normalized(r * std::cos(a) +
                     (u * std::cos(az) + v * std::sin(az)) * std::sin(a));
      if (frees(c)) {
        r = c;
        return true;
      }
    }
  }
  if (!ctx.params.search_axes) return false;
  // Last, the directions side cores are usually built along: the part's
  // axes and the diagonals between them (26 directions) on the Appendix B
  // direction's side, nearest first. They reach features whose loops give a
  // poor first direction (a loop over several walls at odd angles).
  std::vector<Vec3> axes;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z)
          axes.push_back(normalized(Vec3{double(x), double(y), double(z)}));
  const Vec3 first = r;
  std::sort(axes.begin(), axes.end(), [&](const Vec3& a, const Vec3& b) {
    return dot(a, first) > dot(b, first);
  });
  for (const Vec3& c : axes) {
    // Out through the loop the search started from, not back through
    // another opening (which that opening's own direction covers).
    if (!single_opening && dot(c, first) <= 0) break;
    if (frees(c)) {
      r = c;
      return true;
    }
  }
  return false;
}

void measure(const Context& ctx, const FaceSet& faces,
             const std::vector<std::vector<uint32_t>>& loops, const Vec3& r,
             Feature& f) {
  double lo = 1e300, hi = -1e300, open = -1e300, area = 0;
  for (FaceId id : faces) {
    const FaceData& face = ctx.part.face(id);
    for (const FaceSample& s : face.samples) {
      lo = std::min(lo, dot(s.point, r));
      hi = std::max(hi, dot(s.point, r));
    }
    for (size_t k = 0; k < face.triangles.size(); ++k) {
      const Vec3 n = exact_normal_at(ctx.part.mesh, face, k);
      area += std::max(0.0, dot(n, r)) *
              ctx.part.mesh.triangle_area(face.triangles[k]);
    }
  }
  for (const auto& loop : loops)
    for (uint32_t ei : loop)
      for (const Vec3& p : ctx.part.graph.edges[ei].polyline) {
        open = std::max(open, dot(p, r));
      }
  if (lo > hi) return;
  if (open < lo) open = hi;
  // The side core's cross-section: the largest opening loop projected on
  // the plane normal to r (a through hole's walls, parallel to r, project
  // to nothing by themselves).
  Vec3 u, v;
  basis(r, u, v);
  auto shoelace = [&](const std::vector<Vec3>& pts, size_t from, size_t to) {
    // Area of pts[from..to), closed by its chord, projected on (u, v).
    double twice = 0;
    for (size_t k = from; k < to; ++k) {
      const Vec3& a = pts[k];
      const Vec3& b = pts[k + 1 < to ? k + 1 : from];
      twice += dot(a, u) * dot(b, v) - dot(b, u) * dot(a, v);
    }
    return 0.5 * std::abs(twice);
  };
  for (const auto& loop : loops) {
    std::vector<Vec3> pts;
    std::vector<size_t> starts;  // where each edge's points begin in pts
    for (uint32_t ei : loop) {
      const std::vector<Vec3>& pl = ctx.part.graph.edges[ei].polyline;
      if (pl.empty()) continue;
      if (!pts.empty() && starts.size() == 1) {
        // Second edge: turn the first one round if it ran backwards.
        const double to_front = std::min(norm(pl.front() - pts.front()),
                                         norm(pl.back() - pts.front()));
        const double to_back = std::min(norm(pl.front() - pts.back()),
                                        norm(pl.back() - pts.back()));
        if (to_front < to_back) std::reverse(pts.begin(), pts.end());
      }
      starts.push_back(pts.size());
      const bool reverse = !pts.empty() && norm(pl.back() - pts.back()) <
                                               norm(pl.front() - pts.back());
      if (reverse)
        pts.insert(pts.end(), pl.rbegin(), pl.rend());
      else
        pts.insert(pts.end(), pl.begin(), pl.end());
    }
    area = std::max(area, shoelace(pts, 0, pts.size()));
    // A saddle loop (a T-slot's: down one end of the slot, along an edge
    // parallel to r, back up the other end) projects onto itself, to no
    // area. Split at its edges along r (they project to points): each run
    // of edges between them, closed by its chord (where the side core shuts
    // off), is an outline of the core's cross-section.
    std::vector<char> along(starts.size(), 0);
    bool any_along = false;
    for (size_t k = 0; k < starts.size(); ++k) {
      const size_t b = starts[k],
                   e = k + 1 < starts.size() ? starts[k + 1] : pts.size();
      double length = 0, spread = 0;
      for (size_t i = b; i + 1 < e; ++i) length += norm(pts[i + 1] - pts[i]);
      for (size_t i = b; i < e; ++i) {
        const Vec3 q = pts[i] - pts[b];
        spread = std::max(spread, norm(q - r * dot(q, r)));
      }
      along[k] = length > 0 && spread < 0.02 * length;
      any_along |= along[k];
    }
    if (!any_along) continue;
    const size_t m = starts.size();
    size_t first = 0;
    while (!along[first]) ++first;
    std::vector<Vec3> run;
    for (size_t step = 1; step <= m; ++step) {
      const size_t k = (first + step) % m;
      if (along[k]) {
        if (run.size() >= 3)
          area = std::max(area, shoelace(run, 0, run.size()));
        run.clear();
        continue;
      }
      const size_t b = starts[k], e = k + 1 < m ? starts[k + 1] : pts.size();
      run.insert(run.end(), pts.begin() + b, pts.begin() + e);
    }
  }
  // Depth: extent of the faces along r. Stroke: from the deepest point of
  // the faces to the outermost point of the opening loops, which the side
  // core's molding surface must pass to come free (the rays checked that
  // nothing beyond the opening stands in the way).
  f.depth = hi - lo;
  f.stroke = std::max(open, hi) - lo;
  f.projected_area = area;
}

}  // namespace demold::features_detail
