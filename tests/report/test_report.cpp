// The JSON report carries every field the README documents, with values
// that match the classification it reports.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "demold/analyze.hpp"
#include "synthetic_part.hpp"

namespace demold {
namespace {

AnalysisReport slot_report() {
  // The C profile of test_classify_accessibility (side slot, short arm).
  const PartData part = testing::extruded_part(
      {{0, 0}, {10, 0}, {10, 3}, {3, 3}, {3, 7}, {6, 7}, {6, 10}, {0, 10}}, 20);
  AnalysisReport r;
  r.input = "synthetic";
  r.format = "none";
  r.direction = {0, 0, 1};
  r.solids.push_back(analyze_solid(part, r.direction));
  return r;
}

TEST(ReportJson, HasTheDocumentedSchema) {
  const AnalysisReport r = slot_report();
  const nlohmann::json j = nlohmann::json::parse(report_json(r));
  EXPECT_EQ(j["schema"], "demold.report/2");
  EXPECT_EQ(j["mode"], "fast");
  EXPECT_EQ(j["direction"], nlohmann::json::array({0.0, 0.0, 1.0}));
  ASSERT_EQ(j["solids"].size(), 1u);
  const auto& s = j["solids"][0];
  EXPECT_EQ(s["index"], 1);
  ASSERT_EQ(s["faces"].size(), 10u);
  for (const char* key :
       {"read", "heal", "tessellate", "sample", "graph", "direction", "bvh",
        "rays", "classify", "exact", "features", "total", "startup"})
    EXPECT_TRUE(j["timings_ms"].contains(key)) << key;
  int side_cores = 0;
  for (size_t i = 0; i < s["faces"].size(); ++i) {
    const auto& f = s["faces"][i];
    EXPECT_EQ(f["id"], static_cast<int>(i + 1));
    for (const char* key :
         {"surface", "area", "orientation", "access", "inaccessible_type",
          "boundary", "accessible_fraction", "element", "source", "ambiguous",
          "regions", "occluders"})
      EXPECT_TRUE(f.contains(key)) << key;
    EXPECT_EQ(f["source"], "rays");
    const FaceAccess& fa = r.solids[0].access.faces[i];
    EXPECT_EQ(f["orientation"], orientation_name(fa.orientation));
    EXPECT_EQ(f["access"], access_name(fa.access));
    EXPECT_EQ(f["element"], element_name(fa.element));
    if (fa.inaccessible_type)
      EXPECT_EQ(f["inaccessible_type"], fa.inaccessible_type);
    else
      EXPECT_TRUE(f["inaccessible_type"].is_null());
    side_cores += f["element"] == "side_core";
  }
  EXPECT_EQ(s["faces"][3]["boundary"], "partial_outer_boundary_accessible");
  EXPECT_EQ(s["summary"]["element"]["side_core"], side_cores);
  EXPECT_EQ(side_cores, 3);  // floor, back wall, ceiling of the slot
}

TEST(ReportTable, ListsEveryFaceAndTheSummary) {
  const AnalysisReport r = slot_report();
  std::ostringstream out;
  print_report_table(out, r);
  const std::string text = out.str();
  EXPECT_NE(text.find("summary: 10 faces"), std::string::npos) << text;
  EXPECT_NE(text.find("POBA"), std::string::npos) << text;
  EXPECT_NE(text.find("side_core"), std::string::npos);
  size_t rows = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    rows += line.find("plane") != std::string::npos;
  EXPECT_EQ(rows, 10u);
}

TEST(Summary, SharesFollowTheFaces) {
  const AnalysisReport r = slot_report();
  const SolidSummary& m = r.solids[0].summary;
  double area = 0, side = 0;
  for (const FaceAccess& f : r.solids[0].access.faces) {
    area += f.area;
    if (f.element == Element::kSideCore) side += f.area;
  }
  EXPECT_NEAR(m.area, area, 1e-9);
  EXPECT_NEAR(m.side_core_area_share, side / area, 1e-12);
  EXPECT_GT(m.undercut_area_share, 0.0);
  EXPECT_LT(m.undercut_area_share, m.side_core_area_share);
  EXPECT_EQ(m.faces, 10);
  EXPECT_EQ(m.cavity + m.core + m.core_cavity + m.side_core, 10);
}

}  // namespace
}  // namespace demold
