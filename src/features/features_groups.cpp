// The end of §6: every face not in a feature is grouped with its adjacent
// faces of the same mold element into core, cavity and core_cavity
// features; faces shadowed only by protrusions and any side-core face left
// over form "additional" features.
#include <queue>

#include "features_internal.hpp"

namespace demold::features_detail {

void group_remaining(const Context& ctx, const FaceSet& additional,
                     std::vector<Feature>& out, std::vector<int>& owner) {
  const FaceGraph& g = ctx.part.graph;
  const FaceId n = static_cast<FaceId>(ctx.part.faces.size());
  auto kind = [&](FaceId f) {
    if (additional.count(f)) return FeatureType::kAdditional;
    switch (ctx.fa(f).element) {
      case Element::kCavity:
        return FeatureType::kCavity;
      case Element::kCore:
        return FeatureType::kCore;
      case Element::kCoreCavity:
        return FeatureType::kCoreCavity;
      default:
        return FeatureType::kAdditional;
    }
  };
  for (FaceId seed = 1; seed <= n; ++seed) {
    if (owner[seed - 1] != 0) continue;
    Feature f;
    f.id = static_cast<int>(out.size()) + 1;
    f.type = kind(seed);
    std::queue<FaceId> todo;
    todo.push(seed);
    owner[seed - 1] = f.id;
    while (!todo.empty()) {
      const FaceId x = todo.front();
      todo.pop();
      f.faces.push_back(x);
      if (ctx.split[x - 1]) f.split_faces.push_back(x);
      for (FaceId o : g.neighbours(x)) {
        if (owner[o - 1] != 0 || kind(o) != f.type) continue;
        owner[o - 1] = f.id;
        todo.push(o);
      }
    }
    std::sort(f.faces.begin(), f.faces.end());
    std::sort(f.split_faces.begin(), f.split_faces.end());
    out.push_back(std::move(f));
  }
}

}  // namespace demold::features_detail
