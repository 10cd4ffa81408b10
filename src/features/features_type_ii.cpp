// §6.4: Type-II intersections. The faces of the depression U hidden along
// the release direction of its best loop are grouped by adjacency, with the
// faces sharing concave edges with a group added to it. A group whose edges
// to the rest of U are all convex and close into loops is a bounded child:
// it gets its own release direction (Appendix B on the convex loop, checked
// with the parent's faces not blocking, since the paper does not check the
// retraction space inside the parent either) and is blind or through
// depending on whether it reaches a bounding loop of U. Without such a
// loop, and when the loops' visible sets cover U (§6.3 iv), the depression
// is an unbounded Type-II, reported with the directions of its loops.

#include "features_internal.hpp"

namespace demold::features_detail {

bool recognize_type_ii(const Context& ctx, const FaceSet& U,
                       const std::vector<std::vector<uint32_t>>& loops,
                       const std::vector<Vec3>& dirs,
                       const std::vector<FaceSet>& visible,
                       std::vector<Feature>& out) {
  const PartData& part = ctx.part;
  const FaceGraph& g = part.graph;
  if (loops.empty()) return false;
  size_t best = 0;
  for (size_t i = 1; i < visible.size(); ++i)
    if (visible[i].size() > visible[best].size()) best = i;
  FaceSet uni;
  for (const FaceSet& v : visible) uni.insert(v.begin(), v.end());
  const bool covered = uni.size() == U.size() || samples_covered(ctx, U, dirs);

  FaceSet hidden;
  for (FaceId f : U)
    if (!visible[best].count(f)) hidden.insert(f);
  // Groups of hidden faces, grown by concave neighbours within U.
  std::vector<FaceSet> groups;
  for (const std::vector<FaceId>& comp :
       g.components(std::vector<FaceId>(hidden.begin(), hidden.end()))) {
    const FaceSet grp(comp.begin(), comp.end());
    FaceSet grown = grp;
    for (FaceId f : grp)
      for (uint32_t ei : g.incident[f]) {
        const GraphEdge& e = g.edges[ei];
        const FaceId o = e.face_a == f ? e.face_b : e.face_a;
        if (U.count(o) && e.convexity == Convexity::kConcave) grown.insert(o);
      }
    groups.push_back(grown);
  }

  const FaceSet bounding_faces = [&] {
    FaceSet s;
    for (const auto& loop : loops)
      for (uint32_t ei : loop) {
        s.insert(g.edges[ei].face_a);
        s.insert(g.edges[ei].face_b);
      }
    return s;
  }();

  std::vector<Feature> children;
  FaceSet parent = U;
  bool bounded = !groups.empty();
  for (const FaceSet& grp : groups) {
    std::vector<uint32_t> sep;
    bool convex = true;
    for (uint32_t ei = 0; ei < g.edges.size(); ++ei) {
      const GraphEdge& e = g.edges[ei];
      const bool a = grp.count(e.face_a), b = grp.count(e.face_b);
      if (a == b) continue;
      const FaceId o = a ? e.face_b : e.face_a;
      if (!U.count(o)) continue;
      sep.push_back(ei);
      convex &= e.convexity == Convexity::kConvex;
    }
    std::vector<bool> closed;
    const auto sep_loops = order_loops(part, sep, &closed);
    bool all_closed = !sep_loops.empty();
    for (bool c : closed) all_closed = all_closed && c;
    if (sep.empty() || !convex || !all_closed || grp.size() == U.size()) {
      bounded = false;
      break;
    }
    Feature child;
    child.type = FeatureType::kBoundedTypeII;
    child.faces = as_vector(grp);
    child.parent = -1;
    for (const auto& l : sep_loops) child.loops.push_back(loop_ids(g, l));
    bool through = false;
    for (FaceId f : grp) through |= bounding_faces.count(f) > 0;
    child.child_kind = through ? "through" : "blind";
    FaceSet others;
    for (FaceId f : U)
      if (!grp.count(f)) others.insert(f);
    // §6.4: a through child is checked along the release direction of the
    // bounding loop of U it reaches (it leaves through that opening); a
    // blind one along the direction of its convex loop.
    bool released = false;
    if (through)
      for (size_t i = 0; i < loops.size() && !released; ++i) {
        bool reaches = false;
        for (uint32_t ei : loops[i])
          reaches |= grp.count(g.edges[ei].face_a) > 0 ||
                     grp.count(g.edges[ei].face_b) > 0;
        Vec3 r = dirs[i];
        if (!reaches || !verify_or_search(ctx, grp, r, others)) continue;
        child.loop_directions.push_back(dirs[i]);
        child.has_release = child.verified = released = true;
        child.release_direction = r;
        measure(ctx, grp, {loops[i]}, r, child);
      }
    Vec3 r;
    if (!released && appendix_b_direction(ctx, sep_loops[0], grp, r)) {
      child.loop_directions.push_back(r);
      if (verify_or_search(ctx, grp, r, others)) {
        child.has_release = child.verified = released = true;
        child.release_direction = r;
        measure(ctx, grp, sep_loops, r, child);
      }
    }
    child.no_straight_release = !released;
    for (FaceId f : grp) parent.erase(f);
    for (FaceId f : grp)
      if (ctx.split[f - 1]) child.split_faces.push_back(f);
    children.push_back(std::move(child));
  }

  if (bounded && !parent.empty()) {
    Feature p;
    p.type = FeatureType::kBoundedTypeII;
    p.faces = as_vector(parent);
    for (const auto& l : loops) p.loops.push_back(loop_ids(g, l));
    p.loop_directions = dirs;
    for (FaceId f : parent)
      if (ctx.split[f - 1]) p.split_faces.push_back(f);
    Vec3 r = dirs[best];
    if (verify_or_search(ctx, parent, r)) {
      p.has_release = p.verified = true;
      p.release_direction = r;
      measure(ctx, parent, loops, r, p);
    } else {
      p.no_straight_release = true;
    }
    out.push_back(std::move(p));
    for (Feature& c : children) out.push_back(std::move(c));
    return true;
  }
  if (!covered || loops.size() < 2) return false;
  Feature u;
  u.type = FeatureType::kUnboundedTypeII;
  u.faces = as_vector(U);
  for (const auto& l : loops) u.loops.push_back(loop_ids(g, l));
  u.loop_directions = dirs;
  for (FaceId f : U)
    if (ctx.split[f - 1]) u.split_faces.push_back(f);
  // Each side core pulls along its own loop's direction: the faces free
  // along it are that core's share (every face is in one: U is covered).
  u.has_release = true;
  u.release_direction = dirs[best];
  u.verified = false;
  measure(ctx, visible[best], loops, dirs[best], u);
  out.push_back(std::move(u));
  return true;
}

}  // namespace demold::features_detail
