// Hybrid never worse than the rays (include/demold/hybrid.hpp,
// sweeps_overruled): before the sweeps open a face the rays found closed,
// or close one they found open, exact lines from the face's own samples
// decide.
#include <cmath>

#include "demold/exact.hpp"
#include "demold/hybrid.hpp"

namespace demold {

SweepChange sweep_change(const FaceAccess& rays, const ExactFaceResult& exact) {
  // Only a change to the other extreme is checked. A thin strip, free or
  // blocked, is what the sweeps see and spread samples miss: the shadow of
  // a beam 0.01 mm wide (tests/hybrid/test_hybrid.cpp), or a free strip of
  // a few % along a wall, which a few dozen spread lines miss. Such a face
  // stays partial, and side core.
  if (rays.access == Access::kFullyInaccessible &&
      exact.access == Access::kFullyAccessible)
    return SweepChange::kOpens;
  if (rays.access == Access::kFullyAccessible &&
      exact.access == Access::kFullyInaccessible)
    return SweepChange::kCloses;
  return SweepChange::kNone;
}

bool sweeps_overruled(const PartData& part, ExactLines& lines,
                      const FaceAccess& rays, SweepChange change,
                      const Vec3& direction, int max_lines, int* cast,
                      double perpendicular_band_deg) {
  if (change == SweepChange::kNone || rays.id <= 0 ||
      static_cast<size_t>(rays.id) > part.faces.size())
    return false;
  const FaceData& face = part.faces[static_cast<size_t>(rays.id - 1)];
  // Samples whose normal lies between the perpendicular band and 3 degrees
  // off it run almost along the surface: their lines prove little.
  const double sin_band = std::sin(perpendicular_band_deg * M_PI / 180.0);
  const double sin_near = std::sin(3.0 * M_PI / 180.0);
  std::vector<const FaceSample*> usable;
  for (const FaceSample& s : face.samples) {
    if (!s.interior()) continue;
    const double c = std::abs(dot(s.normal, direction));
    if (c > sin_band && c < sin_near) continue;
    usable.push_back(&s);
  }
  if (usable.empty() || max_lines <= 0) return false;
  // Spread over the face: every k-th sample.
  const size_t step =
      std::max<size_t>(1, usable.size() / static_cast<size_t>(max_lines));
  int agree = 0;
  for (size_t i = 0; i < usable.size(); i += step) {
    const FaceSample& s = *usable[i];
    DoubtfulSample q;
    q.face = rays.id;
    q.point = s.point;
    q.normal = s.normal;
    const double c = dot(s.normal, direction);
    q.both_ways = std::abs(c) <= sin_band;
    q.direction = c < -sin_band ? direction * -1.0 : direction;
    q.doubt = false;
    if (cast) ++*cast;
    const LineVerdict v = lines.verdict(q);
    if (v == LineVerdict::kUnsure) continue;
    // One line that agrees with the sweeps settles it for them.
    const bool free = v == LineVerdict::kFree;
    if (free == (change == SweepChange::kOpens)) return false;
    ++agree;
  }
  return agree >= kOverruleLines;
}

}  // namespace demold
