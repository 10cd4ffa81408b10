// glTF export and pictures of an analysed procedural part: the .glb reads
// back with as many triangles per face id as the tessellation, with its
// classes as extras; partial faces are split into free and blocked parts.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "demold/error.hpp"
#include "demold/visual.hpp"
#include "synthetic_part.hpp"

namespace demold {
namespace {

// A "C" open towards +x, extruded along y, parting direction +z: the lower
// arm reaches x = 30, the upper one x = 20, so the floor of the opening
// (face 4, z = 6, x in [10, 30]) is blocked below the upper arm only.
AnalysisReport c_part() {
  using testing::Point2;
  const std::vector<Point2> profile = {{0, 0},   {30, 0},  {30, 6},  {10, 6},
                                       {10, 14}, {20, 14}, {20, 20}, {0, 20}};
  AnalysisReport report;
  report.input = "c_part";
  report.direction = {0, 0, 1};
  report.solids.push_back(
      analyze_solid(testing::extruded_part(profile, 15, 8), {0, 0, 1}));
  return report;
}

struct Glb {
  nlohmann::json doc;
  std::vector<uint8_t> bin;
};

uint32_t u32(const uint8_t* p) {
  return p[0] | (p[1] << 8) | (p[2] << 16) |
         (static_cast<uint32_t>(p[3]) << 24);
}

Glb parse_glb(const std::vector<uint8_t>& b) {
  Glb g;
  EXPECT_GE(b.size(), 28u);
  EXPECT_EQ(u32(&b[0]), 0x46546C67u);
  EXPECT_EQ(u32(&b[4]), 2u);
  EXPECT_EQ(u32(&b[8]), b.size());
  const uint32_t jlen = u32(&b[12]);
  EXPECT_EQ(u32(&b[16]), 0x4E4F534Au);
  EXPECT_EQ(jlen % 4, 0u);
  g.doc =
      nlohmann::json::parse(std::string(b.begin() + 20, b.begin() + 20 + jlen));
  const size_t at = 20 + jlen;
  const uint32_t blen = u32(&b[at]);
  EXPECT_EQ(u32(&b[at + 4]), 0x004E4942u);
  g.bin.assign(b.begin() + at + 8, b.begin() + at + 8 + blen);
  return g;
}

template <typename T>
std::vector<T> read_accessor(const Glb& g, int index) {
  const auto& a = g.doc["accessors"][index];
  const auto& v = g.doc["bufferViews"][a["bufferView"].get<int>()];
  const size_t comps = a["type"] == "VEC3" ? 3 : 1;
  std::vector<T> out(a["count"].get<size_t>() * comps);
  const size_t off = v["byteOffset"].get<size_t>();
  EXPECT_EQ(v["byteLength"].get<size_t>(), out.size() * sizeof(T));
  std::memcpy(out.data(), g.bin.data() + off, out.size() * sizeof(T));
  return out;
}

TEST(Gltf, RoundTripsTrianglesPerFaceWithClasses) {
  const AnalysisReport report = c_part();
  const SolidReport& solid = report.solids[0];
  const Glb g = parse_glb(report_glb(report));
  EXPECT_EQ(g.doc["asset"]["version"], "2.0");
  EXPECT_EQ(g.doc["nodes"][0]["extras"]["schema"], "demold.gltf/1");
  std::map<int, size_t> expected, got;
  for (FaceId f : solid.part.mesh.triangle_face) ++expected[f];
  int nodes = 0;
  for (const auto& node : g.doc["nodes"]) {
    if (!node.contains("mesh")) continue;
    ++nodes;
    const auto& ex = node["extras"];
    const int face = ex["face_id"];
    const FaceAccess& fa = solid.access.faces.at(face - 1);
    EXPECT_EQ(ex["element"], element_name(fa.element));
    EXPECT_EQ(ex["access"], access_name(fa.access));
    EXPECT_EQ(ex["orientation"], orientation_name(fa.orientation));
    EXPECT_EQ(ex["feature"], solid.features.face_feature.at(face - 1));
    for (const auto& prim :
         g.doc["meshes"][node["mesh"].get<int>()]["primitives"]) {
      const std::vector<uint32_t> idx =
          read_accessor<uint32_t>(g, prim["indices"]);
      const std::vector<float> pos =
          read_accessor<float>(g, prim["attributes"]["POSITION"]);
      EXPECT_EQ(idx.size() % 3, 0u);
      got[face] += idx.size() / 3;
      // Every triangle is one of the face's, at the same place.
      for (size_t k = 0; k < idx.size(); k += 3) {
        ASSERT_LT(3 * idx[k], pos.size());
        const Vec3 p{pos[3 * idx[k]], pos[3 * idx[k] + 1], pos[3 * idx[k] + 2]};
        bool found = false;
        for (uint32_t t : solid.part.face(face).triangles)
          for (uint32_t v : solid.part.mesh.triangles[t])
            found |= norm(solid.part.mesh.vertices[v] - p) < 1e-4;
        EXPECT_TRUE(found) << "face " << face;
      }
    }
  }
  EXPECT_EQ(nodes, static_cast<int>(solid.part.faces.size()));
  EXPECT_EQ(got, expected);
}

TEST(Gltf, PartialFaceIsSplitIntoFreeAndBlockedTriangles) {
  const AnalysisReport report = c_part();
  const SolidReport& solid = report.solids[0];
  const FaceAccess& floor = solid.access.faces.at(3);
  ASSERT_EQ(floor.access, Access::kPartiallyAccessible);
  const std::vector<uint8_t> blocked = blocked_triangles(solid, {0, 0, 1});
  int blocked_n = 0, free_n = 0;
  for (uint32_t t : solid.part.face(4).triangles) {
    const double x = solid.part.mesh.triangle_centroid(t).x;
    if (x < 18) {
      EXPECT_TRUE(blocked[t]) << x;
    }
    if (x > 22) {
      EXPECT_FALSE(blocked[t]) << x;
    }
    (blocked[t] ? blocked_n : free_n) += 1;
  }
  EXPECT_GT(blocked_n, 0);
  EXPECT_GT(free_n, 0);
  // Fully accessible faces have nothing blocked.
  for (const FaceAccess& fa : solid.access.faces)
    if (fa.access == Access::kFullyAccessible) {
      for (uint32_t t : solid.part.face(fa.id).triangles)
        EXPECT_FALSE(blocked[t]);
    }
  // In the glTF, the floor has two primitives, the second blocked.
  const Glb g = parse_glb(report_glb(report));
  for (const auto& node : g.doc["nodes"])
    if (node.contains("extras") && node["extras"].value("face_id", 0) == 4) {
      const auto& prims =
          g.doc["meshes"][node["mesh"].get<int>()]["primitives"];
      ASSERT_EQ(prims.size(), 2u);
      EXPECT_EQ(prims[1]["extras"]["blocked"], true);
      EXPECT_EQ(g.doc["materials"][prims[1]["material"].get<int>()]["name"],
                "blocked");
    }
}

TEST(Picture, RendersTheReportDeterministically) {
  const AnalysisReport report = c_part();
  PictureOptions opts;
  opts.width = 720;
  opts.height = 300;
  const Image a = render_report(report, opts);
  const Image b = render_report(report, opts);
  EXPECT_EQ(a.width, 720);
  EXPECT_EQ(a.height, 300);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_THROW(parse_views("iso,top"), Error);
  int w = 0, h = 0;
  parse_size("320x240", w, h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  EXPECT_THROW(parse_size("320", w, h), Error);
  EXPECT_THROW(parse_size("10x10", w, h), Error);
  if (const char* dir = std::getenv("DEMOLD_RENDER_OUT"))
    write_png(a, std::string(dir) + "/c_part.png");
}

}  // namespace
}  // namespace demold
