// Draft analysis per face (docs/design/draft.md): the signed draft angle of
// every exact sample against the pull of the mold half that forms it, its
// minimum and maximum over the face, and a class. Plain C++ on PartData and
// the accessibility classes.
#pragma once

#include <vector>

#include "demold/accessibility.hpp"
#include "demold/part.hpp"

namespace demold {

enum class DraftClass {
  kDraftOk,        ///< at least min_draft_deg everywhere
  kRequiresDraft,  ///< nowhere negative, somewhere below min_draft_deg
  kNegative,       ///< somewhere negative (leans over), nowhere positive
  kStraddle,       ///< both signs on one face
  kUnknown         ///< no samples: null in reports
};
/// "draft_ok", "requires_draft", "negative", "straddle" ("" for kUnknown).
const char* draft_class_name(DraftClass c);

struct DraftParams {
  /// `--min-draft`: the least draft a face needs to release from its half,
  /// degrees. Default 1.
  double min_draft_deg = 1.0;
  /// Angles within this many degrees of 0 count as 0 (neither sign): the
  /// exact normals of a wall along d carry rounding noise. Degrees.
  /// Default 1e-4.
  double zero_deg = 1e-4;
};

/// The draft of one face.
struct FaceDraft {
  FaceId id = 0;
  double min_deg = 0, max_deg = 0;  ///< over the face's exact samples
  DraftClass cls = DraftClass::kUnknown;
};

struct DraftResult {
  std::vector<FaceDraft> faces;  ///< faces[i].id == i + 1
};

/// The signed draft of one sample with unit outward normal n against the
/// unit parting direction d, for the pull `half` of the mold half that forms
/// it: +1 the cavity (+d), -1 the core (-d), 0 both (each forms the side
/// that faces it: |asin(n.d)|). asin(half n.d) otherwise. Degrees.
double sample_draft_deg(const Vec3& n, const Vec3& d, int half);

/// The half (+1 cavity, -1 core, 0 both) that each face's draft is taken
/// against, index FaceId - 1: from its element (core_cavity: 0); a face a
/// side core forms takes the half of the faces around it (through the face
/// graph, nearest first, the majority of the shared edges), for the
/// undercut is judged against the half it must release from; a face with
/// none around it the half its mean normal faces. A dual face's regions
/// that a side core forms take the half of its own core or cavity regions.
/// `regions` (out, optional): per face, the half of each of its regions.
std::vector<int> forming_halves(
    const PartData& part, const AccessResult& access,
    std::vector<std::vector<int>>* regions = nullptr);

/// The draft of every face of `part` along access.direction, over all its
/// exact samples (interior, wire and strip twins).
DraftResult compute_draft(const PartData& part, const AccessResult& access,
                          const DraftParams& params = {});

}  // namespace demold
