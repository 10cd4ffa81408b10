// Test parts for mold feature recognition (Bassi, Reddy & Bedi 2010, §5–§6):
// OCCT solids recreating, geometrically similar, the paper's features, each
// with the features the paper would report. Kept apart from the labelled
// parts of labelled_parts.hpp, which label every face's class: here only
// the features are expected (faces by probe points, release directions).
#pragma once

#include <TopoDS_Shape.hxx>
#include <string>
#include <utility>
#include <vector>

#include "demold/geometry.hpp"

namespace demold::datasets {

/// One expected feature: its type (the report's names: "blind_depression",
/// ...), probe points of faces it must hold (each strictly inside one face),
/// and its release direction.
struct ExpectedFeature {
  std::string type;
  std::vector<Vec3> probes;
  bool has_release = true;   ///< false: expect no_straight_release
  Vec3 release;              ///< unit; checked when has_release
  bool either_sign = false;  ///< through features: release or -release
  double tolerance_deg = 5;
  /// Additional directions that must be among the feature's loop directions
  /// (unbounded Type-II: one per side core).
  std::vector<Vec3> loop_directions;
  /// true: no feature of `type` may hold every probe face (a face group the
  /// paper rejects, Fig. 8); nothing else of this entry is checked.
  bool absent = false;
  /// Probe points of faces that must be split (partial outer boundary
  /// accessible, case study 3) and listed in the feature's split_faces.
  std::vector<Vec3> split_probes;
  /// When not empty: the feature's parent must be a feature of this type
  /// (a protrusion or depression child inside a depression, Fig. 7).
  std::string parent_type;
};

struct FeaturePart {
  std::string name;
  std::string description;
  TopoDS_Shape shape;  ///< a TopoDS_Solid
  Vec3 direction;      ///< unit parting direction d
  std::vector<ExpectedFeature> features;
  int side_cores = -1;  ///< expected number of side-core features, -1: any
  /// Exact number of features of each listed type (case study 1: five
  /// depressions, six protrusions).
  std::vector<std::pair<std::string, int>> type_counts;
};

/// Names of every feature part, in build order (no OCCT call).
std::vector<std::string> feature_part_names();
/// Builds one by name; throws std::invalid_argument for an unknown name.
FeaturePart build_feature_part(const std::string& name);

}  // namespace demold::datasets
