// The conformal-map cache: entries come back bit for bit, a truncated or corrupt entry is ignored
// (and recomputed by the pipeline, with the same output), the folder stays within its bound
// (least recently used first out), two processes writing and reading one folder never see a
// partial entry, and the folder follows XDG.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "core/conformal/spherical_conformal_map.h"
#include "core/mesh/icosphere.h"
#include "core/pipeline/conformal_map_cache.h"
#include "core/pipeline/project_analysis.h"
#include "tests/common/process_scratch.h"
#include "tests/pipeline/pipeline_test_support.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

const test::ProcessScratch scratch("ms_map_cache_");

CachedConformalMap mapOf(const TriangleMesh& mesh) {
  const SphericalMapResult map = computeSphericalConformalMap(mesh);
  return {map.sphere.vertices, map.quality, map.notes};
}

// An entry of `vertices` unit vectors (distinct contents per seed), without computing a map.
CachedConformalMap syntheticEntry(int vertices, int seed) {
  CachedConformalMap entry;
  for (int v = 0; v < vertices; ++v)
    entry.sphere.push_back(Vec3(std::sin(v + seed), std::cos(3.0 * v - seed), 0.5 + seed).normalized());
  entry.quality.angleDistortionMeanDeg = seed;
  entry.notes = {"note " + std::to_string(seed)};
  return entry;
}

fs::path onlyEntry(const fs::path& folder) {
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".map") return e.path();
  return {};
}

TEST(ConformalMapCache, GivesBackTheComputedMapBitForBit) {
  const TriangleMesh mesh = makeIcosphere(3);
  ConformalMapCache cache({scratch.fresh("roundtrip"), 1 << 30});
  const std::string key = ConformalMapCache::key(meshContentHash(mesh), {});
  EXPECT_FALSE(cache.load(key, mesh.vertexCount()));
  const CachedConformalMap map = mapOf(mesh);
  cache.store(key, map);
  const std::optional<CachedConformalMap> back = cache.load(key, mesh.vertexCount());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->sphere, map.sphere);
  EXPECT_EQ(back->notes, map.notes);
  EXPECT_EQ(back->quality.angleDistortionMaxDeg, map.quality.angleDistortionMaxDeg);
  EXPECT_EQ(back->quality.foldedTriangles, map.quality.foldedTriangles);
  EXPECT_FALSE(cache.load(key, mesh.vertexCount() + 1));  // another mesh size: not this entry
  EXPECT_EQ(cache.stats().hits, 1);
}

TEST(ConformalMapCache, KeysChangeWithTheMeshAndTheOptionsThatChangeTheMapOnly) {
  TriangleMesh mesh = makeIcosphere(2);
  const std::string hash = meshContentHash(mesh);
  mesh.vertices[7].x() = std::nextafter(mesh.vertices[7].x(), 2.0);
  EXPECT_NE(meshContentHash(mesh), hash);
  SphericalConformalMapOptions options;
  const std::string key = ConformalMapCache::key(hash, options);
  options.threads = 7;  // the output does not depend on it
  EXPECT_EQ(ConformalMapCache::key(hash, options), key);
  options.refinementIterations = 2;
  EXPECT_NE(ConformalMapCache::key(hash, options), key);
}

TEST(ConformalMapCache, ATruncatedOrCorruptEntryIsIgnoredAndRemoved) {
  const fs::path folder = scratch.fresh("corrupt");
  ConformalMapCache cache({folder, 1 << 30});
  const CachedConformalMap entry = syntheticEntry(500, 1);
  for (const char* damage : {"truncate", "flip", "empty"}) {
    SCOPED_TRACE(damage);
    cache.store("k", entry);
    const fs::path path = onlyEntry(folder);
    ASSERT_FALSE(path.empty());
    const auto size = fs::file_size(path);
    if (std::string(damage) == "truncate") fs::resize_file(path, size - 100);
    if (std::string(damage) == "empty") fs::resize_file(path, 0);
    if (std::string(damage) == "flip") {
      std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(static_cast<std::streamoff>(size / 2));
      f.put('\x5a');
    }
    EXPECT_FALSE(cache.load("k", 500));
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_EQ(cache.stats().corrupt, 3);
}

TEST(ConformalMapCache, ThePipelineRecomputesATruncatedEntryWithTheSameResult) {
  const Project project = test::smallSample(scratch.fresh("pipeline"), 2);
  const fs::path folder = scratch.fresh("pipeline_cache");
  ProjectAnalysisOptions options;
  options.shapeAnalysis = false;
  options.cache = std::make_shared<ConformalMapCache>(ConformalMapCacheOptions{folder, 1 << 30});
  ProjectAnalysis first(project, options);
  first.update();
  for (const auto& e : fs::directory_iterator(folder)) fs::resize_file(e.path(), fs::file_size(e.path()) / 2);
  ProjectAnalysis second(project, options);
  second.update();
  EXPECT_EQ(second.lastUpdateCounts().conformalMaps, 4);
  EXPECT_EQ(second.lastUpdateCounts().cachedMaps, 0);
  ProjectAnalysis third(project, options);
  third.update();
  EXPECT_EQ(third.lastUpdateCounts().cachedMaps, 4);
  for (size_t i = 0; i < project.specimens.size(); ++i) {
    EXPECT_EQ(first.results().specimens[i].map->sphere, second.results().specimens[i].map->sphere);
    EXPECT_EQ(first.results().specimens[i].map->sphere, third.results().specimens[i].map->sphere);
    EXPECT_EQ(first.results().specimens[i].remesh->remesh.vertices, third.results().specimens[i].remesh->remesh.vertices);
  }
}

TEST(ConformalMapCache, StaysWithinItsBoundDroppingTheLeastRecentlyUsed) {
  const fs::path folder = scratch.fresh("bound");
  const CachedConformalMap a = syntheticEntry(2000, 1), b = syntheticEntry(2000, 2), c = syntheticEntry(2000, 3);
  ConformalMapCache probe({folder, 1 << 30});
  probe.store("probe", a);
  const std::uint64_t entryBytes = probe.sizeOnDisk();
  fs::remove_all(folder);
  ConformalMapCache cache({folder, 2 * entryBytes + entryBytes / 2});  // room for two
  cache.store("a", a);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  cache.store("b", b);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(cache.load("a", 2000));  // a is now the most recently used
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  cache.store("c", c);
  EXPECT_LE(cache.sizeOnDisk(), 2 * entryBytes + entryBytes / 2);
  EXPECT_TRUE(cache.load("a", 2000));
  EXPECT_FALSE(cache.load("b", 2000));
  EXPECT_TRUE(cache.load("c", 2000));
  EXPECT_EQ(cache.stats().evicted, 1);
}

TEST(ConformalMapCache, TwoProcessesWritingAndReadingOneFolderSeeWholeEntriesOnly) {
  const fs::path folder = scratch.fresh("processes");
  const CachedConformalMap shared = syntheticEntry(20000, 5);
  // Each process stores the shared key again and again (renames over each other) and reads it
  // back, plus entries of its own, under a bound that keeps evicting.
  auto work = [&](int process) {
    ConformalMapCache cache({folder, 6 * 500000});
    int bad = 0;
    for (int round = 0; round < 40; ++round) {
      cache.store("shared", shared);
      cache.store("own" + std::to_string(process) + "_" + std::to_string(round % 5), syntheticEntry(3000, round % 5));
      const std::optional<CachedConformalMap> back = cache.load("shared", 20000);
      if (back && back->sphere != shared.sphere) ++bad;
    }
    return bad + cache.stats().corrupt * 1000;
  };
  std::vector<pid_t> children;
  for (int p = 0; p < 2; ++p) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) _exit(std::min(work(p), 255));
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "a process read a wrong or corrupt entry";
  }
  ConformalMapCache after({folder, 6 * 500000});
  const std::optional<CachedConformalMap> back = after.load("shared", 20000);
  ASSERT_TRUE(back);  // the last store of either process
  EXPECT_EQ(back->sphere, shared.sphere);
  for (const auto& e : fs::directory_iterator(folder))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "a temporary file was left";
}

TEST(ConformalMapCache, LivesInTheXdgCacheFolder) {
  const char* savedXdg = std::getenv("XDG_CACHE_HOME");
  const std::string saved = savedXdg ? savedXdg : "";
  setenv("XDG_CACHE_HOME", "/some/where", 1);
  EXPECT_EQ(defaultConformalMapCacheFolder(), fs::path("/some/where/morphosphere/conformal-maps"));
  setenv("XDG_CACHE_HOME", "relative/path", 1);  // the XDG spec: relative paths are ignored
  EXPECT_EQ(defaultConformalMapCacheFolder(), fs::path(std::getenv("HOME")) / ".cache/morphosphere/conformal-maps");
  if (savedXdg) setenv("XDG_CACHE_HOME", saved.c_str(), 1);
  else unsetenv("XDG_CACHE_HOME");
}

}  // namespace
}  // namespace ms
