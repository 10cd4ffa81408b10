// Bounding edges of a face set and their arrangement into loops by
// connectivity ("Depression_Bounding_Edges", "Protrusion_Bounding_Edges").
#include <map>

#include "features_internal.hpp"

namespace demold::features_detail {

std::vector<uint32_t> boundary_edges(const FaceGraph& graph,
                                     const FaceSet& faces) {
  std::vector<uint32_t> out;
  for (uint32_t i = 0; i < graph.edges.size(); ++i) {
    const GraphEdge& e = graph.edges[i];
    if (faces.count(e.face_a) != faces.count(e.face_b)) out.push_back(i);
  }
  return out;
}

namespace {

// A key for an edge end: the vertex id, or (procedural data without
// vertices) the end point rounded to a grid.
using EndKey = std::pair<int64_t, int64_t>;

EndKey end_key(const PartData& part, const GraphEdge& e, bool last) {
  const VertexId v = last ? e.v2 : e.v1;
  if (v > 0) return {v, 0};
  if (e.polyline.empty()) return {-1 - static_cast<int64_t>(e.id), last};
  const Vec3 p = last ? e.polyline.back() : e.polyline.front();
  const double q = std::max(1e-6 * part.size(), 1e-9);
  const int64_t x = std::llround(p.x / q), y = std::llround(p.y / q),
                z = std::llround(p.z / q);
  return {-(x * 73856093LL ^ y * 19349663LL ^ z * 83492791LL) - (1LL << 40), 1};
}

}  // namespace

std::vector<std::vector<uint32_t>> order_loops(
    const PartData& part, const std::vector<uint32_t>& edges,
    std::vector<bool>* closed) {
  const FaceGraph& g = part.graph;
  std::map<EndKey, std::vector<uint32_t>> at;  // end -> positions in edges
  for (uint32_t k = 0; k < edges.size(); ++k) {
    const GraphEdge& e = g.edges[edges[k]];
    at[end_key(part, e, false)].push_back(k);
    const EndKey b = end_key(part, e, true);
    if (b != end_key(part, e, false)) at[b].push_back(k);
  }
  std::vector<char> used(edges.size(), 0);
  std::vector<std::vector<uint32_t>> loops;
  if (closed) closed->clear();
  for (uint32_t s = 0; s < edges.size(); ++s) {
    if (used[s]) continue;
    used[s] = 1;
    std::vector<uint32_t> loop = {edges[s]};
    const GraphEdge& first = g.edges[edges[s]];
    const EndKey start = end_key(part, first, false);
    EndKey cur = end_key(part, first, true);
    bool is_closed = cur == start;
    while (!is_closed) {
      bool advanced = false;
      for (uint32_t k : at[cur]) {
        if (used[k]) continue;
        used[k] = 1;
        const GraphEdge& e = g.edges[edges[k]];
        const EndKey a = end_key(part, e, false), b = end_key(part, e, true);
        cur = a == cur ? b : a;
        loop.push_back(edges[k]);
        advanced = true;
        break;
      }
      if (!advanced) break;
      is_closed = cur == start;
    }
    loops.push_back(std::move(loop));
    if (closed) closed->push_back(is_closed);
  }
  return loops;
}

std::vector<EdgeId> loop_ids(const FaceGraph& graph,
                             const std::vector<uint32_t>& loop) {
  std::vector<EdgeId> out;
  for (uint32_t i : loop) out.push_back(graph.edges[i].id);
  return out;
}

}  // namespace demold::features_detail
