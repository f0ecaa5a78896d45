// findSelfIntersections against CGAL::Polygon_mesh_processing::self_intersections itself on meshes
// a CGAL Surface_mesh can hold, and against known answers on meshes it cannot.
#include "core/topology/self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>

#include <iterator>
#include <set>

#include "core/topology/topology_check.h"
#include "tests/topology/test_meshes.h"

namespace ms {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

// Faces reported by CGAL's own mesh function (face indices equal ours: added in order).
int cgalIntersectingFaces(const TriangleMesh& mesh) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vertices;
  for (const Vec3& v : mesh.vertices) vertices.push_back(sm.add_vertex(Kernel::Point_3(v.x(), v.y(), v.z())));
  for (const Triangle& t : mesh.triangles) {
    const auto f = sm.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]);
    EXPECT_NE(f, SurfaceMesh::null_face()) << "test mesh is not a CGAL polygon mesh";
  }
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(pairs));
  std::set<SurfaceMesh::Face_index> faces;
  for (const auto& p : pairs) {
    faces.insert(p.first);
    faces.insert(p.second);
  }
  return static_cast<int>(faces.size());
}

TEST(SelfIntersections, CleanSphereHasNone) {
  const TriangleMesh mesh = testing::icosphere(3);
  const SelfIntersectionResult r = findSelfIntersections(mesh);
  EXPECT_EQ(r.intersectingFaces, 0);
  EXPECT_EQ(cgalIntersectingFaces(mesh), 0);
}

TEST(SelfIntersections, OverlappingSpheresAgreeWithCgal) {
  const TriangleMesh mesh = testing::disjointUnion(testing::icosphere(3), testing::icosphere(2, 0.8, Vec3(1.1, 0.05, 0.02)));
  const SelfIntersectionResult r = findSelfIntersections(mesh);
  EXPECT_GT(r.intersectingFaces, 20);
  EXPECT_EQ(r.intersectingFaces, cgalIntersectingFaces(mesh));
  const TopologyReport report = checkTopology(mesh, {true});
  ASSERT_TRUE(report.selfIntersectingFaces.has_value());
  EXPECT_EQ(*report.selfIntersectingFaces, r.intersectingFaces);
}

TEST(SelfIntersections, SpindleTorusAgreesWithCgal) {
  // Minor radius above the major one: the tube passes through itself around the axis.
  const TriangleMesh mesh = testing::torus(32, 16, 1.0, 1.3);
  const SelfIntersectionResult r = findSelfIntersections(mesh);
  EXPECT_GT(r.intersectingFaces, 0);
  EXPECT_EQ(r.intersectingFaces, cgalIntersectingFaces(mesh));
}

TEST(SelfIntersections, FaceFoldedOntoItsNeighbourIntersects) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0.3, 1, 0}, {0.6, 0.5, 0}};
  mesh.triangles = {{0, 1, 2}, {1, 0, 3}};  // the second lies on top of the first, across edge 0-1
  EXPECT_EQ(findSelfIntersections(mesh).intersectingFaces, 2);
  EXPECT_EQ(cgalIntersectingFaces(mesh), 2);
  mesh.vertices[3] = Vec3(0.6, -0.5, 0);  // unfolded: a flat quad
  EXPECT_EQ(findSelfIntersections(mesh).intersectingFaces, 0);
}

TEST(SelfIntersections, NonManifoldFinThroughASphereIsFound) {
  // Three faces on an edge: no CGAL halfedge mesh holds this, the soup test still works.
  TriangleMesh mesh = testing::icosphere(2);
  const Triangle f = mesh.triangles[0];
  const Vec3 inward = -(mesh.vertices[f[0]] + mesh.vertices[f[1]]) * 2.0;  // fin through the far side
  mesh.vertices.push_back(inward);
  mesh.triangles.push_back({f[1], f[0], mesh.vertexCount() - 1});
  const SelfIntersectionResult r = findSelfIntersections(mesh);
  EXPECT_GT(r.intersectingFaces, 1);
  EXPECT_EQ(checkTopology(mesh).nonManifoldEdges, 1);
}

TEST(SelfIntersections, DegenerateFacesAreSkippedNotTested) {
  TriangleMesh mesh = testing::icosphere(1);
  mesh.triangles.push_back({0, 0, 1});
  const SelfIntersectionResult r = findSelfIntersections(mesh);
  EXPECT_EQ(r.skippedDegenerateFaces, 1);
  EXPECT_EQ(r.intersectingFaces, 0);
}

}  // namespace
}  // namespace ms
