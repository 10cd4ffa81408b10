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

namespace {

/// Faces shadowed only by protrusions: "additional" (grouped later). A face
/// counts where one of its occluders is a protrusion and it is freed with
/// the protrusions taken away.
FaceSet shadowed_by_protrusions_only(const Context& ctx, const FaceSet& prot) {
  FaceSet additional;
  const FaceId n = static_cast<FaceId>(ctx.part.faces.size());
  for (FaceId f = 1; f <= n; ++f) {
    const FaceAccess& a = ctx.fa(f);
    if (prot.count(f) || !inaccessible(a) || a.occluders.empty() ||
        prot.empty())
      continue;
    bool any = false;
    for (FaceId o : a.occluders) any |= prot.count(o) > 0;
    if (any && freed_without(ctx, f, prot)) additional.insert(f);
  }
  return additional;
}

/// §6.1: the depression grown from `seed` over adjacent inaccessible faces
/// not yet `used`; §6.1.1: with the fully accessible faces off the hull and
/// of no feature that it encloses. Marks its faces used.
FaceSet grow_depression(const Context& ctx, FaceId seed,
                        const std::vector<char>& hull,
                        const std::vector<int>& owner,
                        std::vector<char>& used) {
  const FaceGraph& g = ctx.part.graph;
  const FaceId n = static_cast<FaceId>(ctx.part.faces.size());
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
  return U;
}

/// The protrusions of the part, by face.
struct ProtrusionFaces {
  FaceSet faces;
  std::vector<int> of;  ///< face -> index in protrusions, -1: none
};

/// What a depression's bounding loops give.
struct DepressionLoops {
  std::vector<std::vector<uint32_t>> kept;  ///< bounding loops
  std::vector<Vec3> dirs;                   ///< their release directions
  std::vector<FaceSet> visible;  ///< faces of U free along each direction
  std::vector<Feature> type_i;   ///< the shut-offs (§6.2), ids unset
  std::vector<int> standing;     ///< protrusions standing in U (indices)
  FaceSet inner_prot;            ///< their faces
};

/// The bounding loops of U and their Appendix B release directions. A loop
/// along which U meets the faces of one protrusion alone is that
/// protrusion's base: a protrusion standing in the depression (Fig. 7 FT2,
/// Fig. 11 FT4), not an opening of it. The paper finds the depressions with
/// the protrusions suppressed, so this is no bounding loop of U; the
/// protrusion becomes U's child. §6.2: a loop onto faces the core or cavity
/// molds (accessible, off the hull) is a shut-off, not an opening, when U
/// has an opening elsewhere (a loop onto the outside): the side core leaves
/// through that one, whether or not the loop's own direction happens to
/// free U. With no such opening, only the loops whose direction fails are
/// shut-offs (tests/datasets/test_labelled_features.cpp).
DepressionLoops depression_loops(const Context& ctx, const FaceSet& U,
                                 const std::vector<Protrusion>& protrusions,
                                 const ProtrusionFaces& prot,
                                 const std::vector<char>& hull,
                                 const std::vector<int>& owner,
                                 const std::vector<char>& used,
                                 int depression_id) {
  const FaceGraph& g = ctx.part.graph;
  std::vector<bool> closed;
  const std::vector<std::vector<uint32_t>> loops =
      order_loops(ctx.part, boundary_edges(g, U), &closed);
  DepressionLoops out;
  // The candidate loops (protrusion bases dropped), the faces across each
  // and whether these are all molded by the core or cavity.
  std::vector<const std::vector<uint32_t>*> cand;
  std::vector<FaceSet> outers;
  std::vector<char> cc_side;
  for (const auto& loop : loops) {
    int k = -2;
    for (uint32_t ei : loop) {
      const GraphEdge& e = g.edges[ei];
      const FaceId o = U.count(e.face_a) ? e.face_b : e.face_a;
      k = (k == -2 || k == prot.of[o]) ? prot.of[o] : -1;
    }
    if (k >= 0) {
      if (std::find(out.standing.begin(), out.standing.end(), k) ==
          out.standing.end())
        out.standing.push_back(k);
      out.inner_prot.insert(protrusions[k].faces.begin(),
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
                          !hull[o - 1] && !prot.faces.count(o);
    }
    cand.push_back(&loop);
    outers.push_back(std::move(outer));
    cc_side.push_back(core_cavity_side);
  }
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
      out.type_i.push_back(std::move(t));
      continue;
    }
    out.kept.push_back(loop);
    out.dirs.push_back(ok ? searched : r);
    out.visible.push_back(vis);
  }
  return out;
}

/// §6.3: the depression's type and release from its loops. Seen whole along
/// some loop's direction: blind (one loop), through (every loop) or through
/// from one side, released along the passing direction with the shortest
/// stroke. No loop left: the faces' mean normal, if it frees them. Else
/// split-core where only the protrusions standing in U hide the rest
/// (§6.3 v), Type-II where recognize_type_ii finds it (its features in
/// `type_ii`, parent first), else blind with no straight release.
void classify_depression(const Context& ctx, const FaceSet& U,
                         const DepressionLoops& L, Feature& dep,
                         std::vector<Feature>& type_ii) {
  const size_t N = L.kept.size();
  int full = 0;
  FaceSet uni;
  for (size_t i = 0; i < N; ++i) {
    full += L.visible[i].size() == U.size();
    uni.insert(L.visible[i].begin(), L.visible[i].end());
  }
  if (full > 0) {
    dep.type = N == 1 ? FeatureType::kBlindDepression
               : full == static_cast<int>(N)
                   ? FeatureType::kThroughDepression
                   : FeatureType::kThroughDepressionOneSide;
    double best = 1e300;
    for (size_t i = 0; i < N; ++i) {
      if (L.visible[i].size() != U.size()) continue;
      Feature m;
      measure(ctx, U, L.kept, L.dirs[i], m);
      if (m.stroke < best) {
        best = m.stroke;
        dep.release_direction = L.dirs[i];
      }
    }
    dep.has_release = dep.verified = true;
    return;
  }
  if (N == 0) {
    dep.type = FeatureType::kBlindDepression;
    Vec3 mean;
    for (FaceId f : U)
      for (const FaceSample& s : ctx.part.face(f).samples)
        mean += s.normal * s.weight;
    Vec3 r = normalized(mean);
    if (norm(r) > 0.5 && verify_or_search(ctx, U, r, {}, true)) {
      dep.has_release = dep.verified = true;
      dep.release_direction = r;
    } else {
      dep.no_straight_release = true;
    }
    return;
  }
  FaceSet hidden;
  for (FaceId f : U)
    if (!uni.count(f)) hidden.insert(f);
  bool split_core = !hidden.empty() && !L.inner_prot.empty();
  if (split_core) {
    size_t best = 0;
    for (size_t i = 1; i < N; ++i)
      if (L.visible[i].size() > L.visible[best].size()) best = i;
    FaceSet occ;
    free_faces_along(ctx, hidden, L.dirs[best], {}, &occ);
    for (FaceId o : occ) split_core &= L.inner_prot.count(o) > 0;
    if (occ.empty()) split_core = false;
  }
  if (split_core) {
    dep.type = FeatureType::kSplitCoreDepression;
    dep.no_straight_release = true;
  } else if (!recognize_type_ii(ctx, U, L.kept, L.dirs, L.visible, type_ii)) {
    dep.type = FeatureType::kBlindDepression;
    dep.no_straight_release = true;
  }
}

/// Appends the depression's features to `out` and marks their faces in
/// `owner`: the Type-II features (parent first), or the depression; the
/// protrusions standing in U become children of its (parent) feature (they
/// are the first features of `out`, in the order of `protrusions`); then
/// the shut-offs, a face across two of them belonging to the first.
void emit_depression(const FaceSet& U, Feature dep,
                     std::vector<Feature> type_ii, DepressionLoops& L,
                     const Context& ctx, std::vector<Feature>& out,
                     std::vector<int>& owner, std::vector<char>& used) {
  const int depression_id = dep.id;
  if (!type_ii.empty()) {
    const int base = static_cast<int>(out.size());
    for (size_t k = 0; k < type_ii.size(); ++k) {
      Feature& f = type_ii[k];
      f.id = base + 1 + static_cast<int>(k);
      if (k > 0 && f.parent == -1) f.parent = base + 1;
    }
    for (size_t k = 1; k < type_ii.size(); ++k)
      if (type_ii[k].parent == base + 1)
        type_ii[0].children.push_back(type_ii[k].id);
    for (Feature& f : type_ii) {
      for (FaceId x : f.faces) owner[x - 1] = f.id;
      out.push_back(std::move(f));
    }
  } else {
    if (dep.has_release) measure(ctx, U, L.kept, dep.release_direction, dep);
    for (FaceId x : U) owner[x - 1] = dep.id;
    out.push_back(std::move(dep));
  }
  for (int k : L.standing) {
    out[k].parent = depression_id;
    out[depression_id - 1].children.push_back(k + 1);
  }
  for (Feature& t : L.type_i) {
    t.id = static_cast<int>(out.size()) + 1;
    out[depression_id - 1].intersects.push_back(t.id);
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

}  // namespace

void recognize_depressions(const Context& ctx,
                           const std::vector<Protrusion>& protrusions,
                           const std::vector<char>& hull,
                           std::vector<Feature>& out, std::vector<int>& owner,
                           FaceSet& additional) {
  const PartData& part = ctx.part;
  const FaceId n = static_cast<FaceId>(part.faces.size());
  ProtrusionFaces prot;
  prot.of.assign(n + 1, -1);
  for (size_t i = 0; i < protrusions.size(); ++i)
    for (FaceId f : protrusions[i].faces) {
      prot.faces.insert(f);
      prot.of[f] = static_cast<int>(i);
    }
  const FaceSet shadowed = shadowed_by_protrusions_only(ctx, prot.faces);
  additional.insert(shadowed.begin(), shadowed.end());

  std::vector<char> used(n + 1, 0);
  for (FaceId f : prot.faces) used[f] = 1;
  for (FaceId f : additional) used[f] = 1;
  for (FaceId seed = 1; seed <= n; ++seed) {
    if (used[seed] || !inaccessible(ctx.fa(seed))) continue;
    const FaceSet U = grow_depression(ctx, seed, hull, owner, used);
    const int depression_id = static_cast<int>(out.size()) + 1;
    DepressionLoops L = depression_loops(ctx, U, protrusions, prot, hull, owner,
                                         used, depression_id);
    Feature dep;
    dep.id = depression_id;
    dep.faces = as_vector(U);
    for (const auto& loop : L.kept)
      dep.loops.push_back(loop_ids(part.graph, loop));
    dep.loop_directions = L.dirs;
    for (FaceId f : U)
      if (ctx.split[f - 1]) dep.split_faces.push_back(f);
    std::vector<Feature> type_ii;
    classify_depression(ctx, U, L, dep, type_ii);
    emit_depression(U, std::move(dep), std::move(type_ii), L, ctx, out, owner,
                    used);
  }
}

}  // namespace demold::features_detail
