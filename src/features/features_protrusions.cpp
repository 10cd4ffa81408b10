// §5.1: simple protrusions. A face with a concave edge seeds a set that grows
// over convex edges; a set of only positive or only negative faces cannot
// restrict demolding and is dropped; the set is a simple protrusion when its
// concave (and tangent) bounding edges form one closed loop.
//
// Three guards beyond the paper: the set must hold at least two faces
// (joined by a convex edge: a lone face ringed by concave edges is the floor
// of a recess, not added material); and, because seeding on any face with a
// concave edge also grows the base body on which a protrusion stands (its
// concave edges too form one loop): the set must hold less than half the part's
// area, and it must restrict demolding, i.e. hold a face that is not fully
// accessible or shadow some face outside it. A plain boss that the core or
// cavity molds is left to the groups.
#include <algorithm>
#include <queue>

#include "features_internal.hpp"

namespace demold::features_detail {

std::vector<Protrusion> find_protrusions(const Context& ctx) {
  const PartData& part = ctx.part;
  const FaceGraph& g = part.graph;
  const size_t n = part.faces.size();
  std::vector<char> seen(n + 1, 0);
  double total_area = 0;
  for (const FaceData& f : part.faces) total_area += f.area;
  std::vector<Protrusion> out;
  for (FaceId seed = 1; seed <= static_cast<FaceId>(n); ++seed) {
    if (seen[seed] || static_cast<size_t>(seed) >= g.incident.size()) continue;
    bool has_concave = false;
    for (uint32_t e : g.incident[seed])
      has_concave |= g.edges[e].convexity == Convexity::kConcave;
    if (!has_concave) continue;
    const Orientation so = ctx.fa(seed).orientation;
    if (so == Orientation::kUnknown) continue;

    FaceSet set = {seed};
    std::queue<FaceId> todo;
    todo.push(seed);
    while (!todo.empty()) {
      const FaceId f = todo.front();
      todo.pop();
      for (uint32_t ei : g.incident[f]) {
        const GraphEdge& e = g.edges[ei];
        if (e.convexity != Convexity::kConvex) continue;
        const FaceId o = e.face_a == f ? e.face_b : e.face_a;
        if (set.insert(o).second) todo.push(o);
      }
    }
    for (FaceId f : set) seen[f] = 1;
    // A face set with no convex edge inside (a hole's bottom, a pocket's
    // back wall: one face ringed by concave edges) adds no material.
    if (set.size() < 2 || set.size() >= n) continue;

    bool all_pos = true, all_neg = true, restricts = false;
    double area = 0;
    for (FaceId f : set) {
      const FaceAccess& a = ctx.fa(f);
      all_pos &= a.orientation == Orientation::kPositive;
      all_neg &= a.orientation == Orientation::kNegative;
      restricts |= a.access != Access::kFullyAccessible;
      area += part.face(f).area;
    }
    if (all_pos || all_neg) continue;
    if (area >= 0.5 * total_area) continue;
    if (!restricts)
      for (const FaceAccess& a : ctx.access.faces) {
        if (set.count(a.id)) continue;
        for (FaceId o : a.occluders) restricts |= set.count(o) > 0;
        if (restricts) break;
      }
    if (!restricts) continue;

    std::vector<uint32_t> bounding;
    for (uint32_t ei = 0; ei < g.edges.size(); ++ei) {
      const GraphEdge& e = g.edges[ei];
      const bool a = set.count(e.face_a), b = set.count(e.face_b);
      if (!a && !b) continue;
      if (e.convexity == Convexity::kConcave ||
          (a != b && e.convexity == Convexity::kTangent))
        bounding.push_back(ei);
    }
    if (bounding.empty()) continue;
    std::vector<bool> closed;
    const auto loops = order_loops(part, bounding, &closed);
    if (loops.size() != 1 || !closed[0]) continue;
    out.push_back({std::move(set), loops[0]});
  }
  return out;
}

}  // namespace demold::features_detail
