// §6.1–§6.3: depressions. Seeds are fully inaccessible or partially
// accessible faces outside the protrusions that are not shadowed only by
// protrusions (those become "additional" faces); each grows over adjacent
// such faces. Fully accessible faces the growth missed are added when they
// are enclosed by the depression and off the convex hull (§6.1.1). The
// bounding edges are ordered into loops; a loop onto a protrusion standing
// in the depression is that protrusion's base (the protrusion becomes a
// child) and no bounding loop. Each loop gets its Appendix B release
// direction, checked with the rays (a nearby direction is searched when it
// fails). A loop whose outer faces are molded by the core or cavity (and
// are off the hull) is a Type-I shut-off (§6.2) when the depression has an
// opening onto the outside elsewhere, or when its own check fails: it is
// reported as a type_i_intersection feature and dropped from the loops.
// The remaining loops and the faces visible along their directions
// classify the depression by the conditions i–vi of §6.3.
#include <algorithm>
#include <cmath>
#include <queue>

#include "features_internal.hpp"

namespace demold::features_detail {
namespace {

bool inaccessible(const FaceAccess& a) {
  return a.access == Access::kFullyInaccessible ||
         a.access == Access::kPartiallyAccessible;
}

/// Whether face f would be accessible along ±d with the faces of `transparent`
/// removed: every probe sample free along its own direction (+d for
/// samples facing +d, -d for those facing -d, either for perpendicular
/// ones), rays passing on through hits on `transparent`. A face under a
/// lug and above a flange is shadowed only by the lug although its rays
/// down meet the flange first (a perpendicular face needs one way out).
bool freed_without(const Context& ctx, FaceId f, const FaceSet& transparent) {
  // The band the classes were found with.
  const double sin_band = std::sin(ctx.access.params.perpendicular_band_deg *
                                   3.14159265358979 / 180.0);
  const float step = static_cast<float>(1e-4 * ctx.size);
  auto free_along = [&](const Vec3& origin, const Vec3& r) {
    Ray ray{origin, r};
    for (int k = 0; k < 64; ++k) {
      const RayHit h = ctx.scene.intersect(ray);
      if (!h.hit()) return true;
      // A facet crossed from behind near the origin: the chordal band of
      // the classification's origin rule (ray_origin.hpp), not a block.
      if (!transparent.count(h.face) && !ctx.origins->chordal_back(ray, h))
        return false;
      ray.t_near = h.t + step;
    }
    return false;
  };
  const auto& samples = ctx.probe_samples[f - 1];
  if (samples.empty()) return false;
  for (const FaceSample& s : samples) {
    const double c = dot(s.normal, ctx.d);
    bool ok;
    if (c > sin_band) {
      ok = free_along(ctx.origins->origin(f - 1, s, ctx.d, false), ctx.d);
    } else if (c < -sin_band) {
      ok = free_along(ctx.origins->origin(f - 1, s, -ctx.d, false), -ctx.d);
    } else {
      const Vec3 o = ctx.origins->origin(f - 1, s, ctx.d, true);
      ok = free_along(o, ctx.d) || free_along(o, -ctx.d);
    }
    if (!ok) return false;
  }
  return true;
}

/// Connected components of `faces` by adjacency.
std::vector<FaceSet> components(const FaceGraph& g, const FaceSet& faces) {
  std::vector<FaceSet> out;
  for (const std::vector<FaceId>& c :
       g.components(std::vector<FaceId>(faces.begin(), faces.end())))
    out.emplace_back(c.begin(), c.end());
  return out;
}

}  // namespace

void recognize_depressions(const Context& ctx,
                           const std::vector<Protrusion>& protrusions,
                           const std::vector<char>& hull,
                           std::vector<Feature>& out, std::vector<int>& owner,
                           FaceSet& additional) {
  const PartData& part = ctx.part;
  const FaceGraph& g = part.graph;
  const FaceId n = static_cast<FaceId>(part.faces.size());
  FaceSet prot;
  std::vector<int> prot_of(n + 1, -1);  // face -> index in protrusions
  for (size_t i = 0; i < protrusions.size(); ++i)
    for (FaceId f : protrusions[i].faces) {
      prot.insert(f);
      prot_of[f] = static_cast<int>(i);
    }

  // Faces shadowed only by protrusions: "additional" (grouped later).
  for (FaceId f = 1; f <= n; ++f) {
    const FaceAccess& a = ctx.fa(f);
    if (prot.count(f) || !inaccessible(a) || a.occluders.empty() ||
        prot.empty())
      continue;
    bool any = false;
    for (FaceId o : a.occluders) any |= prot.count(o) > 0;
    if (any && freed_without(ctx, f, prot)) additional.insert(f);
  }

  std::vector<char> used(n + 1, 0);
  for (FaceId f : prot) used[f] = 1;
  for (FaceId f : additional) used[f] = 1;
  for (FaceId seed = 1; seed <= n; ++seed) {
    if (used[seed] || !inaccessible(ctx.fa(seed))) continue;
    // §6.1: grow over adjacent inaccessible faces.
    FaceSet U = {seed};
    used[seed] = 1;
    std::queue<FaceId> todo;
    todo.push(seed);
    while (!todo.empty()) {
      const FaceId f = todo.front();
      todo.pop();
      for (FaceId o : g.neighbours(f)) {
        if (used[o] || !inaccessible(ctx.fa(o))) continue;
        used[o] = 1;
        U.insert(o);
        todo.push(o);
      }
    }
    // §6.1.1: enclosed fully accessible faces off the hull.
    FaceSet rest;
    for (FaceId f = 1; f <= n; ++f)
      if (!used[f] && !hull[f - 1] && owner[f - 1] == 0) rest.insert(f);
    for (const FaceSet& comp : components(g, rest)) {
      bool enclosed = true;
      for (FaceId f : comp)
        for (FaceId o : g.neighbours(f))
          if (!comp.count(o) && !U.count(o)) enclosed = false;
      if (!enclosed) continue;
      for (FaceId f : comp) {
        U.insert(f);
        used[f] = 1;
      }
    }

    // Bounding loops and their release directions.
    std::vector<bool> closed;
    std::vector<std::vector<uint32_t>> loops =
        order_loops(part, boundary_edges(g, U), &closed);
    std::vector<Vec3> dirs;
    std::vector<FaceSet> visible;
    std::vector<char> passed;
    std::vector<std::vector<uint32_t>> kept;
    std::vector<Feature> type_i;
    const int depression_id = static_cast<int>(out.size()) + 1;
    std::vector<int> standing;  // protrusions standing in U (indices)
    FaceSet inner_prot;         // their faces
    // The candidate loops (protrusion bases dropped), the faces across each
    // and whether these are all molded by the core or cavity.
    std::vector<const std::vector<uint32_t>*> cand;
    std::vector<FaceSet> outers;
    std::vector<char> cc_side;
    for (const auto& loop : loops) {
      // A loop along which U meets the faces of one protrusion alone is
      // that protrusion's base: a protrusion standing in the depression
      // (Fig. 7 FT2, Fig. 11 FT4), not an opening of it. The paper finds
      // the depressions with the protrusions suppressed, so this is no
      // bounding loop of U; the protrusion becomes U's child.
      int k = -2;
      for (uint32_t ei : loop) {
        const GraphEdge& e = g.edges[ei];
        const FaceId o = U.count(e.face_a) ? e.face_b : e.face_a;
        k = (k == -2 || k == prot_of[o]) ? prot_of[o] : -1;
      }
      if (k >= 0) {
        if (std::find(standing.begin(), standing.end(), k) == standing.end())
          standing.push_back(k);
        inner_prot.insert(protrusions[k].faces.begin(),
                          protrusions[k].faces.end());
        continue;
      }
      FaceSet outer;
      bool core_cavity_side = true;
      for (uint32_t ei : loop) {
        const GraphEdge& e = g.edges[ei];
        const FaceId o = U.count(e.face_a) ? e.face_b : e.face_a;
        outer.insert(o);
        const FaceAccess& a = ctx.fa(o);
        core_cavity_side &= a.access == Access::kFullyAccessible &&
                            !hull[o - 1] && !prot.count(o);
      }
      cand.push_back(&loop);
      outers.push_back(std::move(outer));
      cc_side.push_back(core_cavity_side);
    }
    // §6.2: a loop onto faces the core or cavity molds (accessible, off the
    // hull) is a shut-off, not an opening, when U has an opening elsewhere
    // (a loop onto the outside): the side core leaves through that one,
    // whether or not the loop's own direction happens to free U. With no
    // such opening, only the loops whose direction fails are shut-offs.
    const bool has_opening =
        std::find(cc_side.begin(), cc_side.end(), 0) != cc_side.end();
    for (size_t li = 0; li < cand.size(); ++li) {
      const std::vector<uint32_t>& loop = *cand[li];
      Vec3 r;
      if (!appendix_b_direction(ctx, loop, U, r)) continue;
      Vec3 searched = r;
      const bool ok = verify_or_search(ctx, U, searched, {}, cand.size() == 1);
      const FaceSet vis = ok ? U : free_faces_along(ctx, U, r);
      if (cc_side[li] && cand.size() > 1 && (has_opening || !ok)) {
        Feature t;
        t.type = FeatureType::kTypeIIntersection;
        for (FaceId o : outers[li])
          if (owner[o - 1] == 0 && !used[o]) t.faces.push_back(o);
        t.loops.push_back(loop_ids(g, loop));
        t.intersects.push_back(depression_id);
        type_i.push_back(std::move(t));
        continue;
      }
      kept.push_back(loop);
      dirs.push_back(ok ? searched : r);
      visible.push_back(vis);
      passed.push_back(ok);
    }

    Feature dep;
    dep.id = depression_id;
    dep.faces = as_vector(U);
    for (const auto& loop : kept) dep.loops.push_back(loop_ids(g, loop));
    dep.loop_directions = dirs;
    for (FaceId f : U)
      if (ctx.split[f - 1]) dep.split_faces.push_back(f);
    const size_t N = kept.size();
    int full = 0;
    FaceSet uni;
    for (size_t i = 0; i < N; ++i) {
      full += visible[i].size() == U.size();
      uni.insert(visible[i].begin(), visible[i].end());
    }
    std::vector<Feature> extra;  // Type-II children
    auto choose = [&](Feature& f, const FaceSet& faces) {
      // The passing direction with the shortest stroke.
      double best = 1e300;
      for (size_t i = 0; i < N; ++i) {
        if (visible[i].size() != U.size()) continue;
        Feature m;
        measure(ctx, faces, kept, dirs[i], m);
        if (m.stroke < best) {
          best = m.stroke;
          f.release_direction = dirs[i];
        }
      }
      f.has_release = f.verified = true;
    };
    if (full > 0) {
      dep.type = N == 1 ? FeatureType::kBlindDepression
                 : full == static_cast<int>(N)
                     ? FeatureType::kThroughDepression
                     : FeatureType::kThroughDepressionOneSide;
      choose(dep, U);
    } else if (N == 0) {
      // Only shut-off loops, or none at all: try the faces' mean normal.
      dep.type = FeatureType::kBlindDepression;
      Vec3 mean;
      for (FaceId f : U)
        for (const FaceSample& s : part.face(f).samples)
          mean += s.normal * s.weight;
      Vec3 r = normalized(mean);
      if (norm(r) > 0.5 && verify_or_search(ctx, U, r, {}, true)) {
        dep.has_release = dep.verified = true;
        dep.release_direction = r;
      } else {
        dep.no_straight_release = true;
      }
    } else {
      // §6.3 iv–vi.
      FaceSet hidden;
      for (FaceId f : U)
        if (!uni.count(f)) hidden.insert(f);
      // §6.3 v: hidden only by the protrusions standing in U.
      bool split_core = !hidden.empty() && !inner_prot.empty();
      if (split_core) {
        size_t best = 0;
        for (size_t i = 1; i < N; ++i)
          if (visible[i].size() > visible[best].size()) best = i;
        FaceSet occ;
        free_faces_along(ctx, hidden, dirs[best], {}, &occ);
        for (FaceId o : occ) split_core &= inner_prot.count(o) > 0;
        if (occ.empty()) split_core = false;
      }
      if (split_core) {
        dep.type = FeatureType::kSplitCoreDepression;
        dep.no_straight_release = true;
      } else if (!recognize_type_ii(ctx, U, kept, dirs, visible, extra)) {
        dep.type = FeatureType::kBlindDepression;
        dep.no_straight_release = true;
      }
    }
    if (!extra.empty()) {
      // recognize_type_ii made the features of U (parent first).
      const int base = static_cast<int>(out.size());
      for (size_t k = 0; k < extra.size(); ++k) {
        Feature& f = extra[k];
        f.id = base + 1 + static_cast<int>(k);
        if (k > 0 && f.parent == -1) f.parent = base + 1;
      }
      for (size_t k = 1; k < extra.size(); ++k)
        if (extra[k].parent == base + 1)
          extra[0].children.push_back(extra[k].id);
      for (Feature& f : extra) {
        for (FaceId x : f.faces) owner[x - 1] = f.id;
        out.push_back(std::move(f));
      }
    } else {
      if (dep.has_release) measure(ctx, U, kept, dep.release_direction, dep);
      for (FaceId x : U) owner[x - 1] = dep.id;
      out.push_back(std::move(dep));
    }
    // The protrusions standing in U are children of its (parent) feature;
    // they are the first features of `out`, in the order of `protrusions`.
    for (int k : standing) {
      out[k].parent = depression_id;
      out[depression_id - 1].children.push_back(k + 1);
    }
    for (Feature& t : type_i) {
      t.id = static_cast<int>(out.size()) + 1;
      out[depression_id - 1].intersects.push_back(t.id);
      // A face across two shut-off loops belongs to the first.
      std::vector<FaceId> mine;
      for (FaceId x : t.faces) {
        if (owner[x - 1] != 0) continue;
        owner[x - 1] = t.id;
        used[x] = 1;
        mine.push_back(x);
      }
      t.faces = std::move(mine);
      out.push_back(std::move(t));
    }
  }
}

}  // namespace demold::features_detail
