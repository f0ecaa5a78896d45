// Folds that the linear FLASH steps leave on the sphere are removed before the refinement.
#include <gtest/gtest.h>

#include "core/conformal/fold_untangling.h"
#include "core/conformal/spherical_conformal_map.h"
#include "conformal_test_meshes.h"
#include "core/mesh/icosphere.h"

namespace ms {
namespace {

TEST(FoldUntangling, CapSliversDoNotFoldTheMap) {
  // Before untangling existed, these maps folded 1, 0, 1, 7 and 8 slivers.
  for (double eps : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    TriangleMesh mesh = makeIcosphere(4);
    const int n = mesh.triangleCount();
    for (int k = 1; k <= 12; ++k) test::insertCapSliver(mesh, (k * n) / 13, eps);
    const SphericalMapResult map = computeSphericalConformalMap(mesh);
    EXPECT_EQ(map.quality.foldedTriangles, 0) << "eps " << eps;
    // Not even nearly degenerate: a later deformation of the sphere cannot flip them.
    EXPECT_EQ(countBadSphericalTriangles(map.sphere.triangles, map.sphere.vertices, 1e-3), 0) << "eps " << eps;
    EXPECT_LT(map.quality.massCentreNorm, 1e-9) << "eps " << eps;
  }
}

TEST(FoldUntangling, MovesAFlippedVertexBackInsideItsRing) {
  TriangleMesh sphere = makeIcosphere(3);
  // Push one vertex past a neighbour, out of its ring: the triangles around it flip.
  const int v = sphere.triangles[17][0], u = sphere.triangles[17][1];
  sphere.vertices[v] = (sphere.vertices[u] + 0.5 * (sphere.vertices[u] - sphere.vertices[v])).normalized();
  const int before = countSphericalFolds(sphere.triangles, sphere.vertices);
  ASSERT_GT(before, 0);
  const FoldUntanglingResult result = untangleSphericalMap(sphere.triangles, sphere.vertices);
  EXPECT_EQ(result.initialFolds, before);
  EXPECT_EQ(result.finalFolds, 0);
  EXPECT_EQ(countSphericalFolds(sphere.triangles, sphere.vertices), 0);
  EXPECT_NEAR(sphere.vertices[v].norm(), 1.0, 1e-15);
}

TEST(FoldUntangling, LeavesAFoldFreeMapAlone) {
  TriangleMesh sphere = makeIcosphere(3);
  const std::vector<Vec3> original = sphere.vertices;
  const FoldUntanglingResult result = untangleSphericalMap(sphere.triangles, sphere.vertices);
  EXPECT_EQ(result.initialFolds, 0);
  EXPECT_EQ(result.movedVertices, 0);
  EXPECT_EQ(sphere.vertices, original);
}

}  // namespace
}  // namespace ms
