#include "core/topology/topology_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/common/errors.h"
#include "tests/topology/expect_matches_naive.h"
#include "tests/topology/naive_topology.h"
#include "tests/topology/test_meshes.h"

namespace ms {
namespace {

using testing::icosphere;

// b's vertex vb is identified with a's vertex va (b's copy removed): a pinch point.
TriangleMesh glueAtVertex(const TriangleMesh& a, int va, const TriangleMesh& b, int vb) {
  TriangleMesh m = a;
  std::vector<int> index(b.vertices.size());
  for (int v = 0; v < b.vertexCount(); ++v) {
    if (v == vb) {
      index[v] = va;
      continue;
    }
    index[v] = m.vertexCount();
    m.vertices.push_back(b.vertices[v]);
  }
  for (const Triangle& t : b.triangles) m.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
  return m;
}

TriangleMesh moebiusStrip(int n = 10) {
  TriangleMesh m;
  for (int i = 0; i < n; ++i) {
    const double u = 2.0 * M_PI * i / n;
    const Vec3 center(2 * std::cos(u), 2 * std::sin(u), 0);
    const Vec3 along(std::cos(u / 2) * std::cos(u), std::cos(u / 2) * std::sin(u), std::sin(u / 2));
    m.vertices.push_back(center - 0.5 * along);  // 2i: bottom
    m.vertices.push_back(center + 0.5 * along);  // 2i + 1: top
  }
  for (int i = 0; i < n; ++i) {
    const bool last = i == n - 1;
    const int a = 2 * i, d = 2 * i + 1;
    const int b = last ? 1 : 2 * (i + 1), c = last ? 0 : 2 * (i + 1) + 1;  // the half twist
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  }
  return m;
}

bool hasProblem(const TopologyReport& r, const std::string& sentence) {
  return std::find(r.problems.begin(), r.problems.end(), sentence) != r.problems.end();
}

std::string joined(const TopologyReport& r) {
  std::string s;
  for (const std::string& p : r.problems) s += p + "\n";
  return s;
}

TEST(TopologyCheck, IcosphereIsAValidGenus0Surface) {
  const TriangleMesh mesh = icosphere(3);
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.vertices, 642);
  EXPECT_EQ(r.faces, 1280);
  EXPECT_EQ(r.edges, 1920);
  EXPECT_EQ(r.boundaryEdges, 0);
  EXPECT_EQ(r.boundaryLoops, 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.eulerCharacteristic, 2);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 0);
  EXPECT_TRUE(r.consistentlyOriented);
  EXPECT_TRUE(r.outwardOriented);
  EXPECT_TRUE(r.orientable);
  EXPECT_TRUE(r.validGenus0) << joined(r);
  EXPECT_TRUE(r.problems.empty()) << joined(r);
  // Inscribed polyhedron: slightly less than the sphere's area and volume.
  EXPECT_LT(r.area, 4 * M_PI);
  EXPECT_GT(r.area, 0.99 * 4 * M_PI);
  EXPECT_LT(r.signedVolume, 4 * M_PI / 3);
  EXPECT_GT(r.signedVolume, 0.98 * 4 * M_PI / 3);
  EXPECT_NEAR(r.bounds.max.x(), 1.0, 1e-12);
  EXPECT_NEAR(r.bounds.min.z(), -1.0, 1e-12);
  ASSERT_EQ(r.componentDetails.size(), 1u);
  EXPECT_TRUE(r.componentDetails[0].closed);
  EXPECT_TRUE(r.componentDetails[0].manifold);
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, TorusHasGenusOne) {
  const TriangleMesh mesh = testing::torus();
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.eulerCharacteristic, 0);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 1);
  EXPECT_TRUE(r.consistentlyOriented);
  EXPECT_TRUE(r.outwardOriented);
  EXPECT_FALSE(r.validGenus0);
  EXPECT_EQ(r.problems, std::vector<std::string>{"genus 1: the surface has 1 handle; MorphoSphere needs genus 0."});
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, DoubleTorusHasGenusTwo) {
  const TriangleMesh mesh = testing::connectedSum(testing::torus(), 0, testing::torus(24, 12, 2.0, 0.6, Vec3(6, 0, 0)), 0);
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.boundaryEdges, 0);
  EXPECT_EQ(r.nonManifoldEdges + r.nonManifoldVertices, 0);
  EXPECT_TRUE(r.consistentlyOriented);
  EXPECT_EQ(r.eulerCharacteristic, -2);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 2);
  EXPECT_TRUE(hasProblem(r, "genus 2: the surface has 2 handles; MorphoSphere needs genus 0.")) << joined(r);
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, TwoDisjointSpheresAreTwoComponents) {
  const TriangleMesh mesh = testing::disjointUnion(icosphere(3), icosphere(2, 1.0, Vec3(5, 0, 0)));
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.eulerCharacteristic, 4);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 0);  // the sum over the closed components
  ASSERT_EQ(r.componentDetails.size(), 2u);
  EXPECT_EQ(r.componentDetails[0].faces, 1280);
  EXPECT_EQ(r.componentDetails[1].faces, 320);
  EXPECT_EQ(r.componentDetails[1].firstFace, 1280);
  EXPECT_EQ(r.componentDetails[1].eulerCharacteristic, 2);
  EXPECT_EQ(r.problems, std::vector<std::string>{
                            "2 connected components (largest has 1,280 of 1,600 faces); an analysable surface has one."});
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, OpenCylinderHasTwoBoundaryLoops) {
  const TriangleMesh mesh = testing::openCylinder(16, 4);
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.boundaryEdges, 32);
  EXPECT_EQ(r.boundaryLoops, 2);
  EXPECT_EQ(r.eulerCharacteristic, 0);
  EXPECT_FALSE(r.genus.has_value());
  EXPECT_TRUE(r.consistentlyOriented);
  EXPECT_EQ(r.problems, std::vector<std::string>{"32 boundary edges in 2 holes: the surface is not closed."});
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, SpheresTouchingAtAVertexMakeANonManifoldVertex) {
  const TriangleMesh mesh = glueAtVertex(icosphere(2), 0, icosphere(2, 1.0, Vec3(2, 0, 0)), 3);
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.nonManifoldVertices, 1);
  EXPECT_EQ(r.nonManifoldEdges, 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.boundaryEdges, 0);
  EXPECT_EQ(r.unreferencedVertices, 0);
  EXPECT_EQ(r.eulerCharacteristic, 3);
  EXPECT_FALSE(r.genus.has_value());
  EXPECT_FALSE(r.componentDetails[0].manifold);
  EXPECT_TRUE(hasProblem(r, "1 non-manifold vertex where separate fans of faces touch: the surface is pinched there."))
      << joined(r);
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, FlatBowtieHasOneNonManifoldVertex) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 3, 4}};
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.nonManifoldVertices, 1);
  EXPECT_EQ(r.boundaryEdges, 6);
  EXPECT_EQ(r.components, 1);
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, ThreeFacesOnOneEdgeMakeANonManifoldEdge) {
  TriangleMesh mesh = icosphere(2);
  const Triangle f = mesh.triangles[0];
  mesh.vertices.push_back(Vec3(0, 0, 3));
  mesh.triangles.push_back({f[1], f[0], mesh.vertexCount() - 1});
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.nonManifoldEdges, 1);
  EXPECT_EQ(r.nonManifoldVertices, 0);
  EXPECT_EQ(r.boundaryEdges, 2);
  EXPECT_EQ(r.boundaryLoops, 1);
  EXPECT_FALSE(r.genus.has_value());
  EXPECT_TRUE(hasProblem(r, "1 non-manifold edge (shared by more than two faces): the surface is not a manifold."))
      << joined(r);
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, InvertedSphereIsConsistentButNotOutward) {
  const TriangleMesh mesh = testing::flippedAll(icosphere(3));
  const TopologyReport r = checkTopology(mesh);
  EXPECT_TRUE(r.consistentlyOriented);
  EXPECT_EQ(r.facesAgainstNeighbours, 0);
  EXPECT_FALSE(r.outwardOriented);
  EXPECT_LT(r.signedVolume, 0.0);
  EXPECT_FALSE(r.validGenus0);
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].rfind("the faces point inward (signed volume -4.", 0), 0u) << r.problems[0];
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, OneFlippedFaceIsInconsistent) {
  for (int flipped : {0, 17}) {  // also the face where the search starts
    TriangleMesh mesh = icosphere(3);
    testing::flipFace(mesh, flipped);
    const TopologyReport r = checkTopology(mesh);
    EXPECT_FALSE(r.consistentlyOriented);
    EXPECT_TRUE(r.orientable);
    EXPECT_EQ(r.inconsistentEdges, 3);
    EXPECT_EQ(r.facesAgainstNeighbours, 1);
    EXPECT_EQ(r.problems,
              std::vector<std::string>{"1 face is oriented against its neighbours (3 edges are run in the same direction "
                                       "by both of their faces); 'repair --orient' makes the orientation consistent."});
    expectMatchesNaive(mesh);
  }
}

TEST(TopologyCheck, MoebiusStripIsNotOrientable) {
  const TriangleMesh mesh = moebiusStrip();
  const TopologyReport r = checkTopology(mesh);
  EXPECT_FALSE(r.orientable);
  EXPECT_FALSE(r.consistentlyOriented);
  EXPECT_EQ(r.boundaryLoops, 1);
  EXPECT_EQ(r.eulerCharacteristic, 0);
  EXPECT_FALSE(r.genus.has_value());
  EXPECT_TRUE(hasProblem(
      r, "the surface is not orientable (like a Moebius strip): it has no consistent inside and outside."))
      << joined(r);
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, DuplicateFaceInAnyOrderIsFound) {
  TriangleMesh mesh = icosphere(2);
  const Triangle f = mesh.triangles[7];
  mesh.triangles.push_back({f[2], f[1], f[0]});
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.duplicateFaces, 1);
  EXPECT_EQ(r.nonManifoldEdges, 3);
  EXPECT_TRUE(hasProblem(r, "1 duplicate face (the same three vertices as an earlier face).")) << joined(r);
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, FaceWithARepeatedVertexIsDegenerateAndLeftOutOfTheTopology) {
  TriangleMesh mesh = icosphere(2);
  mesh.triangles.push_back({5, 5, 9});
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.faces, 321);
  EXPECT_EQ(r.degenerateFaces, 1);
  EXPECT_EQ(r.edges, 480);
  EXPECT_EQ(r.eulerCharacteristic, 2);
  EXPECT_EQ(r.problems, std::vector<std::string>{"1 degenerate face (zero area or a repeated vertex)."});
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, ZeroAreaFacesAreDegenerate) {
  TriangleMesh mesh = icosphere(2);
  const int a = mesh.triangles[0][0], b = mesh.triangles[0][1];
  mesh.vertices[a] = mesh.vertices[b];  // collapses edge ab geometrically
  int facesOnEdge = 0;
  for (const Triangle& t : mesh.triangles) {
    const bool hasA = std::find(t.begin(), t.end(), a) != t.end(), hasB = std::find(t.begin(), t.end(), b) != t.end();
    facesOnEdge += hasA && hasB ? 1 : 0;
  }
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(facesOnEdge, 2);
  EXPECT_EQ(r.degenerateFaces, facesOnEdge);
  EXPECT_EQ(*r.genus, 0);
  EXPECT_FALSE(r.validGenus0);
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, UnreferencedVertexIsReported) {
  TriangleMesh mesh = icosphere(2);
  mesh.vertices.push_back(Vec3(9, 9, 9));
  const TopologyReport r = checkTopology(mesh);
  EXPECT_EQ(r.vertices, 163);
  EXPECT_EQ(r.unreferencedVertices, 1);
  EXPECT_EQ(r.eulerCharacteristic, 2);  // over the referenced vertices
  EXPECT_EQ(r.problems, std::vector<std::string>{"1 unreferenced vertex (used by no face)."});
  expectMatchesNaive(mesh);
}

TEST(TopologyCheck, EmptyMeshIsNotValid) {
  const TopologyReport r = checkTopology(TriangleMesh{});
  EXPECT_FALSE(r.validGenus0);
  EXPECT_EQ(r.problems, std::vector<std::string>{"the mesh has no faces."});
  EXPECT_FALSE(r.genus.has_value());
}

TEST(TopologyCheck, OutOfRangeIndexIsAnInvalidInputError) {
  TriangleMesh mesh = icosphere(1);
  mesh.triangles[4][2] = 1000;
  EXPECT_THROW(checkTopology(mesh), InvalidInputError);
}

TEST(TopologyCheck, CountsDoNotDependOnFaceOrder) {
  TriangleMesh mesh = testing::disjointUnion(testing::torus(), testing::openCylinder());
  testing::flipFace(mesh, 3);
  const TopologyReport before = checkTopology(mesh);
  std::reverse(mesh.triangles.begin(), mesh.triangles.end());
  const TopologyReport after = checkTopology(mesh);
  EXPECT_EQ(before.edges, after.edges);
  EXPECT_EQ(before.boundaryLoops, after.boundaryLoops);
  EXPECT_EQ(before.components, after.components);
  EXPECT_EQ(before.genus, after.genus);
  EXPECT_EQ(before.facesAgainstNeighbours, after.facesAgainstNeighbours);
  EXPECT_EQ(before.inconsistentEdges, after.inconsistentEdges);
  // And a second run gives the same bits.
  const TopologyReport again = checkTopology(mesh);
  EXPECT_EQ(after.problems, again.problems);
  EXPECT_EQ(after.area, again.area);
  EXPECT_EQ(after.signedVolume, again.signedVolume);
}

TEST(TopologyCheck, CancellationStopsTheCheck) {
  std::atomic<bool> cancel{true};
  EXPECT_THROW(checkTopology(icosphere(2), {}, Progress(nullptr, &cancel)), CancelledError);
}

}  // namespace
}  // namespace ms
