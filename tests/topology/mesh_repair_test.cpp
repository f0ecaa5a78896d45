#include "core/topology/mesh_repair.h"

#include <gtest/gtest.h>

#include "core/topology/topology_check.h"
#include "tests/topology/test_meshes.h"

namespace ms {
namespace {

using testing::icosphere;

MeshRepairOptions only(bool MeshRepairOptions::*field) {
  MeshRepairOptions options;
  options.*field = true;
  return options;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

TEST(MeshRepair, DropsDegenerateFacesAndTheResultIsValid) {
  TriangleMesh mesh = icosphere(2);
  mesh.triangles.push_back({5, 5, 9});
  const MeshRepairResult result = repairMesh(mesh, only(&MeshRepairOptions::dropDegenerateFaces));
  ASSERT_EQ(result.changes.size(), 1u);
  EXPECT_EQ(result.changes[0].repair, "drop-degenerate");
  EXPECT_EQ(result.changes[0].count, 1);
  EXPECT_EQ(result.changes[0].description, "removed 1 degenerate face (zero area or a repeated vertex).");
  EXPECT_EQ(result.mesh.triangleCount(), 320);
  const TopologyReport r = checkTopology(result.mesh);
  EXPECT_TRUE(r.validGenus0) << joined(r.problems);
}

TEST(MeshRepair, DroppingZeroAreaFacesOpensAHoleAndSaysSo) {
  TriangleMesh mesh = icosphere(2);
  mesh.vertices[mesh.triangles[0][0]] = mesh.vertices[mesh.triangles[0][1]];
  const MeshRepairResult result = repairMesh(mesh, only(&MeshRepairOptions::dropDegenerateFaces));
  EXPECT_EQ(result.changes[0].count, 2);
  const TopologyReport r = checkTopology(result.mesh);
  EXPECT_EQ(r.degenerateFaces, 0);
  EXPECT_EQ(r.boundaryEdges, 4);  // removing is not collapsing: the check of the result tells
  EXPECT_EQ(r.boundaryLoops, 1);
}

TEST(MeshRepair, DropsDuplicateFacesKeepingTheFirst) {
  TriangleMesh mesh = icosphere(2);
  const Triangle f = mesh.triangles[7];
  mesh.triangles.push_back({f[2], f[1], f[0]});
  mesh.triangles.push_back({f[1], f[2], f[0]});
  const MeshRepairResult result = repairMesh(mesh, only(&MeshRepairOptions::dropDuplicateFaces));
  EXPECT_EQ(result.changes[0].count, 2);
  EXPECT_EQ(result.mesh.triangles[7], f);
  EXPECT_EQ(result.originalFace.back(), 319);
  EXPECT_TRUE(checkTopology(result.mesh).validGenus0);
}

TEST(MeshRepair, KeepsTheLargestComponentWithItsVerticesOnly) {
  TriangleMesh mesh = testing::disjointUnion(icosphere(1, 1.0, Vec3(5, 0, 0)), icosphere(3));
  mesh.vertices.push_back(Vec3(7, 7, 7));  // unreferenced: not this repair's business
  const MeshRepairResult result = repairMesh(mesh, only(&MeshRepairOptions::keepLargestComponent));
  ASSERT_EQ(result.changes.size(), 1u);
  EXPECT_EQ(result.changes[0].count, 80);
  EXPECT_EQ(result.changes[0].description,
            "kept the largest of 2 connected components (1,280 of 1,360 faces); removed 80 faces and 42 vertices of "
            "the other 1.");
  EXPECT_EQ(result.mesh.triangleCount(), 1280);
  EXPECT_EQ(result.mesh.vertexCount(), 643);
  EXPECT_EQ(result.originalVertex.front(), 42);
  const TopologyReport r = checkTopology(result.mesh);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.unreferencedVertices, 1);
  // The kept sphere is the input's second one, vertex for vertex.
  for (int v = 0; v < 642; ++v) EXPECT_EQ(result.mesh.vertices[v], mesh.vertices[result.originalVertex[v]]);
}

TEST(MeshRepair, OrientsAnInvertedSphereOutward) {
  const TriangleMesh mesh = testing::flippedAll(icosphere(3));
  const MeshRepairResult result = repairMesh(mesh, only(&MeshRepairOptions::orient));
  ASSERT_EQ(result.changes.size(), 2u);
  EXPECT_EQ(result.changes[0].count, 0);
  EXPECT_EQ(result.changes[1].count, 1280);
  EXPECT_EQ(result.changes[1].description,
            "reversed 1 closed patch (1,280 faces) whose signed volume was negative, so that it points outward.");
  const TopologyReport r = checkTopology(result.mesh);
  EXPECT_TRUE(r.validGenus0) << joined(r.problems);
  EXPECT_DOUBLE_EQ(r.signedVolume, checkTopology(icosphere(3)).signedVolume);
}

TEST(MeshRepair, FlipsOneInconsistentFaceBack) {
  for (int flipped : {0, 100}) {
    TriangleMesh mesh = icosphere(3);
    testing::flipFace(mesh, flipped);
    const MeshRepairResult result = repairMesh(mesh, only(&MeshRepairOptions::orient));
    EXPECT_EQ(result.changes[0].count, 1);
    EXPECT_EQ(result.changes[1].count, 0);
    // Exactly the original triangles come back.
    EXPECT_EQ(result.mesh.triangles, icosphere(3).triangles);
    EXPECT_TRUE(checkTopology(result.mesh).validGenus0);
  }
}

TEST(MeshRepair, OrientsEveryComponentOutward) {
  TriangleMesh mesh = testing::disjointUnion(testing::flippedAll(icosphere(2)), icosphere(2, 1.0, Vec3(4, 0, 0)));
  testing::flipFace(mesh, 400);
  const MeshRepairResult result = repairMesh(mesh, only(&MeshRepairOptions::orient));
  EXPECT_EQ(result.changes[0].count, 1);
  EXPECT_EQ(result.changes[1].count, 320);
  const TopologyReport r = checkTopology(result.mesh);
  EXPECT_TRUE(r.consistentlyOriented);
  EXPECT_TRUE(r.outwardOriented);
  EXPECT_EQ(r.components, 2);
}

TEST(MeshRepair, ReportsANonOrientableSurfaceInsteadOfFixingIt) {
  TriangleMesh mesh;
  const int n = 10;
  for (int i = 0; i < n; ++i) {
    const double u = 2.0 * M_PI * i / n;
    mesh.vertices.push_back(Vec3(2 * std::cos(u), 2 * std::sin(u), -0.5));
    mesh.vertices.push_back(Vec3(2 * std::cos(u), 2 * std::sin(u), 0.5));
  }
  for (int i = 0; i < n; ++i) {
    const bool last = i == n - 1;
    const int a = 2 * i, d = 2 * i + 1, b = last ? 1 : 2 * i + 2, c = last ? 0 : 2 * i + 3;
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
  }
  const MeshRepairResult result = repairMesh(mesh, only(&MeshRepairOptions::orient));
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_EQ(result.warnings[0],
            "a patch of 20 faces is not orientable (like a Moebius strip); its faces were left as they were.");
  EXPECT_EQ(result.mesh.triangles, mesh.triangles);
  EXPECT_FALSE(checkTopology(result.mesh).orientable);
}

TEST(MeshRepair, DropsUnreferencedVerticesAndRenumbers) {
  TriangleMesh mesh = icosphere(2);
  mesh.vertices.insert(mesh.vertices.begin(), Vec3(9, 9, 9));
  for (Triangle& t : mesh.triangles) {
    for (int& v : t) ++v;
  }
  const MeshRepairResult result = repairMesh(mesh, only(&MeshRepairOptions::dropUnreferencedVertices));
  EXPECT_EQ(result.changes[0].description, "removed 1 unreferenced vertex (used by no face).");
  EXPECT_EQ(result.mesh.triangles, icosphere(2).triangles);
  EXPECT_EQ(result.mesh.vertices, icosphere(2).vertices);
  EXPECT_TRUE(checkTopology(result.mesh).validGenus0);
}

TEST(MeshRepair, AllRepairsTogetherFixEverythingButHandles) {
  // A sphere with everything wrong that can be repaired, plus a torus with its handle.
  TriangleMesh mesh = testing::disjointUnion(testing::flippedAll(icosphere(3)), icosphere(1, 0.1, Vec3(3, 0, 0)));
  mesh.triangles.push_back(mesh.triangles[5]);
  mesh.triangles.push_back({2, 2, 7});
  mesh.vertices.push_back(Vec3(8, 8, 8));
  testing::flipFace(mesh, 11);
  const MeshRepairResult result = repairMesh(mesh, MeshRepairOptions::all());
  const TopologyReport r = checkTopology(result.mesh);
  EXPECT_TRUE(r.validGenus0) << joined(r.problems);
  EXPECT_EQ(result.mesh.triangleCount(), 1280);
  EXPECT_EQ(result.mesh.vertexCount(), 642);

  const MeshRepairResult torus = repairMesh(testing::torus(), MeshRepairOptions::all());
  const TopologyReport t = checkTopology(torus.mesh);
  EXPECT_EQ(*t.genus, 1);
  EXPECT_EQ(t.problems, std::vector<std::string>{"genus 1: the surface has 1 handle; MorphoSphere needs genus 0."});
  for (const MeshRepairChange& change : torus.changes) EXPECT_EQ(change.count, 0) << change.description;
}

}  // namespace
}  // namespace ms
