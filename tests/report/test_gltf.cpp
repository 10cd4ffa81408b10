// glTF export and pictures of an analysed procedural part: the .glb reads
// back (through tinygltf) with as many triangles per face id as the
// tessellation, with its classes as extras, absent where the JSON report
// says null; partial faces are split into free and blocked parts.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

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

// The .glb read back by tinygltf, the library that wrote it, which checks
// the container, the chunks and every index on the way.
tinygltf::Model parse_glb(const std::vector<uint8_t>& bytes) {
  tinygltf::Model model;
  tinygltf::TinyGLTF reader;
  std::string err, warn;
  EXPECT_TRUE(reader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                          static_cast<unsigned>(bytes.size())))
      << err;
  EXPECT_EQ(err, "");
  EXPECT_EQ(warn, "");
  return model;
}

template <typename T>
std::vector<T> read_accessor(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors.at(index);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  const size_t comps = a.type == TINYGLTF_TYPE_VEC3 ? 3 : 1;
  std::vector<T> out(a.count * comps);
  EXPECT_EQ(v.byteLength, out.size() * sizeof(T));
  const auto& data = m.buffers.at(v.buffer).data;
  EXPECT_LE(v.byteOffset + a.byteOffset + out.size() * sizeof(T), data.size());
  std::memcpy(out.data(), data.data() + v.byteOffset + a.byteOffset,
              out.size() * sizeof(T));
  return out;
}

std::string text(const tinygltf::Value& v, const char* key) {
  return v.Has(key) ? v.Get(key).Get<std::string>() : "(absent)";
}

TEST(Gltf, RoundTripsTrianglesPerFaceWithClasses) {
  const AnalysisReport report = c_part();
  const SolidReport& solid = report.solids[0];
  const tinygltf::Model g = parse_glb(report_glb(report));
  EXPECT_EQ(g.asset.version, "2.0");
  ASSERT_FALSE(g.nodes.empty());
  EXPECT_EQ(text(g.nodes[0].extras, "schema"), "demold.gltf/1");
  std::map<int, size_t> expected, got;
  for (FaceId f : solid.part.mesh.triangle_face) ++expected[f];
  int nodes = 0, typed = 0, untyped = 0;
  for (const tinygltf::Node& node : g.nodes) {
    if (node.mesh < 0 || !node.extras.Has("face_id")) continue;
    ++nodes;
    const tinygltf::Value& ex = node.extras;
    const int face = ex.Get("face_id").Get<int>();
    const FaceAccess& fa = solid.access.faces.at(face - 1);
    EXPECT_EQ(text(ex, "element"), element_name(fa.element));
    EXPECT_EQ(text(ex, "access"), access_name(fa.access));
    EXPECT_EQ(text(ex, "orientation"), orientation_name(fa.orientation));
    // Null in the JSON report is an absent member here, never 0.
    const int feature = solid.features.face_feature.at(face - 1);
    EXPECT_EQ(ex.Has("feature"), feature > 0) << "face " << face;
    if (feature > 0) {
      EXPECT_EQ(ex.Get("feature").Get<int>(), feature);
    }
    EXPECT_EQ(ex.Has("inaccessible_type"), fa.inaccessible_type != 0)
        << "face " << face;
    if (fa.inaccessible_type != 0) {
      EXPECT_EQ(ex.Get("inaccessible_type").Get<int>(), fa.inaccessible_type);
      ++typed;
    } else {
      ++untyped;
    }
    for (const tinygltf::Primitive& prim : g.meshes.at(node.mesh).primitives) {
      EXPECT_EQ(prim.mode, TINYGLTF_MODE_TRIANGLES);
      const std::vector<uint32_t> idx =
          read_accessor<uint32_t>(g, prim.indices);
      const std::vector<float> pos =
          read_accessor<float>(g, prim.attributes.at("POSITION"));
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
  // The C has faces of both kinds: the nulls were put to the test.
  EXPECT_GT(typed, 0);
  EXPECT_GT(untyped, 0);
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
  const tinygltf::Model g = parse_glb(report_glb(report));
  int floors = 0;
  for (const tinygltf::Node& node : g.nodes)
    if (node.extras.Has("face_id") &&
        node.extras.Get("face_id").Get<int>() == 4) {
      ++floors;
      const auto& prims = g.meshes.at(node.mesh).primitives;
      ASSERT_EQ(prims.size(), 2u);
      EXPECT_FALSE(prims[0].extras.Get("blocked").Get<bool>());
      EXPECT_TRUE(prims[1].extras.Get("blocked").Get<bool>());
      EXPECT_EQ(g.materials.at(prims[1].material).name, "blocked");
    }
  EXPECT_EQ(floors, 1);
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
