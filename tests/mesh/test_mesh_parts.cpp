// The labelled parts of datasets/ as STL (OCCT's StlAPI at a fine
// deflection), read back as meshes and analyzed in fast mode: per-patch
// classes agree with the labels of the B-rep faces they cover on >= 99 % of
// the area, and the side cores and release directions are those of the
// B-rep originals (labelled parts) and of the labels (feature parts).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

#include "brep/prepare.hpp"
#include "dataset_io.hpp"
#include "demold/analyze.hpp"
#include "demold/mesh.hpp"
#include "feature_parts.hpp"
#include "labelled_parts.hpp"

namespace demold {
namespace {

namespace fs = std::filesystem;

/// Linear deflection of the STL exports, relative to the diagonal.
constexpr double kStlDeflection = 2e-4;

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(dot(normalized(a), normalized(b)), -1.0, 1.0)) *
         180.0 / M_PI;
}

/// The part written as STL and read back as a mesh.
PartData mesh_of(const TopoDS_Shape& shape, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("demold_mesh_parts_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / (name + ".stl")).string();
  datasets::write_stl(shape, path, kStlDeflection, 10.0);
  LoadResult r = load_mesh(path);
  fs::remove(path);
  EXPECT_EQ(r.solids.size(), 1u);
  return std::move(r.solids.at(0));
}

/// The patch whose samples come nearest to `p`.
FaceId patch_at(const PartData& mesh, const Vec3& p) {
  FaceId best = 0;
  double best_d = 1e300;
  for (const FaceData& f : mesh.faces)
    for (const FaceSample& s : f.samples) {
      const double d = norm(s.point - p);
      if (d < best_d) {
        best_d = d;
        best = f.id;
      }
    }
  return best;
}

class MeshLabelledParts : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshLabelledParts, PatchesGetTheClassesOfTheFacesTheyCover) {
  const datasets::LabelledPart part = datasets::build_labelled_part(GetParam());
  const PartData brep = prepare_solid(part.shape, 1, LoadParams{}, nullptr);
  const SolidReport want = analyze_solid(brep, part.direction);
  const SolidReport got =
      analyze_solid(mesh_of(part.shape, part.name), part.direction);
  // B-rep face id -> its label.
  std::map<FaceId, const datasets::ExpectedFace*> label;
  for (const datasets::ExpectedFace& f : part.faces)
    label[datasets::face_at_probe(part.shape, f.probe, 1e-3)] = &f;
  // Every mesh triangle is cast back onto the B-rep's mesh along its normal
  // to find the face it covers.
  const RayScene brep_scene(want.part.mesh);
  const TaggedMesh& m = got.part.mesh;
  const double lift = 1e-3 * brep.size();
  double total = 0, agree = 0;
  std::map<std::string, double> disagreeing;
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const double area = m.triangle_area(t);
    if (!(area > 0)) continue;
    total += area;
    const Vec3 n = m.triangle_normal(t);
    const RayHit hit = brep_scene.intersect(
        Ray{m.triangle_centroid(t) + n * lift, -n, 0, float(3 * lift)});
    if (!hit.hit() || !label.count(hit.face)) continue;
    const datasets::ExpectedFace& e = *label[hit.face];
    const FaceAccess& fa = got.access.faces.at(m.triangle_face[t] - 1);
    const bool same =
        access_name(fa.access) == e.access &&
        (e.element.empty() || element_name(fa.element) == e.element);
    if (same)
      agree += area;
    else
      disagreeing[e.name + " as patch " + std::to_string(fa.id) + " " +
                  access_name(fa.access) + "/" + element_name(fa.element)] +=
          area;
  }
  std::string why;
  for (const auto& [what, area] : disagreeing)
    why += "\n  " + what + ": " + std::to_string(area) + " mm2";
  ASSERT_GT(total, 0);
  if (std::getenv("DEMOLD_TEST_VERBOSE"))
    std::cout << GetParam() << ": " << m.triangle_count() << " triangles, "
              << got.part.faces.size() << " patches, " << 100 * agree / total
              << " % of " << total << " mm2 agree" << why << "\n";
  EXPECT_GE(agree / total, 0.99) << "of " << total << " mm2:" << why;
  // The side cores and release directions of the B-rep original.
  EXPECT_EQ(got.features.side_cores, want.features.side_cores);
  EXPECT_EQ(got.summary.side_core_groups, want.summary.side_core_groups);
  // A through feature releases both ways: which end Appendix B's loop
  // starts from picks the sign (t_slot_oblique), so the opposite of the
  // B-rep's direction counts when the rays verified it.
  for (const Feature& f : want.features.features) {
    if (!f.has_release) continue;
    double best = 180;
    for (const Feature& g : got.features.features) {
      if (!g.has_release || g.type != f.type) continue;
      double a = angle_deg(g.release_direction, f.release_direction);
      if (g.verified && f.verified) a = std::min(a, 180 - a);
      best = std::min(best, a);
    }
    EXPECT_LE(best, 1.0) << feature_type_name(f.type) << " #" << f.id;
  }
}

INSTANTIATE_TEST_SUITE_P(Datasets, MeshLabelledParts,
                         ::testing::ValuesIn(datasets::labelled_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

class MeshFeatureParts : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshFeatureParts, SideCoresAndReleaseDirectionsAsLabelled) {
  const datasets::FeaturePart part = datasets::build_feature_part(GetParam());
  const SolidReport r =
      analyze_solid(mesh_of(part.shape, part.name), part.direction);
  const FeatureResult& fr = r.features;
  for (const datasets::ExpectedFeature& want : part.features) {
    if (want.absent) continue;
    std::vector<FaceId> patches;
    for (const Vec3& p : want.probes) patches.push_back(patch_at(r.part, p));
    const Feature* found = nullptr;
    double best = 180;
    for (const Feature& f : fr.features) {
      if (feature_type_name(f.type) != want.type) continue;
      bool all = true;
      for (FaceId x : patches)
        all &= std::count(f.faces.begin(), f.faces.end(), x) > 0;
      if (!all) continue;
      double a = want.has_release && f.has_release
                     ? angle_deg(f.release_direction, want.release)
                     : 0;
      if (want.either_sign) a = std::min(a, 180.0 - a);
      if (!found || a < best) {
        found = &f;
        best = a;
      }
    }
    ASSERT_NE(found, nullptr) << "no " << want.type << " feature";
    if (want.has_release) {
      EXPECT_TRUE(found->has_release) << want.type;
      EXPECT_LE(best, want.tolerance_deg) << want.type << " release direction";
    }
  }
  if (part.side_cores >= 0) {
    EXPECT_EQ(fr.side_cores, part.side_cores);
  }
}

INSTANTIATE_TEST_SUITE_P(Datasets, MeshFeatureParts,
                         ::testing::ValuesIn(datasets::feature_part_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace demold
