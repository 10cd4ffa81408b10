// Every valid part of ../shared/datasets/real runs through feature
// recognition along +z and -y without a crash; every face (so every
// side-core face) belongs to exactly one feature, and the verified release
// directions re-check with all the samples of their faces. Skips when
// ../shared is absent.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "demold/analyze.hpp"
#include "feature_invariants.hpp"
#include "real_parts.hpp"

namespace demold {
namespace {

namespace fs = std::filesystem;

TEST(FeaturesRealParts, EveryValidPartRecognizesWithTheInvariants) {
  const fs::path dir = fs::path(DEMOLD_SHARED_DIR) / "datasets" / "real";
  if (!fs::exists(dir / "MANIFEST.tsv")) GTEST_SKIP() << "no " << dir;
  int verified = 0, rechecked = 0, failed = 0, side_cores = 0, parts = 0;
  for (const testing::RealPart& rp : testing::valid_real_parts(dir)) {
    const std::string& file = rp.file;
    SCOPED_TRACE(file);
    LoadResult loaded;
    ASSERT_NO_THROW(loaded = load_part((dir / file).string()));
    for (const PartData& part : loaded.solids) {
      for (const Vec3& d : {Vec3{0, 0, 1}, Vec3{0, -1, 0}}) {
        const auto t0 = std::chrono::steady_clock::now();
        SolidReport r;
        ASSERT_NO_THROW(r = analyze_solid(part, d));
        RayScene scene(r.part.mesh);
        const FeatureResult& fr = r.features;
        for (const Feature& f : fr.features) verified += f.verified;
        side_cores += fr.side_cores;
        ++parts;
        rechecked += testing::check_feature_invariants(r.part, r.access, scene,
                                                       fr, &failed);
        if (std::getenv("DEMOLD_TEST_VERBOSE"))
          std::cout << file << " solid " << part.solid_index << " d (" << d.x
                    << "," << d.y << "," << d.z << "): " << part.faces.size()
                    << " faces, " << fr.features.size() << " features, "
                    << fr.side_cores << " side cores, " << fr.ms
                    << " ms features, "
                    << std::chrono::duration<double, std::milli>(
                           std::chrono::steady_clock::now() - t0)
                           .count()
                    << " ms total\n";
      }
    }
  }
  std::cout << parts << " solid runs, " << side_cores << " side cores, "
            << verified << " verified release directions, " << rechecked
            << " re-checked, " << failed << " did not\n";
  // The recognizer verifies with every interior sample, as the re-check
  // does: every verified direction must hold.
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(rechecked, verified);
}

}  // namespace
}  // namespace demold
