#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "analysis_test_shapes.h"
#include "core/analysis/group_means.h"
#include "core/analysis/morph.h"
#include "core/analysis/surface_comparison.h"
#include "core/common/errors.h"

namespace ms {
namespace {

TEST(SurfaceComparison, NormalPlusTangentialEqualsTheDisplacement) {
  const TriangleMesh reference = test::ellipsoid(3, 1.3, 1.0, 0.8);
  std::mt19937 rng(6);
  std::vector<Vec3> surface = reference.vertices;
  for (Vec3& p : surface) p += 0.05 * test::randomVector(rng, 1.0);
  const SurfaceComparison c = compareSurfaces(surface, reference.vertices, reference.triangles);
  const std::vector<Vec3> normals = outwardVertexNormals(reference.vertices, reference.triangles);
  for (std::size_t k = 0; k < surface.size(); ++k) {
    const Vec3 d = surface[k] - reference.vertices[k];
    EXPECT_LT((c.normalDisplacement[k] * normals[k] + c.tangentialDisplacement[k] - d).norm(), 1e-15);
    EXPECT_LT(std::abs(c.tangentialDisplacement[k].dot(normals[k])), 1e-15);
    EXPECT_NEAR(normals[k].norm(), 1.0, 1e-15);
  }
}

TEST(SurfaceComparison, AnInflatedSphereMovesOutwardAndGrowsByTwiceTheLogScale) {
  const TriangleMesh sphere = makeIcosphere(3);
  for (double s : {0.5, 1.7, 3.0}) {
    std::vector<Vec3> bigger;
    for (const Vec3& p : sphere.vertices) bigger.push_back(s * p);
    const SurfaceComparison c = compareSurfaces(bigger, sphere.vertices, sphere.triangles);
    for (std::size_t k = 0; k < bigger.size(); ++k) {
      EXPECT_NEAR(c.logAreaRatio[k], 2.0 * std::log(s), 1e-13);
      // Outward normal: growing gives a positive normal part; it is nearly all of |d| = (s − 1)·1.
      EXPECT_GT(c.normalDisplacement[k] * (s - 1.0), 0.0);
      EXPECT_NEAR(c.normalDisplacement[k], s - 1.0, 0.01 * std::abs(s - 1.0));
    }
  }
}

TEST(SurfaceComparison, OneRingAreasSumToThreeTimesTheSurfaceArea) {
  const TriangleMesh mesh = test::ellipsoid(2, 2.0, 1.0, 1.0);
  double sum = 0.0;
  for (double a : oneRingAreas(mesh.vertices, mesh.triangles)) sum += a;
  EXPECT_NEAR(sum, 3.0 * surfaceArea(mesh), 1e-12 * sum);
}

TEST(SurfaceComparison, RefusesDifferentVertexCounts) {
  const TriangleMesh mesh = makeIcosphere(1);
  EXPECT_THROW(compareSurfaces({Vec3::Zero()}, mesh.vertices, mesh.triangles), InvalidInputError);
}

TEST(Morph, EndpointsAreExactAndExtrapolationIsLinear) {
  const TriangleMesh a = test::ellipsoid(2, 1.0, 1.2, 0.9);
  const TriangleMesh b = test::ellipsoid(2, 1.4, 0.8, 1.1);
  EXPECT_EQ(morphPositions(a.vertices, b.vertices, 0.0), a.vertices);
  EXPECT_EQ(morphPositions(a.vertices, b.vertices, 1.0), b.vertices);
  const std::vector<Vec3> half = morphPositions(a.vertices, b.vertices, 0.5);
  const std::vector<Vec3> beyond = morphPositions(a.vertices, b.vertices, 2.0);
  const std::vector<Vec3> before = morphPositions(a.vertices, b.vertices, -1.0);
  for (std::size_t k = 0; k < half.size(); ++k) {
    EXPECT_LT((half[k] - 0.5 * (a.vertices[k] + b.vertices[k])).norm(), 1e-15);
    EXPECT_LT((beyond[k] - (2.0 * b.vertices[k] - a.vertices[k])).norm(), 1e-14);
    EXPECT_LT((before[k] - (2.0 * a.vertices[k] - b.vertices[k])).norm(), 1e-14);
  }
  EXPECT_THROW(morphPositions(a.vertices, {Vec3::Zero()}, 0.5), InvalidInputError);
}

TEST(GroupMeans, GroupsKeepTheOrderOfFirstAppearanceAndMeansSkipMissingLandmarks) {
  const auto groups = groupsInOrder({"pan", "homo", "", "pan", "gorilla", "homo"});
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].group, "pan");
  EXPECT_EQ(groups[0].members, (std::vector<int>{0, 3}));
  EXPECT_EQ(groups[1].group, "homo");
  EXPECT_EQ(groups[1].members, (std::vector<int>{1, 5}));
  EXPECT_EQ(groups[2].group, "gorilla");

  const std::vector<std::vector<Vec3>> shapes = {{Vec3(0, 0, 0)}, {Vec3(2, 4, 6)}, {Vec3(9, 9, 9)}};
  EXPECT_EQ(meanOfMembers(shapes, {0, 1})[0], Vec3(1, 2, 3));
  const std::vector<std::vector<std::optional<Vec3>>> landmarks = {
      {Vec3(1, 1, 1), std::nullopt}, {Vec3(3, 3, 3), std::nullopt}, {std::nullopt, Vec3(5, 5, 5)}};
  const auto mean = meanLandmarksOfMembers(landmarks, {0, 1, 2});
  EXPECT_EQ(*mean[0], Vec3(2, 2, 2));
  EXPECT_EQ(*mean[1], Vec3(5, 5, 5));
  EXPECT_FALSE(meanLandmarksOfMembers(landmarks, {0, 1})[1].has_value());
  EXPECT_THROW(meanOfMembers(shapes, {}), InvalidInputError);
}

}  // namespace
}  // namespace ms
