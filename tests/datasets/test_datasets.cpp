// Tests of the labelled parts: geometry validity, probes, coverage, the
// STEP round trip, the JSON form, and a brute-force check of every
// expectation (oracle.hpp). The structural checks are written here again,
// independently of datasets' own check_labelled_part, and the last tests
// show that each check does fail on a corrupted part.

#include <gtest/gtest.h>
#include <unistd.h>

#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Surface.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "dataset_io.hpp"
#include "labelled_parts.hpp"
#include "oracle.hpp"

namespace ds = demold::datasets;
using demold::Vec3;

namespace {

const ds::LabelledPart& part_named(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, ds::LabelledPart> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it == cache.end()) {
    ds::silence_occt_messages();
    it = cache.emplace(name, ds::build_labelled_part(name)).first;
  }
  return it->second;
}

double dist(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  BRepExtrema_DistShapeShape d(a, b);
  return d.IsDone() ? d.Value() : -1;
}

Vec3 outward_normal(const TopoDS_Face& face, const Vec3& p) {
  const Handle(Geom_Surface) s = BRep_Tool::Surface(face);
  GeomAPI_ProjectPointOnSurf proj(gp_Pnt(p.x, p.y, p.z), s);
  double u = 0, v = 0;
  proj.LowerDistanceParameters(u, v);
  GeomLProp_SLProps props(s, u, v, 1, 1e-9);
  gp_Dir n = props.Normal();
  if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
  return {n.X(), n.Y(), n.Z()};
}

std::string str(const Vec3& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " +
         std::to_string(v.z) + ")";
}

/// Problems with the solid itself: one valid, closed, positive solid.
std::vector<std::string> solid_problems(const TopoDS_Shape& shape) {
  std::vector<std::string> out;
  int solids = 0;
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next()) ++solids;
  if (solids != 1) out.push_back(std::to_string(solids) + " solids");
  if (!BRepCheck_Analyzer(shape).IsValid()) out.push_back("BRepCheck invalid");
  for (TopExp_Explorer ex(shape, TopAbs_SHELL); ex.More(); ex.Next())
    if (!BRep_Tool::IsClosed(ex.Current())) out.push_back("open shell");
  GProp_GProps props;
  BRepGProp::VolumeProperties(shape, props);
  if (!(props.Mass() > 0)) out.push_back("volume not positive");
  return out;
}

/// Problems with the probes of `faces` on `shape`: each probe within
/// 1e-6 * size of exactly one face, more than 1% of the size from every
/// other face and from its own face's edges; (if check_normals) the normal
/// there equal to the label's within 1e-6 and, for non-dual faces, the sign
/// of normal.d matching the orientation; every face hit by exactly one probe.
std::vector<std::string> probe_problems(
    const TopoDS_Shape& shape, const std::vector<ds::ExpectedFace>& faces,
    const Vec3& direction, bool check_normals) {
  std::vector<std::string> out;
  const double size = ds::shape_size(shape);
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(shape, TopAbs_FACE, map);
  std::vector<int> labels(map.Extent() + 1, 0);
  const double band = std::sin(0.5 * M_PI / 180.0);
  for (const ds::ExpectedFace& f : faces) {
    const TopoDS_Vertex v =
        BRepBuilderAPI_MakeVertex(gp_Pnt(f.probe.x, f.probe.y, f.probe.z));
    int on = 0;
    for (int i = 1; i <= map.Extent(); ++i) {
      const double d = dist(v, map(i));
      if (d >= 0 && d < 1e-6 * size) {
        ++on;
        ++labels[i];
        const TopoDS_Face& face = TopoDS::Face(map(i));
        for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next())
          if (dist(v, ex.Current()) < 1e-2 * size)
            out.push_back(f.name + ": probe near an edge of its face");
        if (!check_normals) continue;
        const Vec3 n = outward_normal(face, f.probe);
        if (demold::norm(n - f.normal) > 1e-6)
          out.push_back(f.name + ": normal " + str(n) + " != label " +
                        str(f.normal));
      } else if (d >= 0 && d < 1e-2 * size) {
        out.push_back(f.name + ": probe within the margin of face " +
                      std::to_string(i));
      } else if (d < 0) {
        out.push_back(f.name + ": distance failed");
      }
    }
    if (on != 1)
      out.push_back(f.name + ": on " + std::to_string(on) + " faces");
    if (check_normals && f.orientation != ds::kDual) {
      const double c = demold::dot(f.normal, direction);
      const bool ok = f.orientation == ds::kPositive   ? c > band
                      : f.orientation == ds::kNegative ? c < -band
                                                       : std::abs(c) <= band;
      if (!ok)
        out.push_back(f.name +
                      ": orientation vs normal.d = " + std::to_string(c));
    }
  }
  for (int i = 1; i <= map.Extent(); ++i)
    if (labels[i] != 1)
      out.push_back("face " + std::to_string(i) + " has " +
                    std::to_string(labels[i]) + " labels");
  return out;
}

/// The ExpectedFace whose probe lies on face `face` (nullptr if none).
const ds::ExpectedFace* label_of(const ds::LabelledPart& part,
                                 const TopoDS_Face& face) {
  const double tol = 1e-6 * ds::shape_size(part.shape);
  for (const ds::ExpectedFace& f : part.faces) {
    const TopoDS_Vertex v =
        BRepBuilderAPI_MakeVertex(gp_Pnt(f.probe.x, f.probe.y, f.probe.z));
    if (dist(v, face) < tol) return &f;
  }
  return nullptr;
}

/// Differences between the oracle's conclusions and the labels, for every
/// face of the part (only the fields the labels check).
std::vector<std::string> oracle_disagreements(const ds::LabelledPart& part,
                                              double spacing) {
  std::vector<std::string> out;
  ds::testing::Oracle oracle(part.shape, part.direction);
  for (int id = 1; id <= oracle.face_count(); ++id) {
    const ds::ExpectedFace* f = label_of(part, oracle.face(id));
    if (!f) {
      out.push_back("face " + std::to_string(id) + " unlabelled");
      continue;
    }
    const ds::testing::OracleFace got = oracle.classify(id, spacing);
    auto differ = [&](const char* field, const std::string& want,
                      const std::string& have) {
      if (want != have)
        out.push_back(f->name + ": " + field + " expected '" + want +
                      "', oracle '" + have + "' (" +
                      std::to_string(got.samples) + " samples)");
    };
    differ("orientation", f->orientation, got.orientation);
    differ("access", f->access, got.access);
    if (!f->element.empty()) differ("element", f->element, got.element);
    if (f->boundary) differ("boundary", *f->boundary, got.boundary);
    if (f->inaccessible_type)
      differ("inaccessible_type", std::to_string(*f->inaccessible_type),
             std::to_string(got.inaccessible_type));
    if (!f->regions.empty()) {
      std::map<std::string, std::string> want;
      for (const auto& [o, a] : f->regions)
        if (!want.emplace(o, a).second)
          out.push_back(f->name + ": region " + o + " listed twice");
      for (const auto& [o, a] : want) {
        auto it = got.regions.find(o);
        differ(("region " + o).c_str(), a,
               it == got.regions.end() ? "absent" : it->second);
      }
      for (const auto& [o, a] : got.regions)
        if (!want.count(o)) differ(("region " + o).c_str(), "absent", a);
    }
  }
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += "\n  " + x;
  return s;
}

// The spacing of the oracle's samples: fine enough to hit the narrowest
// labelled feature (the 1.6 mm shadow strips of box_horizontal_cylinder).
constexpr double kOracleSpacing = 0.8;

class PartTest : public ::testing::TestWithParam<std::string> {
 protected:
  const ds::LabelledPart& part() const { return part_named(GetParam()); }
};

TEST_P(PartTest, IsOneValidClosedSolid) {
  const std::vector<std::string> problems = solid_problems(part().shape);
  EXPECT_TRUE(problems.empty()) << join(problems);
  EXPECT_NEAR(demold::norm(part().direction), 1.0, 1e-12);
  const double size = ds::shape_size(part().shape);
  EXPECT_GT(size, 20.0);
  EXPECT_LT(size, 200.0);  // 20..120 mm parts, diagonals up to ~170
}

TEST_P(PartTest, ProbesOnExactlyOneFaceWithNormalsAndCoverage) {
  const std::vector<std::string> problems = probe_problems(
      part().shape, part().faces, part().direction, /*check_normals=*/true);
  EXPECT_TRUE(problems.empty()) << join(problems);
}

TEST_P(PartTest, FaceNamesUniqueAndSnakeCase) {
  std::set<std::string> names;
  const std::regex snake("[a-z][a-z0-9_]*");
  for (const ds::ExpectedFace& f : part().faces) {
    EXPECT_TRUE(names.insert(f.name).second) << "duplicate " << f.name;
    EXPECT_TRUE(std::regex_match(f.name, snake)) << f.name;
  }
  EXPECT_TRUE(std::regex_match(part().name, snake)) << part().name;
  EXPECT_FALSE(part().description.empty());
}

TEST_P(PartTest, PassesLibraryChecks) {
  const std::vector<std::string> problems = ds::check_labelled_part(part());
  EXPECT_TRUE(problems.empty()) << join(problems);
}

TEST_P(PartTest, StepRoundTripKeepsFacesAndProbes) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() /
                       ("demold_test_datasets_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / (part().name + ".step")).string();
  ds::write_step(part().shape, path);

  STEPControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
  ASSERT_GT(reader.TransferRoots(), 0);
  const TopoDS_Shape back = reader.OneShape();
  fs::remove(path);
  std::error_code ec;
  fs::remove(dir, ec);  // fails harmlessly while other tests use it

  TopoDS_Shape solid;
  int solids = 0;
  for (TopExp_Explorer ex(back, TopAbs_SOLID); ex.More(); ex.Next()) {
    solid = ex.Current();
    ++solids;
  }
  ASSERT_EQ(solids, 1);
  TopTools_IndexedMapOfShape before, after;
  TopExp::MapShapes(part().shape, TopAbs_FACE, before);
  TopExp::MapShapes(solid, TopAbs_FACE, after);
  EXPECT_EQ(before.Extent(), after.Extent());
  // Ids may be renumbered, but every probe must still find its one face,
  // with the same outward normal.
  const std::vector<std::string> problems = probe_problems(
      solid, part().faces, part().direction, /*check_normals=*/true);
  EXPECT_TRUE(problems.empty()) << join(problems);
}

TEST_P(PartTest, ExpectedJsonMatchesLabels) {
  const nlohmann::json j = nlohmann::json::parse(ds::expected_json(part()));
  EXPECT_EQ(j.at("name"), part().name);
  EXPECT_EQ(j.at("description"), part().description);
  ASSERT_EQ(j.at("direction").size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(j.at("direction")[k].get<double>(), part().direction[k]);
  ASSERT_EQ(j.at("faces").size(), part().faces.size());
  for (size_t i = 0; i < part().faces.size(); ++i) {
    const ds::ExpectedFace& f = part().faces[i];
    const nlohmann::json& jf = j.at("faces")[i];
    EXPECT_EQ(jf.at("name"), f.name);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(jf.at("probe")[k].get<double>(), f.probe[k]);
      EXPECT_EQ(jf.at("normal")[k].get<double>(), f.normal[k]);
    }
    EXPECT_EQ(jf.at("orientation"), f.orientation);
    EXPECT_EQ(jf.at("access"), f.access);
    EXPECT_EQ(jf.contains("element"), !f.element.empty()) << f.name;
    if (!f.element.empty()) {
      EXPECT_EQ(jf.at("element"), f.element);
    }
    EXPECT_EQ(jf.contains("boundary"), f.boundary.has_value()) << f.name;
    if (f.boundary) {
      if (f.boundary->empty())
        EXPECT_TRUE(jf.at("boundary").is_null()) << f.name;
      else
        EXPECT_EQ(jf.at("boundary"), *f.boundary);
    }
    EXPECT_EQ(jf.contains("inaccessible_type"), f.inaccessible_type.has_value())
        << f.name;
    if (f.inaccessible_type) {
      if (*f.inaccessible_type == 0)
        EXPECT_TRUE(jf.at("inaccessible_type").is_null()) << f.name;
      else
        EXPECT_EQ(jf.at("inaccessible_type"), *f.inaccessible_type);
    }
    EXPECT_EQ(jf.contains("regions"), !f.regions.empty()) << f.name;
    if (!f.regions.empty()) {
      ASSERT_EQ(jf.at("regions").size(), f.regions.size());
      for (size_t r = 0; r < f.regions.size(); ++r) {
        EXPECT_EQ(jf.at("regions")[r].at("orientation"), f.regions[r].first);
        EXPECT_EQ(jf.at("regions")[r].at("access"), f.regions[r].second);
      }
    }
  }
}

TEST_P(PartTest, BruteForceOracleAgreesWithEveryExpectation) {
  const std::vector<std::string> problems =
      oracle_disagreements(part(), kOracleSpacing);
  EXPECT_TRUE(problems.empty()) << join(problems);
}

INSTANTIATE_TEST_SUITE_P(Parts, PartTest,
                         ::testing::ValuesIn(ds::labelled_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(Datasets, CatalogueNamesUniqueAndEnough) {
  const std::vector<std::string> names = ds::labelled_part_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(),
            names.size());
  EXPECT_GE(names.size(), 12u);
  EXPECT_THROW(ds::build_labelled_part("no_such_part"), std::invalid_argument);
}

TEST(Datasets, EveryClassIsCovered) {
  // The suite is only useful to the pipeline if each class occurs somewhere.
  std::set<std::string> seen;
  for (const std::string& name : ds::labelled_part_names()) {
    for (const ds::ExpectedFace& f : part_named(name).faces) {
      seen.insert("o:" + f.orientation);
      seen.insert("a:" + f.access);
      if (!f.element.empty()) seen.insert("e:" + f.element);
      if (f.boundary && !f.boundary->empty()) seen.insert("b:" + *f.boundary);
      if (f.inaccessible_type && *f.inaccessible_type)
        seen.insert("t:" + std::to_string(*f.inaccessible_type));
    }
  }
  for (const char* want :
       {"o:positive", "o:negative", "o:perpendicular", "o:dual",
        "a:fully_accessible", "a:fully_inaccessible", "a:partially_accessible",
        "e:cavity", "e:core", "e:core_cavity", "e:side_core",
        "b:outer_boundary_inaccessible", "b:partial_outer_boundary_accessible",
        "t:1", "t:2"})
    EXPECT_TRUE(seen.count(want)) << want;
}

TEST(Datasets, FormatDirectionRoundTrips) {
  const Vec3 d = demold::normalized(Vec3{0.1, -0.2, 0.3});
  const std::string s = ds::format_direction(d);
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(s.c_str(), "%lf,%lf,%lf", &x, &y, &z), 3) << s;
  EXPECT_EQ(x, d.x);
  EXPECT_EQ(y, d.y);
  EXPECT_EQ(z, d.z);
  EXPECT_EQ(ds::format_direction({0, 0, 1}), "0,0,1");
}

// ---- the checks above must be able to fail ------------------------------

TEST(DatasetChecks, ProbeChecksCatchCorruption) {
  const ds::LabelledPart& good = part_named("t_slot");
  auto problems = [&](const std::vector<ds::ExpectedFace>& faces) {
    return probe_problems(good.shape, faces, good.direction, true);
  };
  ASSERT_TRUE(problems(good.faces).empty());

  std::vector<ds::ExpectedFace> faces = good.faces;
  faces[6].probe = faces[6].probe + faces[6].normal * 1.0;  // off the face
  EXPECT_FALSE(problems(faces).empty());

  faces = good.faces;
  faces[6].probe = {20, 20, 15};  // on the floor's edge with the slot wall
  EXPECT_FALSE(problems(faces).empty());

  faces = good.faces;
  faces[6].normal = -faces[6].normal;  // wrong normal
  EXPECT_FALSE(problems(faces).empty());

  faces = good.faces;
  faces[6].orientation = ds::kNegative;  // orientation against normal.d
  EXPECT_FALSE(problems(faces).empty());

  faces = good.faces;
  faces.pop_back();  // a face without a label
  EXPECT_FALSE(problems(faces).empty());

  faces = good.faces;
  faces.push_back(faces[0]);  // a face with two labels, a duplicate name
  EXPECT_FALSE(problems(faces).empty());
  ds::LabelledPart dup = good;
  dup.faces = faces;
  EXPECT_FALSE(ds::check_labelled_part(dup).empty());
}

TEST(DatasetChecks, OracleCatchesWrongExpectations) {
  ds::LabelledPart part = part_named("t_slot");
  ASSERT_TRUE(oracle_disagreements(part, 2.0).empty());
  const ds::LabelledPart pristine = part;
  auto find = [&](const std::string& name) -> ds::ExpectedFace& {
    for (ds::ExpectedFace& f : part.faces)
      if (f.name == name) return f;
    throw std::runtime_error("no face " + name);
  };
  // Each corruption alone must be caught.
  find("slot_floor").access = ds::kFullyInaccessible;
  EXPECT_FALSE(oracle_disagreements(part, 2.0).empty());
  part = pristine;
  find("slot_floor").boundary = ds::kOuterBoundaryInaccessible;
  EXPECT_FALSE(oracle_disagreements(part, 2.0).empty());
  part = pristine;
  find("neck_wall_x30").element = ds::kCoreCavity;
  EXPECT_FALSE(oracle_disagreements(part, 2.0).empty());
  part = pristine;
  find("shoulder_underside_left").inaccessible_type = 2;
  EXPECT_FALSE(oracle_disagreements(part, 2.0).empty());
  part = pristine;
  find("top_left").orientation = ds::kPerpendicular;
  EXPECT_FALSE(oracle_disagreements(part, 2.0).empty());

  ds::LabelledPart rod = part_named("box_horizontal_cylinder");
  for (ds::ExpectedFace& f : rod.faces)
    if (f.name == "cylinder") f.regions[1].second = ds::kFullyAccessible;
  EXPECT_FALSE(oracle_disagreements(rod, 2.0).empty());
}

}  // namespace
