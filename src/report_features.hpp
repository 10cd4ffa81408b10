// Private to src/: the feature parts of the JSON report and of the table.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "demold/features.hpp"

namespace demold {

/// Adds "features" and "feature_summary" to a solid's JSON object, and a
/// "feature" id (or null) to each of its faces.
void add_features_json(nlohmann::json& solid, nlohmann::json& faces,
                       const FeatureResult& features);
/// The feature summary of the table: side cores, their release directions
/// and strokes.
void print_features_table(std::ostream& out, const FeatureResult& features);

}  // namespace demold
