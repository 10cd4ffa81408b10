// The analysis modes: rays only (fast), the exact path on every face
// (exact), or on the faces the rays mark ambiguous (hybrid, the default).
#pragma once

#include <string>

#include "demold/accessibility.hpp"
#include "demold/exact.hpp"
#include "demold/part.hpp"

namespace demold {

/// "fast", "exact" or "hybrid"; throws Error(kBadOption) for anything else.
void check_mode(const std::string& mode);

/// What apply_exact did on one solid.
struct ExactStats {
  int sent = 0;       ///< faces given to the exact path
  int replaced = 0;   ///< faces whose classes now come from it
  int timed_out = 0;  ///< kept the rays' result ("exact_timeout")
  int failed = 0;     ///< kept the rays' result ("exact_failed")
  double ms = 0;      ///< wall time of the exact checks
};

/// Whether hybrid mode sends face `f` to the exact path: every face the rays
/// mark ambiguous (any reason, "thin_occluder" included).
bool hybrid_sends(const FaceAccess& f);

/// Adds the ambiguity reason "thin_occluder" to every positive (negative)
/// face below (above) a face of the opposite orientation whose box, seen
/// along d, overlaps it and is narrower than twice the face's sample spacing
/// sqrt(area / samples): a shadow the rays could miss. Only faces the rays
/// find fully accessible are marked: a missed shadow could not change the
/// class of the others. apply_exact runs it in
/// hybrid and exact modes (not in fast mode, whose output it would change).
void mark_thin_occluders(const PartData& part, AccessResult& access);

/// Adds "edge_partial" to every partially accessible face whose accessible
/// fraction is below 0.05 or above 0.95: on the real parts these are where
/// the rays' verdict rests on a few samples at the face's edges, and where
/// fast and exact disagree most (bench-compare). apply_exact runs it in
/// hybrid and exact modes.
void mark_edge_partials(AccessResult& access);

/// Runs the exact path on the faces of `access` that `mode` selects (none
/// for "fast", the ambiguous ones for "hybrid", all for "exact") and
/// replaces their classes with the exact ones: source becomes "exact",
/// `ambiguity` keeps the reasons the face was sent (exact mode adds none). A
/// face whose check times out or fails keeps the rays' result and gains the
/// reason "exact_timeout" or "exact_failed"; a face whose exact type test
/// ran out of its budget takes the exact class, the rays' type and the
/// reason "exact_type_timeout". Parts without a B-rep solid
/// (procedural test data) are left as they are.
ExactStats apply_exact(const PartData& part, AccessResult& access,
                       const std::string& mode, const ExactParams& params);

/// Copies one exact result onto a face (the policy of apply_exact).
void merge_exact(const ExactFaceResult& exact, FaceAccess& face);

}  // namespace demold
