// The conformal-benchmark meshes (../shared/data/conformal-benchmark): FLASH's published figures
// are 1.26 (brain), 1.30 (lion) and 0.91 (david) degrees of mean |angle distortion|, no folds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>
#include <filesystem>

#include "core/conformal/spherical_conformal_map.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"

namespace ms {
namespace {

// ../shared/data beside the project, or MORPHOSPHERE_SHARED_DATA (a worktree elsewhere).
std::filesystem::path sharedData() {
  if (const char* folder = std::getenv("MORPHOSPHERE_SHARED_DATA")) return folder;
  return MORPHOSPHERE_SOURCE_DIR "/../shared/data";
}
const std::filesystem::path kBenchmark = sharedData() / "conformal-benchmark";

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

// The pycortex S1 white-matter and pial surfaces (152,893 vertices, deep folds). FLASH (the
// reference code in Octave) reaches 1.196 and 1.981 degrees with 25 and 119 folded triangles.
void expectFoldFreeCortex(const std::string& name, double flashMeanDeg) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "two 150k-vertex maps take minutes under AddressSanitizer; the normal build runs this test";
#endif
  const std::filesystem::path file = sharedData() / "cortex-surfaces" / (name + ".ply");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "missing " << file << " (the shared data folder is absent)";
  const TriangleMesh surface = readPly(file);
  const SphericalMapResult result = computeSphericalConformalMap(surface);
  EXPECT_EQ(result.quality.foldedTriangles, 0) << name;
  EXPECT_LE(result.quality.angleDistortionMeanDeg, flashMeanDeg) << name;
  EXPECT_LE(result.quality.massCentreNorm, 1e-9) << name;
}

TEST(ConformalCortex, WhiteMatter) { expectFoldFreeCortex("S1_white_lh", 1.196); }  // measured 1.1018
// FLASH's 1.981 folds 119 triangles; measured 1.8648 with none folded (2.0324 before the angle
// polish, 8.717 before the fold repair replaced the raised weights).
TEST(ConformalCortex, Pial) { expectFoldFreeCortex("S1_pial_lh", 1.981); }

// Every closed genus-0 mesh of libcgal-demo's data/meshes maps without a fold (extracted from the
// package's data.tar.gz into the build folder; skipped when the package is absent).
TEST(ConformalCgalMeshes, EveryClosedGenusZeroMeshMapsWithoutFolds) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the sweep maps ~50 meshes and takes minutes under AddressSanitizer; the normal build runs it";
#endif
  const std::filesystem::path archive = "/usr/share/doc/libcgal-demo/data.tar.gz";
  if (!std::filesystem::exists(archive)) GTEST_SKIP() << "libcgal-demo is not installed (" << archive << ")";
  const std::filesystem::path folder = std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "cgal-demo-data";
  std::filesystem::create_directories(folder);
  const std::string command = "tar -xzf " + archive.string() + " -C " + folder.string() + " data/meshes";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  int mapped = 0;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder / "data" / "meshes"))
    if (entry.path().extension() == ".off") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const std::filesystem::path& file : files) {
    TriangleMesh surface;
    SphericalMapResult map;
    try {
      surface = readOff(file);
      map = computeSphericalConformalMap(surface);
    } catch (const InvalidInputError&) {
      continue;  // not one closed genus-0 surface (or not a triangle mesh): not this test's concern
    }
    ++mapped;
    // u.off (86 vertices) is too coarse for the region repair's gnomonic charts (5 folds left); its
    // map starts from the convex embedding (32.3 degrees mean distortion, no fold).
    EXPECT_EQ(map.quality.foldedTriangles, 0) << file.filename();
    std::printf("%-28s %6d vertices  %3d folded  %.3f deg\n", file.filename().string().c_str(), surface.vertexCount(),
                map.quality.foldedTriangles, map.quality.angleDistortionMeanDeg);
    EXPECT_LE(map.quality.massCentreNorm, 1e-9) << file.filename();
  }
  EXPECT_GE(mapped, 50);  // 53 of the .off files are closed genus-0 triangle meshes
}

// Every finch skull of ../shared/data that is one closed genus-0 surface once welded (37 of the
// 100; the others have handles or several parts) maps without a fold, centred. Measured: 0 folds
// on all 37, mean distortion up to 3.36 degrees, 1.5 s for all.
TEST(ConformalFinchSkulls, EveryGenusZeroSkullMapsWithoutFolds) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "37 maps take a minute under AddressSanitizer; the normal build runs this test";
#endif
  const std::filesystem::path folder = sharedData() / "finch-skulls";
  if (!std::filesystem::is_directory(folder)) GTEST_SKIP() << "missing " << folder << " (the shared data folder is absent)";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".stl") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  int mapped = 0;
  for (const std::filesystem::path& file : files) {
    SphericalMapResult map;
    try {
      map = computeSphericalConformalMap(readMesh(file));
    } catch (const InvalidInputError&) {
      continue;  // handles or several components: the topology check's concern, not this test's
    }
    ++mapped;
    EXPECT_EQ(map.quality.foldedTriangles, 0) << file.filename();
    EXPECT_LE(map.quality.massCentreNorm, 1e-9) << file.filename();
  }
  EXPECT_EQ(mapped, 37);
}

TEST(ConformalBenchmark, Brain) { expectBeatsFlash("brain", 1.26); }
TEST(ConformalBenchmark, Lion) { expectBeatsFlash("lion", 1.30); }
TEST(ConformalBenchmark, David) { expectBeatsFlash("david", 0.91); }

}  // namespace
}  // namespace ms
