// `demold compare`: the fast path, the hybrid mode and the exact path on
// every face of a part, and where they differ.
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "demold/analyze.hpp"

namespace demold {

/// One face where a mode and the exact path give different access classes.
struct FaceDifference {
  int32_t solid_index = 0;
  FaceId id = 0;
  SurfaceType surface = SurfaceType::kOther;
  double area = 0;
  Access mode_access = Access::kUnknown, exact_access = Access::kUnknown;
  double mode_fraction = 0, exact_fraction = 0;
  std::string source;  ///< of the mode's result ("rays" or "exact")
};

/// A mode against the exact path, over the faces the exact path resolved.
struct ModeAgreement {
  /// confusion[mode][exact] over Access (fully accessible, fully
  /// inaccessible, partially accessible, unknown), face counts.
  std::array<std::array<int, 4>, 4> confusion{};
  int faces = 0, agree = 0;
  double area = 0, agree_area = 0;
  /// Exact says not fully accessible, the mode says fully accessible: a
  /// missed undercut, the costly error.
  int missed_undercuts = 0;
  double missed_undercut_area = 0;
  /// Exact says fully accessible, the mode says not: a false undercut.
  int false_undercuts = 0;
  double false_undercut_area = 0;
  std::vector<FaceDifference> differences;
  double face_agreement() const { return faces ? double(agree) / faces : 1; }
  double area_agreement() const { return area > 0 ? agree_area / area : 1; }
};

struct CompareReport {
  std::string input;
  Vec3 direction;
  int faces = 0;
  /// Faces the exact path could not resolve (timeout, failure): left out of
  /// both agreements.
  int exact_unresolved = 0;
  ModeAgreement fast, hybrid;
  /// Wall times of classification only (the file is read and meshed once,
  /// shared by all): fast = BVH + rays + classify; hybrid = fast + its exact
  /// checks; exact = rays + exact checks of every face; naive = the naive
  /// baseline on every face (0 unless asked).
  double fast_ms = 0, hybrid_ms = 0, exact_ms = 0, naive_ms = 0;
  int hybrid_sent = 0, naive_unresolved = 0;
  bool naive_run = false;
  /// Faces the naive baseline ran on: all of them, or an even sample
  /// (NaiveBaseline::sample).
  int naive_faces = 0;
  double speedup() const { return fast_ms > 0 ? exact_ms / fast_ms : 0; }
  double hybrid_speedup() const {
    return hybrid_ms > 0 ? exact_ms / hybrid_ms : 0;
  }
  /// The naive baseline's time on every face: measured when it ran on all,
  /// else its time on the sample scaled by faces / naive_faces.
  double naive_estimate_ms() const {
    return naive_faces > 0 ? naive_ms * faces / naive_faces : 0;
  }
  double naive_ratio() const {
    return exact_ms > 0 ? naive_estimate_ms() / exact_ms : 0;
  }
};

/// The naive per-face prism-and-boolean baseline of `compare` (benchmark
/// only). On large parts it needs seconds a face, so under the exact run's
/// budgets it times out on most faces and its time is just the budget; an
/// even sample of faces with budgets of its own measures its cost instead.
struct NaiveBaseline {
  bool run = false;
  /// At most this many faces of the part, evenly spaced over the faces of
  /// all solids in order; 0: every face.
  int sample = 0;
  /// Seconds; negative: the exact run's budgets.
  double face_timeout_s = -1, part_timeout_s = -1;
};

/// The budgets of compare's hybrid run where they differ from the exact
/// run's (params.exact): a patient exact reference against hybrid as it
/// ships. Seconds; negative: the exact run's.
struct HybridBudgets {
  double face_timeout_s = -1;  ///< ExactParams::face_timeout_s of hybrid
  double part_timeout_s = -1;  ///< ExactParams::part_timeout_s of hybrid
};

/// Reads `path` once and runs fast, hybrid and exact on every solid along
/// the unit `direction` (and the naive baseline when `naive.run`).
/// params.mode is ignored. Throws demold::Error for bad input, like
/// analyze_file.
CompareReport compare_file(const std::string& path, const Vec3& direction,
                           AnalyzeParams params,
                           const NaiveBaseline& naive = {},
                           const HybridBudgets& hybrid_budgets = {});

/// Compares a mode's classification with the exact one, face by face.
void accumulate_agreement(int32_t solid_index, const AccessResult& mode,
                          const AccessResult& exact,
                          const std::vector<bool>& resolved,
                          ModeAgreement& out);

/// JSON ("demold.compare/1") and the readable summary.
std::string compare_json(const CompareReport& report, int indent = 2);
void print_compare(std::ostream& out, const CompareReport& report);

}  // namespace demold
