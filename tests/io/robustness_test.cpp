// The fuzz seed corpus reads as intended, every reader rejects the other formats' bytes with a
// typed error, and readMeshFromMemory honours cancellation.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/progress.h"
#include "tests/io/io_test_support.h"

namespace ms::test {
namespace {

const std::filesystem::path kCorpus = std::filesystem::path(MORPHOSPHERE_SOURCE_DIR) / "tests/fuzz/corpus";

struct Seed {
  std::filesystem::path path;
  MeshFormat format;
};

std::vector<Seed> seeds() {
  std::vector<Seed> all;
  const std::pair<const char*, MeshFormat> targets[] = {
      {"fuzz_ply", MeshFormat::Ply}, {"fuzz_obj", MeshFormat::Obj}, {"fuzz_stl", MeshFormat::Stl}, {"fuzz_off", MeshFormat::Off}};
  for (const auto& [folder, format] : targets) {
    if (!std::filesystem::is_directory(kCorpus / folder)) continue;
    // The hand-written seeds carry an extension; the fuzzer's own finds (hash names) are replayed
    // by tests/fuzz/replay_test.cpp.
    for (const auto& entry : std::filesystem::directory_iterator(kCorpus / folder))
      if (entry.path().has_extension()) all.push_back({entry.path(), format});
  }
  std::sort(all.begin(), all.end(), [](const Seed& a, const Seed& b) { return a.path < b.path; });
  return all;
}

TEST(Robustness, FuzzSeedsAreValidCubesAndOtherReadersRejectThem) {
  const std::vector<Seed> all = seeds();
  ASSERT_GE(all.size(), 8u) << "seed corpus missing under " << kCorpus;
  for (const Seed& seed : all) {
    SCOPED_TRACE(seed.path.string());
    const std::string bytes = readWholeFile(seed.path);
    const TriangleMesh cube = readBytes(bytes, seed.format);
    EXPECT_EQ(cube.triangleCount(), cube.vertexCount() == 3 ? 1 : 12);
    EXPECT_NEAR(std::abs(signedVolume(cube)), cube.vertexCount() == 3 ? 0.0 : 1.0, 1e-12);
    for (MeshFormat other : {MeshFormat::Ply, MeshFormat::Obj, MeshFormat::Stl, MeshFormat::Off}) {
      if (other == seed.format) continue;
      EXPECT_THROW(readBytes(bytes, other), ParseError);
    }
  }
}

TEST(Robustness, ReadingHonoursCancellation) {
  const std::string bytes = plyBytes(cubeTriangulated());
  std::atomic<bool> cancel{true};
  int reports = 0;
  const Progress progress([&](double, const std::string&) { ++reports; }, &cancel);
  EXPECT_THROW(readMeshFromMemory(bytes, MeshFormat::Ply, "cancelled", nullptr, progress), CancelledError);
  EXPECT_GE(reports, 1);
  cancel = false;
  EXPECT_EQ(readMeshFromMemory(bytes, MeshFormat::Ply, "not cancelled", nullptr, progress).triangleCount(), 12);
}

}  // namespace
}  // namespace ms::test
