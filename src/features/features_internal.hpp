// Private to src/: the steps of recognize_features, one algorithm per file.
#pragma once

#include <set>
#include <vector>

#include "demold/features.hpp"
#include "demold/rays.hpp"
#include "demold/ray_origin.hpp"

namespace demold::features_detail {

using FaceSet = std::set<FaceId>;

/// What every step reads.
struct Context {
  const PartData& part;
  const AccessResult& access;
  const RayScene& scene;
  const FeatureParams& params;
  Vec3 d;
  double size = 1, deflection = 1e-3;
  /// Per face (index id - 1): the samples to probe along a release
  /// direction. POBA faces keep only their samples blocked along ±d (the
  /// split of Fig. 15c); others a stride of their interior samples.
  std::vector<std::vector<FaceSample>> probe_samples;
  std::vector<char> split;  ///< per face: was split
  /// Where every probe ray starts: the classification's rule.
  const ProbeOrigins* origins = nullptr;
  const FaceAccess& fa(FaceId f) const { return access.faces.at(f - 1); }
};

/// Fills ctx.probe_samples and ctx.split.
void prepare_probe_samples(Context& ctx);

// ---- edge_loops.cpp ----
/// Indices into graph.edges of the edges with exactly one side in `faces`.
std::vector<uint32_t> boundary_edges(const FaceGraph& graph,
                                     const FaceSet& faces);
/// Chains edges (indices into graph.edges) into loops by shared vertices
/// (falling back on coincident polyline ends when vertex ids are missing).
/// Returns each loop as indices into graph.edges, in order; `closed` tells
/// whether each chain closes.
std::vector<std::vector<uint32_t>> order_loops(
    const PartData& part, const std::vector<uint32_t>& edges,
    std::vector<bool>* closed = nullptr);
std::vector<EdgeId> loop_ids(const FaceGraph& graph,
                             const std::vector<uint32_t>& loop);

// ---- convex_hull_faces.cpp ----
/// Appendix A: faces whose tangent planes support the whole part.
std::vector<char> convex_hull_faces(const Context& ctx);

// ---- release_direction.cpp ----
/// Appendix B: the release direction of the loop (indices into graph
/// edges) bounding the face set `inside`, oriented out of it through the
/// loop; with `away_from_loop` (a protrusion standing on its concave loop)
/// from the loop out to the faces instead. Returns false when the loop
/// gives no direction.
bool appendix_b_direction(const Context& ctx, const std::vector<uint32_t>& loop,
                          const FaceSet& inside, Vec3& direction,
                          bool away_from_loop = false);
/// Faces of `faces` fully free along unit r (rays; hits on faces in
/// `ignore` do not block). `occluders` (optional) gets the faces hit.
FaceSet free_faces_along(const Context& ctx, const FaceSet& faces,
                         const Vec3& r, const FaceSet& ignore = {},
                         FaceSet* occluders = nullptr, int max_samples = 0);
/// Whether every face of `faces` is free along r: the same answer as
/// free_faces_along(...).size() == faces.size(), from rays cast in rounds of
/// growing density that stop once a face has too many blocked samples to be
/// free (tests/features/test_features_real_parts.cpp pins the features).
bool all_free_along(const Context& ctx, const FaceSet& faces, const Vec3& r,
                    const FaceSet& ignore = {}, int max_samples = 0);
/// Whether every probe sample of `faces` is free along one of `dirs` (the
/// sample-level union of §6.3 iv: a face shared by two side cores, like
/// the floor of two crossing slots, is covered by them together).
bool samples_covered(const Context& ctx, const FaceSet& faces,
                     const std::vector<Vec3>& dirs);
/// Verifies r and, if it fails, searches the cones around it for the
/// nearest direction that frees every face of `faces`, then the part's axes
/// and their diagonals: on r's side only, unless `single_opening` (the
/// faces open through one loop, so no direction can leave through another
/// opening, and a loop whose Appendix B sign came out wrong still gets its
/// release). Returns true with the passing direction in r.
bool verify_or_search(const Context& ctx, const FaceSet& faces, Vec3& r,
                      const FaceSet& ignore = {}, bool single_opening = false);
/// Stroke, projected area and depth of `faces` along r, opening at `loops`.
void measure(const Context& ctx, const FaceSet& faces,
             const std::vector<std::vector<uint32_t>>& loops, const Vec3& r,
             Feature& f);

// ---- side_actions.cpp ----
/// Sets side_action, action_pull and action_stroke of every side-core
/// feature of `out` (docs/design/side-actions.md).
void assign_side_actions(const Context& ctx, std::vector<Feature>& out);

// ---- features_protrusions.cpp ----
struct Protrusion {
  FaceSet faces;
  std::vector<uint32_t> loop;
};
std::vector<Protrusion> find_protrusions(const Context& ctx);

// ---- features_depressions.cpp ----
/// Appends depressions, Type-I and Type-II features to `out` and marks
/// their faces in `owner`.
void recognize_depressions(const Context& ctx,
                           const std::vector<Protrusion>& protrusions,
                           const std::vector<char>& hull,
                           std::vector<Feature>& out, std::vector<int>& owner,
                           FaceSet& additional);

// ---- features_type_ii.cpp ----
/// §6.4 for a depression U whose loops' visible sets do not cover it alone:
/// splits off bounded children or marks it unbounded. `loops` are the
/// depression's bounding loops, `dirs` their release directions, `visible`
/// the faces free along each. Appends features; returns true when it
/// handled U.
bool recognize_type_ii(const Context& ctx, const FaceSet& U,
                       const std::vector<std::vector<uint32_t>>& loops,
                       const std::vector<Vec3>& dirs,
                       const std::vector<FaceSet>& visible,
                       std::vector<Feature>& out);

// ---- features_groups.cpp ----
/// Groups every face without a feature by adjacency and element.
void group_remaining(const Context& ctx, const FaceSet& additional,
                     std::vector<Feature>& out, std::vector<int>& owner);

/// Helper: the feature's faces from a set.
inline std::vector<FaceId> as_vector(const FaceSet& s) {
  return std::vector<FaceId>(s.begin(), s.end());
}

}  // namespace demold::features_detail
