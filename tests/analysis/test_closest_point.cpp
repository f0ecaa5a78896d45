#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "analysis_test_shapes.h"
#include "core/analysis/surface_distance.h"
#include "core/common/errors.h"
#include "core/mesh/closest_point_on_triangle.h"

namespace ms {
namespace {

// Reference: projection onto the plane when it falls inside (barycentric coordinates from areas),
// otherwise the nearest of the three clamped edge projections. Independent of the Voronoi-region code.
Vec3 referenceClosest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const Vec3 q = p - n * ((p - a).dot(n) / n.squaredNorm());
  const double u = (c - b).cross(q - b).dot(n);
  const double v = (a - c).cross(q - c).dot(n);
  const double w = (b - a).cross(q - a).dot(n);
  if (u >= 0.0 && v >= 0.0 && w >= 0.0) return q;
  auto segment = [&p](const Vec3& s, const Vec3& e) {
    const double t = std::clamp((p - s).dot(e - s) / (e - s).squaredNorm(), 0.0, 1.0);
    return Vec3(s + t * (e - s));
  };
  Vec3 best = segment(a, b);
  for (const Vec3& candidate : {segment(b, c), segment(c, a)})
    if ((candidate - p).norm() < (best - p).norm()) best = candidate;
  return best;
}

Vec3 nearestPoint(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 w = closestPointOnTriangle(p, a, b, c);
  return w[0] * a + w[1] * b + w[2] * c;
}

TEST(PointTriangleDistance, MatchesAnIndependentReferenceInEveryRegion) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 a = test::randomVector(rng, 1.0);
    const Vec3 b = test::randomVector(rng, 1.0);
    const Vec3 c = test::randomVector(rng, 1.0);
    const Vec3 p = test::randomVector(rng, 2.0);
    const Vec3 mine = nearestPoint(p, a, b, c);
    const Vec3 reference = referenceClosest(p, a, b, c);
    EXPECT_NEAR((mine - p).norm(), (reference - p).norm(), 1e-12);
  }
}

TEST(PointTriangleDistance, CornersAreReturnedExactlyAndDegenerateTrianglesWork) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_EQ(closestPointOnTriangle(b, a, b, c), Vec3(0, 1, 0));
  EXPECT_EQ(closestPointOnTriangle(Vec3(-1, -1, 5), a, b, c), Vec3(1, 0, 0));
  EXPECT_NEAR((nearestPoint(Vec3(0.25, 0.25, 3.0), a, b, c) - Vec3(0.25, 0.25, 0.0)).norm(), 0.0, 1e-15);
  // Collinear corners: nearest point of the segment.
  EXPECT_NEAR((nearestPoint(Vec3(0.5, 1.0, 0.0), a, b, Vec3(2, 0, 0)) - Vec3(0.5, 0, 0)).norm(), 0.0, 1e-15);
}

TEST(SurfaceDistance, VerticesOfTheTargetAreAtZeroAndAScaledSphereAtItsRadiusGap) {
  const TriangleMesh sphere = makeIcosphere(3);
  const std::vector<double> own = distancesToSurface(sphere.vertices, sphere.vertices, sphere.triangles);
  EXPECT_EQ(*std::max_element(own.begin(), own.end()), 0.0);
  // Vertices of the sphere scaled by 2 lie exactly 1 from the polyhedron inscribed in the unit sphere:
  // at least 1 because it lies inside the unit ball, at most 1 because that is the distance to p.
  std::vector<Vec3> outer;
  for (const Vec3& p : sphere.vertices) outer.push_back(2.0 * p);
  const DistanceStatistics stats = summarizeDistances(distancesToSurface(outer, sphere.vertices, sphere.triangles));
  EXPECT_EQ(stats.count, sphere.vertexCount());
  EXPECT_NEAR(stats.mean, 1.0, 1e-12);
  EXPECT_NEAR(stats.max, 1.0, 1e-12);
  EXPECT_NEAR(stats.percentile95, 1.0, 1e-12);
  const std::vector<double> gaps = distancesToSurface(outer, sphere.vertices, sphere.triangles);
  EXPECT_NEAR(*std::min_element(gaps.begin(), gaps.end()), 1.0, 1e-12);
}

TEST(SurfaceDistance, SummaryUsesNearestRankPercentile) {
  std::vector<double> d;
  for (int k = 1; k <= 100; ++k) d.push_back(static_cast<double>(101 - k));  // 100 .. 1
  const DistanceStatistics stats = summarizeDistances(d);
  EXPECT_EQ(stats.percentile95, 95.0);
  EXPECT_EQ(stats.max, 100.0);
  EXPECT_DOUBLE_EQ(stats.mean, 50.5);
  EXPECT_THROW(summarizeDistances({}), InvalidInputError);
}

}  // namespace
}  // namespace ms
