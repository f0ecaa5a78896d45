// The one fold test: orientation of flat triangles on the unit sphere, down to tiny triangles.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/mesh/icosphere.h"
#include "core/mesh/sphere_folds.h"

namespace ms {
namespace {

TEST(SphereFolds, AnIcosphereHasNoFoldAndReversingOneTriangleMakesExactlyOne) {
  TriangleMesh sphere = makeIcosphere(3);
  EXPECT_EQ(countSphericalFolds(sphere.triangles, sphere.vertices), 0);
  std::swap(sphere.triangles[7][1], sphere.triangles[7][2]);
  EXPECT_EQ(countSphericalFolds(sphere.triangles, sphere.vertices), 1);
}

// Triangles of edge length 1e-9 down to 1e-14 around a point with no zero coordinate: the sign
// follows the winding at every size (det(a, b, c) from the full-size corners does not: its
// rounding, ~1e-16, exceeds the volume, ~edge^2).
TEST(SphereFolds, TheSignIsRightForTinyTriangles) {
  const Vec3 centre = Vec3(0.3, -0.5, 0.81).normalized();
  const Vec3 u = centre.unitOrthogonal(), v = centre.cross(u);
  for (double size : {1e-9, 1e-11, 1e-12, 1e-13, 1e-14}) {
    const Vec3 a = (centre).normalized(), b = (centre + size * u).normalized(), c = (centre + size * v).normalized();
    ASSERT_NE(a, b);
    ASSERT_NE(a, c);
    EXPECT_FALSE(isFoldedOnSphere(a, b, c)) << size;
    EXPECT_TRUE(isFoldedOnSphere(a, c, b)) << size;
    EXPECT_GT(signedDoubleAreaOnSphere(a, b, c), 0.0) << size;
  }
}

TEST(SphereFolds, TheFoldReportComparesSignedAreasBeforeAndAfter) {
  const TriangleMesh grid = makeIcosphere(2);
  std::vector<Vec3> after = grid.vertices;
  const Triangle& t = grid.triangles[5];
  // Move one corner across the opposite edge: its triangle turns over.
  const Vec3 mid = (after[t[1]] + after[t[2]]).normalized();
  after[t[0]] = (mid + 0.3 * (mid - after[t[0]])).normalized();
  const SphereFoldReport folds = measureSphereFolds(grid.triangles, grid.vertices, after);
  EXPECT_GE(folds.foldedTriangles, 1);
  EXPECT_LT(folds.minAreaRatio, 0.0);
  EXPECT_EQ(folds.nonPositiveBefore, 0);
  const SphereFoldReport same = measureSphereFolds(grid.triangles, grid.vertices, grid.vertices);
  EXPECT_EQ(same.foldedTriangles, 0);
  EXPECT_EQ(same.minAreaRatio, 1.0);
}

}  // namespace
}  // namespace ms
