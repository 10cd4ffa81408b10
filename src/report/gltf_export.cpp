// Binary glTF of an analysis report through tinygltf (visual.hpp,
// report_glb): one node per face with its classes as extras, the parting
// loops as lines. Extras say null by leaving a member out, as the JSON
// report says null. Tests: tests/report/test_gltf.cpp.
#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "demold/error.hpp"
#include "demold/visual.hpp"

namespace demold {
namespace {

// nlohmann JSON as a tinygltf value; null members of an object are left out
// (glTF extras have no null: an absent member is the null of the report).
tinygltf::Value to_value(const nlohmann::json& j) {
  if (j.is_boolean()) return tinygltf::Value(j.get<bool>());
  if (j.is_number_integer()) return tinygltf::Value(j.get<int>());
  if (j.is_number()) return tinygltf::Value(j.get<double>());
  if (j.is_string()) return tinygltf::Value(j.get<std::string>());
  if (j.is_array()) {
    tinygltf::Value::Array a;
    for (const auto& e : j) a.push_back(to_value(e));
    return tinygltf::Value(std::move(a));
  }
  if (j.is_object()) {
    tinygltf::Value::Object o;
    for (const auto& [k, v] : j.items())
      if (!v.is_null()) o[k] = to_value(v);
    return tinygltf::Value(std::move(o));
  }
  return tinygltf::Value();
}

class GltfBuilder {
 public:
  GltfBuilder() { model_.buffers.resize(1); }
  tinygltf::Model& model() { return model_; }

  /// A buffer view of `bytes` (4-byte aligned) and an accessor on it.
  /// @param target 34962 (vertices) or 34963 (indices)
  /// @param type TINYGLTF_TYPE_VEC3 or TINYGLTF_TYPE_SCALAR
  int accessor(const void* data, size_t bytes, int target, int component,
               int type, size_t count) {
    std::vector<unsigned char>& bin = model_.buffers[0].data;
    while (bin.size() % 4) bin.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bin.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    bin.insert(bin.end(), p, p + bytes);
    model_.bufferViews.push_back(v);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    a.componentType = component;
    a.type = type;
    a.count = count;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }
  /// Positions: VEC3 floats with their bounds (glTF requires min and max).
  int positions(const std::vector<float>& xyz) {
    const int a = accessor(xyz.data(), xyz.size() * 4, 34962,
                           TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                           xyz.size() / 3);
    std::vector<double> lo(3, 1e300), hi(3, -1e300);
    for (size_t i = 0; i < xyz.size(); ++i) {
      lo[i % 3] = std::min<double>(lo[i % 3], xyz[i]);
      hi[i % 3] = std::max<double>(hi[i % 3], xyz[i]);
    }
    model_.accessors[a].minValues = lo;
    model_.accessors[a].maxValues = hi;
    return a;
  }
  int normals(const std::vector<float>& xyz) {
    return accessor(xyz.data(), xyz.size() * 4, 34962,
                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                    xyz.size() / 3);
  }
  int indices(const std::vector<uint32_t>& idx) {
    return accessor(idx.data(), idx.size() * 4, 34963,
                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                    idx.size());
  }
  void material(const char* name, Rgb c) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {c.r / 255.0, c.g / 255.0,
                                              c.b / 255.0, 1.0};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 0.7;
    model_.materials.push_back(m);
  }
  /// A node under the root holding `mesh`; returns nothing, the root lists it.
  void node(const std::string& name, tinygltf::Mesh mesh,
            const nlohmann::json& extras) {
    model_.meshes.push_back(std::move(mesh));
    tinygltf::Node n;
    n.name = name;
    n.mesh = static_cast<int>(model_.meshes.size()) - 1;
    n.extras = to_value(extras);
    model_.nodes.push_back(n);
    model_.nodes[0].children.push_back(static_cast<int>(model_.nodes.size()) -
                                       1);
  }

 private:
  tinygltf::Model model_;
};

/// One node per loop of the solid's parting line: a mesh of LINES.
void add_parting_nodes(GltfBuilder& b, const SolidReport& s, int material) {
  // The parting line's loops as lines (docs/design/parting-line.md).
  for (size_t k = 0; k < s.parting_line.loops.size(); ++k) {
    const PartingLoop& loop = s.parting_line.loops[k];
    if (loop.points.size() < 2) continue;
    std::vector<float> pos;
    for (const Vec3& p : loop.points)
      for (int c = 0; c < 3; ++c) pos.push_back(static_cast<float>(p[c]));
    std::vector<uint32_t> idx;
    const uint32_t n = static_cast<uint32_t>(loop.points.size());
    for (uint32_t i = 0; i + 1 < n; ++i) idx.insert(idx.end(), {i, i + 1});
    if (loop.closed) idx.insert(idx.end(), {n - 1, 0});
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = b.positions(pos);
    prim.indices = b.indices(idx);
    prim.mode = TINYGLTF_MODE_LINE;
    prim.material = material;
    tinygltf::Mesh mesh;
    mesh.name = "parting loop " + std::to_string(k + 1);
    mesh.primitives.push_back(prim);
    const int solid = s.part.solid_index;
    b.node("solid " + std::to_string(solid) + " parting loop " +
               std::to_string(k + 1),
           std::move(mesh),
           {{"solid", solid},
            {"parting_loop", k + 1},
            {"length", loop.length},
            {"closed", loop.closed},
            {"planar", loop.planar}});
  }
}

// The materials' order: the elements, then blocked, then the parting line.
constexpr Element kElements[] = {Element::kCavity,     Element::kCore,
                                 Element::kCoreCavity, Element::kSideCore,
                                 Element::kAdditional, Element::kUnknown};
constexpr int kBlockedMaterial = 6, kPartingMaterial = 7;

int material_of(Element e) {
  for (int i = 0; i < 6; ++i)
    if (kElements[i] == e) return i;
  return 5;
}

// The face's classes, null (left out) where the JSON report says null.
nlohmann::json face_extras(const SolidReport& s, const FaceAccess& fa,
                           Element shown) {
  const int feature =
      fa.id - 1 < static_cast<int>(s.features.face_feature.size())
          ? s.features.face_feature[fa.id - 1]
          : 0;
  using nlohmann::json;
  return {{"solid", s.part.solid_index},
          {"face_id", fa.id},
          {"surface", surface_type_name(fa.surface)},
          {"orientation", fa.orientation == Orientation::kUnknown
                              ? json(nullptr)
                              : json(orientation_name(fa.orientation))},
          {"access", access_name(fa.access)},
          {"element", element_name(fa.element)},
          {"shown_as", element_name(shown)},
          {"accessible_fraction", fa.accessible_fraction},
          {"inaccessible_type",
           fa.inaccessible_type ? json(fa.inaccessible_type) : json(nullptr)},
          {"feature", feature > 0 ? json(feature) : json(nullptr)},
          {"feature_type",
           feature > 0
               ? json(feature_type_name(s.features.features[feature - 1].type))
               : json(nullptr)}};
}

// The face's own vertices, with normals smoothed within the face, and its
// triangles as one primitive, two for a partial face (free, then blocked).
tinygltf::Mesh face_mesh(GltfBuilder& b, const SolidReport& s,
                         const FaceAccess& fa, Element shown,
                         const std::vector<uint8_t>& blocked) {
  const PartData& part = s.part;
  const FaceData& face = part.face(fa.id);
  std::map<uint32_t, uint32_t> local;
  std::vector<Vec3> acc;
  for (uint32_t t : face.triangles)
    for (uint32_t v : part.mesh.triangles[t])
      if (local.emplace(v, static_cast<uint32_t>(local.size())).second)
        acc.push_back({});
  for (uint32_t t : face.triangles) {
    const auto& tr = part.mesh.triangles[t];
    const Vec3 n = cross(part.mesh.vertices[tr[1]] - part.mesh.vertices[tr[0]],
                         part.mesh.vertices[tr[2]] - part.mesh.vertices[tr[0]]);
    for (uint32_t v : tr) acc[local[v]] += n;
  }
  std::vector<float> pos(3 * local.size()), nrm(3 * local.size());
  for (const auto& [v, i] : local) {
    const Vec3 p = part.mesh.vertices[v];
    Vec3 n = normalized(acc[i]);
    if (norm(n) < 0.5) n = {0, 0, 1};
    for (int k = 0; k < 3; ++k) {
      pos[3 * i + k] = static_cast<float>(p[k]);
      nrm[3 * i + k] = static_cast<float>(n[k]);
    }
  }
  const int pa = b.positions(pos);
  const int na = b.normals(nrm);
  tinygltf::Mesh mesh;
  mesh.name = "face " + std::to_string(fa.id);
  for (int part_blocked = 0; part_blocked < 2; ++part_blocked) {
    std::vector<uint32_t> idx;
    for (uint32_t t : face.triangles)
      if ((blocked[t] != 0) == (part_blocked != 0))
        for (uint32_t v : part.mesh.triangles[t]) idx.push_back(local[v]);
    if (idx.empty()) continue;
    int mat = material_of(shown);
    if (part_blocked)
      mat = kBlockedMaterial;
    else if (fa.access == Access::kPartiallyAccessible && !fa.regions.empty()) {
      const Orientation o = fa.regions.front().orientation;
      mat = material_of(o == Orientation::kPositive   ? Element::kCavity
                        : o == Orientation::kNegative ? Element::kCore
                                                      : Element::kCoreCavity);
    }
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = pa;
    prim.attributes["NORMAL"] = na;
    prim.indices = b.indices(idx);
    prim.material = mat;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.extras = to_value({{"blocked", part_blocked != 0}});
    mesh.primitives.push_back(prim);
  }
  return mesh;
}

}  // namespace

std::vector<uint8_t> report_glb(const AnalysisReport& report) {
  const Vec3 d = normalized(report.direction);
  GltfBuilder b;
  tinygltf::Model& m = b.model();
  m.asset.version = "2.0";
  m.asset.generator = "demold 0.1.0";
  for (Element e : kElements) b.material(element_name(e), element_colour(e));
  m.materials[5].name = "unknown";
  b.material("blocked", blocked_colour());
  b.material("parting_line", {20, 20, 20});
  tinygltf::Node root;
  root.name = "part";
  root.scale = {0.001, 0.001, 0.001};
  root.extras = to_value({{"schema", "demold.gltf/1"},
                          {"input", report.input},
                          {"units", "mm (scaled to m by this node)"},
                          {"direction", {d.x, d.y, d.z}}});
  m.nodes.push_back(root);
  for (const SolidReport& s : report.solids) {
    const std::vector<uint8_t> blocked = blocked_triangles(s, d);
    for (const FaceAccess& fa : s.access.faces) {
      if (s.part.face(fa.id).triangles.empty()) continue;
      const Element shown = display_element(s, fa.id);
      b.node("solid " + std::to_string(s.part.solid_index) + " face " +
                 std::to_string(fa.id),
             face_mesh(b, s, fa, shown, blocked), face_extras(s, fa, shown));
    }
    add_parting_nodes(b, s, kPartingMaterial);
  }
  m.scenes.resize(1);
  m.scenes[0].nodes = {0};
  m.defaultScene = 0;
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true))
    throw Error(ErrorKind::kInternal, "tinygltf cannot write the glTF model");
  const std::string bytes = out.str();
  return std::vector<uint8_t>(bytes.begin(), bytes.end());
}

void write_glb(const AnalysisReport& report, const std::string& path) {
  const std::vector<uint8_t> bytes = report_glb(report);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out)
    throw Error(ErrorKind::kWriteFailed, "cannot write glTF to '" + path + "'");
}

}  // namespace demold
