// Bad-input corpus of the topology check (issue 7): hand-made defects that the cases of
// topology_check_test.cpp do not cover yet (non-finite coordinates, coincident vertices with
// separate indices, a sphere pinched onto itself, inconsistent orientation of a patch, genus 3), and
// the genus 1-3 meshes of Debian's libcgal-demo (elk, femur, elephant). Each one gets its specific
// sentence, asserted word for word. Covered elsewhere: one flipped face and an inverted sphere,
// spheres touching at a vertex and a bowtie, three faces on an edge, two components, torus and
// double torus (topology_check_test.cpp).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <unistd.h>

#include "core/io/mesh_io.h"
#include "core/topology/topology_check.h"
#include "tests/topology/expect_matches_naive.h"
#include "tests/topology/test_meshes.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

using testing::icosphere;

std::string joined(const TopologyReport& r) {
  std::string s;
  for (const std::string& p : r.problems) s += p + "\n";
  return s;
}

TEST(BadInputCorpus, NaNCoordinateIsNamedAndNotMistakenForAnInwardSurface) {
  TriangleMesh mesh = icosphere(2);
  mesh.vertices[5].x() = std::numeric_limits<double>::quiet_NaN();
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.nonFiniteVertices, 1);
  EXPECT_FALSE(r.validGenus0);
  EXPECT_EQ(r.problems, std::vector<std::string>{"1 vertex has a coordinate that is not a finite number (NaN or "
                                                 "infinity): the surface has no defined shape there."})
      << joined(r);
  ASSERT_TRUE(r.genus.has_value());  // the connectivity alone is still a sphere
  EXPECT_EQ(*r.genus, 0);
}

TEST(BadInputCorpus, InfiniteCoordinatesAreCounted) {
  TriangleMesh mesh = icosphere(2);
  mesh.vertices[0].y() = std::numeric_limits<double>::infinity();
  mesh.vertices[9].z() = -std::numeric_limits<double>::infinity();
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.nonFiniteVertices, 2);
  EXPECT_EQ(r.problems, std::vector<std::string>{"2 vertices have a coordinate that is not a finite number (NaN or "
                                                 "infinity): the surface has no defined shape there."})
      << joined(r);
}

TEST(BadInputCorpus, FlippedPatchIsInconsistentOrientation) {
  // Every face around vertex 0 (its whole fan) turned over: an inverted cap.
  TriangleMesh mesh = icosphere(2);
  int flipped = 0;
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (t[0] == 0 || t[1] == 0 || t[2] == 0) {
      testing::flipFace(mesh, f);
      ++flipped;
    }
  }
  ASSERT_EQ(flipped, 5);
  const TopologyReport r = checkTopology(mesh);
  EXPECT_FALSE(r.consistentlyOriented);
  EXPECT_EQ(r.facesAgainstNeighbours, 5);
  EXPECT_EQ(r.inconsistentEdges, 5);  // the rim of the cap
  EXPECT_EQ(r.problems,
            std::vector<std::string>{"5 faces are oriented against their neighbours (5 edges are run in the same "
                                     "direction by both of their faces); 'repair --orient' makes the orientation "
                                     "consistent."})
      << joined(r);
  expectMatchesNaive(mesh);
}

TEST(BadInputCorpus, UnweldedCornersAreNamedAsCoincidentVertices) {
  // Every face with its own three corners (how STL stores triangles): 80 separate triangles.
  const TriangleMesh welded = icosphere(1);
  TriangleMesh mesh;
  for (const Triangle& t : welded.triangles) {
    const int first = mesh.vertexCount();
    for (int k = 0; k < 3; ++k) mesh.vertices.push_back(welded.vertices[t[k]]);
    mesh.triangles.push_back({first, first + 1, first + 2});
  }
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.coincidentVertices, 240 - 42);
  EXPECT_EQ(r.components, 80);
  EXPECT_EQ(r.problems,
            (std::vector<std::string>{
                "80 connected components (largest has 1 of 80 faces); an analysable surface has one.",
                "240 boundary edges in 80 holes: the surface is not closed.",
                "198 vertices sit exactly on another vertex with a separate index: the faces around them are not "
                "joined there (an unwelded seam); welding coincident vertices may close the surface."}))
      << joined(r);
  expectMatchesNaive(mesh);
}

TEST(BadInputCorpus, ASeamOfDuplicatedVerticesOpensTheSurface) {
  // Vertex 0 duplicated (same position, new index 162) for two of its five faces: a slit.
  TriangleMesh mesh = icosphere(2);
  mesh.vertices.push_back(mesh.vertices[0]);
  int moved = 0;
  for (Triangle& t : mesh.triangles)
    for (int& v : t)
      if (v == 0 && moved < 2) {
        v = 162;
        ++moved;
      }
  ASSERT_EQ(moved, 2);
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.coincidentVertices, 1);
  EXPECT_GT(r.boundaryEdges, 0);
  EXPECT_FALSE(r.validGenus0);
  EXPECT_NE(joined(r).find("1 vertex sits exactly on another vertex with a separate index"), std::string::npos)
      << joined(r);
  EXPECT_NE(joined(r).find("the surface is not closed."), std::string::npos) << joined(r);
  expectMatchesNaive(mesh);
}

TEST(BadInputCorpus, ASpherePinchedOntoItselfHasANonManifoldVertex) {
  // Two far-apart vertices of one sphere identified: one component, one vertex with two fans.
  TriangleMesh mesh = icosphere(2);
  const int keep = 0, merged = 3;  // (-1, t, 0) and (1, -t, 0): antipodal
  for (Triangle& t : mesh.triangles)
    for (int& v : t)
      if (v == merged) v = keep;
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.nonManifoldVertices, 1);
  EXPECT_EQ(r.unreferencedVertices, 1);
  EXPECT_FALSE(r.genus.has_value());
  EXPECT_EQ(r.problems,
            (std::vector<std::string>{
                "1 non-manifold vertex where separate fans of faces touch: the surface is pinched there.",
                "1 unreferenced vertex (used by no face)."}))
      << joined(r);
  expectMatchesNaive(mesh);
}

TEST(BadInputCorpus, TripleTorusHasGenusThree) {
  const TriangleMesh two = testing::connectedSum(testing::torus(), 0, testing::torus(24, 12, 2.0, 0.6, Vec3(6, 0, 0)), 0);
  const TriangleMesh mesh = testing::connectedSum(two, 100, testing::torus(24, 12, 2.0, 0.6, Vec3(0, 6, 0)), 0);
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.eulerCharacteristic, -4);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 3);
  EXPECT_EQ(r.problems, std::vector<std::string>{"genus 3: the surface has 3 handles; MorphoSphere needs genus 0."})
      << joined(r);
  expectMatchesNaive(mesh);
}

// The CGAL demo meshes, extracted at test time from Debian's libcgal-demo (as
// tests/bench/bench_conformal.cpp does); empty when the package is absent.
constexpr const char* kCgalArchive = "/usr/share/doc/libcgal-demo/data.tar.gz";

// Extracts data/meshes/<name>.off into a temporary folder, reads it and removes the folder;
// nullopt when the archive is absent or cannot be extracted.
std::optional<TriangleMesh> cgalDemoMesh(const std::string& name) {
  if (!fs::exists(kCgalArchive)) return std::nullopt;
  const fs::path folder = fs::temp_directory_path() / ("ms_topology_cgal_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path off = folder / "data" / "meshes" / (name + ".off");
  const std::string command =
      std::string("tar xzf ") + kCgalArchive + " -C '" + folder.string() + "' data/meshes/" + name + ".off";
  std::optional<TriangleMesh> mesh;
  if (std::system(command.c_str()) == 0 && fs::exists(off)) mesh = readOff(off);
  fs::remove_all(folder);
  return mesh;
}

struct CgalCase {
  const char* name;
  int genus;
  const char* problem;
};

class CgalDemoMeshes : public ::testing::TestWithParam<CgalCase> {};

TEST_P(CgalDemoMeshes, HaveTheirGenusAndSayItInOneSentence) {
  const CgalCase& c = GetParam();
  const std::optional<TriangleMesh> demo = cgalDemoMesh(c.name);
  if (!demo)
    GTEST_SKIP() << kCgalArchive << " is absent or unreadable (Debian package libcgal-demo): " << c.name
                 << ".off is not tested.";
  const TriangleMesh& mesh = *demo;
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.boundaryEdges, 0);
  EXPECT_TRUE(r.consistentlyOriented);
  EXPECT_EQ(r.eulerCharacteristic, 2 - 2 * c.genus);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, c.genus);
  EXPECT_FALSE(r.validGenus0);
  EXPECT_EQ(r.problems, std::vector<std::string>{c.problem}) << joined(r);
  expectMatchesNaive(mesh);
}

INSTANTIATE_TEST_SUITE_P(
    GenusOneToThree, CgalDemoMeshes,
    ::testing::Values(CgalCase{"elk", 1, "genus 1: the surface has 1 handle; MorphoSphere needs genus 0."},
                      CgalCase{"femur", 2, "genus 2: the surface has 2 handles; MorphoSphere needs genus 0."},
                      CgalCase{"elephant", 3, "genus 3: the surface has 3 handles; MorphoSphere needs genus 0."}),
    [](const ::testing::TestParamInfo<CgalCase>& caseInfo) { return std::string(caseInfo.param.name); });

}  // namespace
}  // namespace ms
