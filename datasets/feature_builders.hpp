// Internal to demold_datasets: the builders of the feature parts after the
// paper's figures and case studies (parts_features_paper.cpp), listed by
// parts_features.cpp.
#pragma once

#include "feature_parts.hpp"

namespace demold::datasets::detail {

FeaturePart fig7_children();        // Fig. 7 FT1-FT4
FeaturePart fig8_lug();             // Fig. 8
FeaturePart fig8_bridge();          // Fig. 8, the one-loop rule
FeaturePart fig11_tapered_hole();   // Fig. 11 FT3
FeaturePart fig11_split_core();     // Fig. 11 FT4
FeaturePart fig12_corner_child();   // Fig. 12
FeaturePart case1_ye_benchmark();   // case study 1, Fig. 13
FeaturePart case3_knob();           // case study 3, Fig. 15
FeaturePart case4_intersections();  // case study 4, Fig. 16

}  // namespace demold::datasets::detail
