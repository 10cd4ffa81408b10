// compute_draft: the signed draft of every exact sample of a face against
// the pull of the mold half that forms it, and the face's class
// (docs/design/draft.md). tests/datasets/test_mold_parts.cpp pins each class
// on a labelled part.
#include "demold/draft.hpp"

#include <algorithm>
#include <cmath>

namespace demold {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr int kUnset = 2;

int element_half(Element e) {
  switch (e) {
    case Element::kCavity:
      return 1;
    case Element::kCore:
      return -1;
    case Element::kCoreCavity:
      return 0;
    default:
      return kUnset;
  }
}

/// The half of a face from its regions: its element's, else the one half
/// its core or cavity regions share (kUnset when none or both).
int face_half(const FaceAccess& fa) {
  const int own = element_half(fa.element);
  if (own != kUnset) return own;
  int plus = 0, minus = 0;
  for (const RegionAccess& r : fa.regions) {
    plus += r.element == Element::kCavity;
    minus += r.element == Element::kCore;
  }
  if (plus > 0 && minus == 0) return 1;
  if (minus > 0 && plus == 0) return -1;
  return kUnset;
}

}  // namespace

const char* draft_class_name(DraftClass c) {
  switch (c) {
    case DraftClass::kDraftOk:
      return "draft_ok";
    case DraftClass::kRequiresDraft:
      return "requires_draft";
    case DraftClass::kNegative:
      return "negative";
    case DraftClass::kStraddle:
      return "straddle";
    case DraftClass::kUnknown:
      break;
  }
  return "";
}

double sample_draft_deg(const Vec3& n, const Vec3& d, int half) {
  const double a = std::asin(std::clamp(dot(n, d), -1.0, 1.0)) * kDeg;
  return half == 0 ? std::abs(a) : half * a;
}

std::vector<int> forming_halves(const PartData& part,
                                const AccessResult& access,
                                std::vector<std::vector<int>>* regions) {
  const size_t n = part.faces.size();
  std::vector<int> half(n, kUnset);
  for (size_t i = 0; i < n && i < access.faces.size(); ++i)
    half[i] = face_half(access.faces[i]);
  // Side-core faces take the half of the faces around them, layer by
  // layer outward from the faces the core or cavity forms.
  const FaceGraph& g = part.graph;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> next = half;
    for (size_t i = 0; i < n; ++i) {
      if (half[i] != kUnset || i + 1 >= g.incident.size()) continue;
      int vote = 0;
      for (uint32_t e : g.incident[i + 1]) {
        const GraphEdge& ge = g.edges[e];
        const FaceId o = ge.face_a == FaceId(i + 1) ? ge.face_b : ge.face_a;
        const int h = half[o - 1];
        if (h == 1 || h == -1) vote += h;
      }
      if (vote != 0) {
        next[i] = vote > 0 ? 1 : -1;
        changed = true;
      }
    }
    half.swap(next);
  }
  // None around (or a tie): the half the face's mean normal faces.
  for (size_t i = 0; i < n; ++i) {
    if (half[i] != kUnset) continue;
    double c = 0;
    for (const FaceSample& s : part.faces[i].samples)
      c += s.weight * dot(s.normal, access.direction);
    half[i] = c >= 0 ? 1 : -1;
  }
  if (regions) {
    regions->assign(n, {});
    for (size_t i = 0; i < n && i < access.faces.size(); ++i)
      for (const RegionAccess& r : access.faces[i].regions) {
        const int h = element_half(r.element);
        (*regions)[i].push_back(h == kUnset ? half[i] : h);
      }
  }
  return half;
}

DraftResult compute_draft(const PartData& part, const AccessResult& access,
                          const DraftParams& params) {
  DraftResult out;
  const Vec3 d = normalized(access.direction);
  const double zero = std::max(0.0, params.zero_deg);
  std::vector<std::vector<int>> region_half;
  const std::vector<int> half = forming_halves(part, access, &region_half);
  for (const FaceData& face : part.faces) {
    FaceDraft fd;
    fd.id = face.id;
    const size_t i = static_cast<size_t>(face.id - 1);
    if (i >= access.faces.size() ||
        access.faces[i].element == Element::kUnknown || face.samples.empty()) {
      out.faces.push_back(fd);
      continue;
    }
    const FaceAccess& fa = access.faces[i];
    // The half of the region each triangle lies in (a dual face's regions
    // may differ: a boss's free top half is the cavity's).
    std::vector<int> by_triangle;
    // A face both halves form (split at its silhouette) is drafted sample
    // by sample against the half it faces: the regions' triangles straddle
    // the silhouette by their centroids.
    if (fa.regions.size() > 1 && fa.element != Element::kCoreCavity) {
      uint32_t hi = 0;
      for (uint32_t t : face.triangles) hi = std::max(hi, t);
      by_triangle.assign(hi + 1, half[i]);
      for (size_t k = 0; k < fa.regions.size(); ++k)
        for (uint32_t t : fa.regions[k].triangles)
          if (t < by_triangle.size()) by_triangle[t] = region_half[i][k];
    }
    double lo = 1e300, up = -1e300;
    for (const FaceSample& s : face.samples) {
      const int h =
          s.triangle < by_triangle.size() ? by_triangle[s.triangle] : half[i];
      double a = sample_draft_deg(s.normal, d, h);
      if (std::abs(a) <= zero) a = 0;
      lo = std::min(lo, a);
      up = std::max(up, a);
    }
    fd.min_deg = lo;
    fd.max_deg = up;
    if (lo < 0 && up > 0)
      fd.cls = DraftClass::kStraddle;
    else if (lo < 0)
      fd.cls = DraftClass::kNegative;
    else if (lo < params.min_draft_deg)
      fd.cls = DraftClass::kRequiresDraft;
    else
      fd.cls = DraftClass::kDraftOk;
    out.faces.push_back(fd);
  }
  return out;
}

}  // namespace demold
