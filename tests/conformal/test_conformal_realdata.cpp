// The conformal-benchmark meshes (../shared/data/conformal-benchmark): FLASH's published figures
// are 1.26 (brain), 1.30 (lion) and 0.91 (david) degrees of mean |angle distortion|, no folds.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/conformal/spherical_conformal_map.h"
#include "core/io/mesh_io.h"

namespace ms {
namespace {

const std::filesystem::path kBenchmark = MORPHOSPHERE_SOURCE_DIR "/../shared/data/conformal-benchmark";

void expectBeatsFlash(const std::string& name, double flashMeanDeg) {
  const std::filesystem::path file = kBenchmark / (name + ".ply");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "missing " << file << " (the shared data folder is absent)";
  const TriangleMesh surface = readPly(file);
  const SphericalMapResult result = computeSphericalConformalMap(surface);
  EXPECT_LE(result.quality.angleDistortionMeanDeg, flashMeanDeg) << name;
  EXPECT_EQ(result.quality.foldedTriangles, 0) << name;
  EXPECT_LE(result.quality.massCentreNorm, 1e-9) << name;
  for (const Vec3& v : result.sphere.vertices) ASSERT_NEAR(v.norm(), 1.0, 1e-12);
}

TEST(ConformalBenchmark, Brain) { expectBeatsFlash("brain", 1.26); }
TEST(ConformalBenchmark, Lion) { expectBeatsFlash("lion", 1.30); }
TEST(ConformalBenchmark, David) { expectBeatsFlash("david", 0.91); }

}  // namespace
}  // namespace ms
