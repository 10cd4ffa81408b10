// Private to src/: the feature parts of the JSON report and of the table.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "demold/features.hpp"

namespace demold {

/// Adds "features" and "feature_summary" to a solid's JSON object, and a
/// "feature" id (or null) to each of its faces.
void add_features_json(nlohmann::json& solid, nlohmann::json& faces,
                       const FeatureResult& features);
/// Every pull direction of a side-core feature, as the table prints them:
/// its verified release, an unbounded Type-II's loop directions, or the best
/// unverified straight one marked so (and a lifter's or bump-off's pull).
std::vector<std::string> feature_pulls(const Feature& f);
/// The feature summary of the table: side cores, their release directions
/// and strokes.
void print_features_table(std::ostream& out, const FeatureResult& features);

}  // namespace demold
