// The closest-point primitive: analytic cases on one triangle, and no sampled point of the triangle closer.
#include <gtest/gtest.h>

#include <cstdint>

#include "core/mesh/closest_point_on_triangle.h"

namespace {

using ms::Vec3;

// Small deterministic generator for test points (splitmix64).
struct TestRandom {
  std::uint64_t state;
  double uniform(double lo, double hi) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

const Vec3 kA(0, 0, 0), kB(2, 0, 0), kC(0, 2, 0);

Vec3 at(const Eigen::Vector3d& w) { return w[0] * kA + w[1] * kB + w[2] * kC; }

TEST(ClosestPointOnTriangle, AnalyticRegions) {
  // Above the interior: orthogonal projection.
  Eigen::Vector3d w = ms::closestPointOnTriangle(Vec3(0.5, 0.5, 3.0), kA, kB, kC);
  EXPECT_NEAR((at(w) - Vec3(0.5, 0.5, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(w.sum(), 1.0, 1e-15);
  // Beyond corner B.
  w = ms::closestPointOnTriangle(Vec3(5, -1, 1), kA, kB, kC);
  EXPECT_EQ(w, Eigen::Vector3d(0, 1, 0));
  // Outside edge AB: projection onto the edge.
  w = ms::closestPointOnTriangle(Vec3(1.25, -4, 0), kA, kB, kC);
  EXPECT_NEAR((at(w) - Vec3(1.25, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(w[2], 0.0);
  // Outside the hypotenuse BC.
  w = ms::closestPointOnTriangle(Vec3(2, 2, 0), kA, kB, kC);
  EXPECT_NEAR((at(w) - Vec3(1, 1, 0)).norm(), 0.0, 1e-15);
  // Degenerate (collinear) triangle: still the closest point of its segments.
  w = ms::closestPointOnTriangle(Vec3(1, 1, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0));
  EXPECT_NEAR((w[0] * Vec3(0, 0, 0) + w[1] * Vec3(1, 0, 0) + w[2] * Vec3(2, 0, 0) - Vec3(1, 0, 0)).norm(), 0.0, 1e-15);
}

TEST(ClosestPointOnTriangle, NoSampledPointOfTheTriangleIsCloser) {
  TestRandom random{7};
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    const Vec3 b(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    const Vec3 c(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    const Vec3 p(random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-2, 2));
    const Eigen::Vector3d w = ms::closestPointOnTriangle(p, a, b, c);
    ASSERT_GE(w.minCoeff(), -1e-12);
    ASSERT_NEAR(w.sum(), 1.0, 1e-12);
    const double best = (w[0] * a + w[1] * b + w[2] * c - p).norm();
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; i + j <= 40; ++j) {
        const double u = i / 40.0, v = j / 40.0;
        ASSERT_LE(best, ((1 - u - v) * a + u * b + v * c - p).norm() + 1e-12);
      }
  }
}

}  // namespace
