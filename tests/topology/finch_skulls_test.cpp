// All 100 finch skull STLs (shared data) through the topology check: every classification must
// follow from its counts, and the tally of classes is printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "core/io/mesh_io.h"
#include "core/topology/topology_check.h"
#include "tests/topology/expect_matches_naive.h"

namespace ms {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> finchSkulls() {
  const fs::path folder = fs::path(MORPHOSPHERE_SOURCE_DIR) / ".." / "shared" / "data" / "finch-skulls";
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".stl") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FinchSkulls, EveryClassificationFollowsFromItsCounts) {
  const std::vector<fs::path> files = finchSkulls();
  if (files.empty()) GTEST_SKIP() << "../shared/data/finch-skulls is absent: no real data to check.";
  ASSERT_EQ(files.size(), 100u);
  int valid = 0, handles = 0, multiComponent = 0, other = 0;
  std::vector<std::string> examples;  // the first two of each invalid class, with all their problems
  int examplesOfClass[3] = {0, 0, 0};
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    MeshReadInfo info;
    const TriangleMesh mesh = readMesh(file, &info);
    const TopologyReport r = checkTopology(mesh);
    EXPECT_GT(info.weldedVertices, 0);  // STL corners are welded before topology is known

    const bool explained = r.components == 1 && r.boundaryEdges == 0 && r.nonManifoldEdges == 0 &&
                           r.nonManifoldVertices == 0 && r.consistentlyOriented && r.eulerCharacteristic == 2 &&
                           r.outwardOriented && r.degenerateFaces == 0 && r.duplicateFaces == 0 &&
                           r.unreferencedVertices == 0;
    EXPECT_EQ(r.validGenus0, explained);
    EXPECT_EQ(r.problems.empty(), r.validGenus0);
    int eulerSum = 0;
    for (const ComponentTopology& c : r.componentDetails) {
      eulerSum += c.eulerCharacteristic;
      EXPECT_EQ(c.vertices - c.edges + c.faces, c.eulerCharacteristic);
      if (c.closed && c.manifold && c.orientable) {
        ASSERT_TRUE(c.genus.has_value());
        EXPECT_EQ(2 * *c.genus, 2 - c.eulerCharacteristic);
      } else {
        EXPECT_FALSE(c.genus.has_value());
      }
    }
    EXPECT_EQ(eulerSum, r.eulerCharacteristic);
    EXPECT_EQ(r.eulerCharacteristic, r.vertices - r.unreferencedVertices - r.edges + r.faces);

    int invalidClass = -1;
    if (r.validGenus0) {
      ++valid;
    } else if (r.components == 1 && r.genus && *r.genus > 0) {
      ++handles;
      invalidClass = 0;
    } else if (r.components > 1) {
      ++multiComponent;
      invalidClass = 1;
    } else {
      ++other;
      invalidClass = 2;
    }
    if (invalidClass >= 0 && examplesOfClass[invalidClass]++ < 2) {
      std::string line = file.filename().string() + ":";
      for (const std::string& p : r.problems) line += " [" + p + "]";
      examples.push_back(line);
    }
  }
  std::cout << "finch skulls: " << valid << " valid genus 0, " << handles << " one component with genus > 0, "
            << multiComponent << " several components, " << other << " other\n";
  for (const std::string& e : examples) std::cout << "  " << e << "\n";
  EXPECT_EQ(valid + handles + multiComponent + other, 100);
  EXPECT_GT(valid, 0);
  EXPECT_GT(handles + multiComponent, 0);  // the README promises a mix
}

TEST(FinchSkulls, CountsMatchANaiveComputationOnTheSmallestSkulls) {
  std::vector<fs::path> files = finchSkulls();
  if (files.empty()) GTEST_SKIP() << "../shared/data/finch-skulls is absent: no real data to check.";
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return fs::file_size(a) < fs::file_size(b); });
  files.resize(3);  // O(n^2): the three smallest keep this to seconds
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const TriangleMesh mesh = readMesh(file);
    expectMatchesNaive(mesh);
  }
}

}  // namespace
}  // namespace ms
