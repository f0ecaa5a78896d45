// Preparation on real scans (../shared/data): a subset of the finch skulls and the brain surface.
// The full 100-skull measurement is tests/prepare/measure_finch_skulls.sh (docs/prepare.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/prepare/prepare_surface.h"
#include "core/prepare/surface_deviation.h"
#include "core/topology/topology_check.h"

namespace ms {
namespace {

const std::filesystem::path kData = MORPHOSPHERE_SOURCE_DIR "/../shared/data";

TEST(PrepareRealData, TenFinchSkullsBecomeValidGenusZeroCloseToTheInput) {
  const std::filesystem::path folder = kData / "finch-skulls";
  if (!std::filesystem::is_directory(folder)) GTEST_SKIP() << "missing " << folder << " (shared real data)";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".stl") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 10u);
  int valid = 0, changed = 0;
  for (size_t i = 0; i < 10; ++i) {  // every tenth skull
    const size_t index = i * files.size() / 10;
    const TriangleMesh mesh = readMesh(files[index]);
    try {
      const PreparationResult r = prepareSurface(mesh);
      const TopologyReport check = checkTopology(r.mesh);  // independent of the pipeline's own check
      EXPECT_TRUE(check.validGenus0 && check.outwardOriented) << files[index];
      EXPECT_LT(r.deviation.meanRelative(), 0.005) << files[index];
      if (r.changed) {
        ++changed;
        EXPECT_FALSE(r.repairAttempts.empty()) << files[index];
        // The reported deviation is the one an independent measurement finds.
        EXPECT_DOUBLE_EQ(measureSurfaceDeviation(mesh, r.mesh).twoSided.mean, r.deviation.twoSided.mean);
      }
      ++valid;
    } catch (const InvalidInputError& e) {
      EXPECT_GT(std::string(e.what()).size(), 40u) << "a refusal must say why: " << files[index];
    }
  }
  EXPECT_GE(valid, 9);
  EXPECT_GE(changed, 1);  // the subset holds skulls that needed repair
}

TEST(PrepareRealData, BrainSimplifiedTo20000VerticesDeviatesLittle) {
  const std::filesystem::path file = kData / "conformal-benchmark" / "brain.ply";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "missing " << file << " (shared real data)";
  const TriangleMesh brain = readMesh(file);
  PreparationOptions options;
  options.targetVertices = 20000;
  const PreparationResult r = prepareSurface(brain, options);
  EXPECT_EQ(r.verticesAfter, 20000);
  EXPECT_TRUE(r.resultReport.validGenus0);
  EXPECT_LE(r.deviation.meanRelative(), 0.002);
}

}  // namespace
}  // namespace ms
