// Closest points: analytic cases on one triangle, BVH against brute force, projection reports.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "core/common/errors.h"
#include "core/landmarks/closest_point.h"
#include "core/landmarks/landmark_projection.h"
#include "core/mesh/icosphere.h"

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

TEST(TriangleBvh, MatchesBruteForceExactly) {
  ms::TriangleMesh mesh = ms::makeIcosphere(4);
  for (Vec3& v : mesh.vertices) v = Vec3(3.0 * v.x(), 2.0 * v.y(), 1.0 * v.z() + 0.3 * v.x() * v.x());
  const ms::TriangleBvh tree(mesh);
  TestRandom random{11};
  for (int q = 0; q < 300; ++q) {
    const Vec3 query(random.uniform(-5, 5), random.uniform(-4, 4), random.uniform(-3, 3));
    double bruteBest = std::numeric_limits<double>::infinity();
    int bruteTriangle = -1;
    for (int t = 0; t < mesh.triangleCount(); ++t) {
      const ms::Triangle& tri = mesh.triangles[t];
      const Eigen::Vector3d w =
          ms::closestPointOnTriangle(query, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
      const double d2 = (w[0] * mesh.vertices[tri[0]] + w[1] * mesh.vertices[tri[1]] + w[2] * mesh.vertices[tri[2]] -
                         query).squaredNorm();
      if (d2 < bruteBest) {
        bruteBest = d2;
        bruteTriangle = t;
      }
    }
    const ms::ClosestPointResult result = tree.closest(query);
    ASSERT_EQ(result.surface.triangle, bruteTriangle) << "query " << q;
    ASSERT_NEAR(result.distance * result.distance, bruteBest, 1e-12 * (1 + bruteBest));
    ASSERT_TRUE(ms::isValidSurfacePoint(mesh, result.surface));
    ASSERT_EQ(result.position, ms::evaluateSurfacePoint(mesh, result.surface));
  }
}

TEST(TriangleBvh, PointsOnTheSurfaceHaveZeroDistanceAndAreNotSnapped) {
  const ms::TriangleMesh mesh = ms::makeIcosphere(3);
  const ms::TriangleBvh tree(mesh);
  for (int t = 0; t < mesh.triangleCount(); t += 17) {
    const ms::SurfacePoint inside{t, Eigen::Vector3d(0.2, 0.3, 0.5)};
    const Vec3 p = ms::evaluateSurfacePoint(mesh, inside);
    const ms::ClosestPointResult result = tree.closest(p);
    EXPECT_EQ(result.surface.triangle, t);
    EXPECT_NEAR((result.surface.barycentric - inside.barycentric).norm(), 0.0, 1e-9);
    EXPECT_LT(result.distance, 1e-14);
  }
}

TEST(TriangleBvh, RejectsEmptyMeshes) {
  EXPECT_THROW(ms::TriangleBvh(ms::TriangleMesh{}), ms::InvalidInputError);
  ms::TriangleMesh broken;
  broken.vertices = {Vec3::Zero()};
  broken.triangles = {{0, 1, 2}};
  EXPECT_THROW(ms::TriangleBvh{broken}, ms::InvalidInputError);
}

TEST(ProjectLandmarks, ReportsDistancesWarningsAndMissing) {
  ms::TriangleMesh mesh = ms::makeIcosphere(4);
  for (Vec3& v : mesh.vertices) v *= 50.0;  // bounding-box diagonal 100 * sqrt(3)
  const double diagonal = ms::boundingBox(mesh).diagonal();
  const ms::LandmarkTemplate names{{"on_surface", "slightly_off", "far_off", "absent", "marked_missing"}};
  const Vec3 onSurface = ms::evaluateSurfacePoint(mesh, ms::SurfacePoint{5, Eigen::Vector3d(0.1, 0.1, 0.8)});
  const Vec3 vertex = mesh.vertices[7];
  ms::LandmarkList list = {{"far_off", vertex * 1.2},  // 10 units outside: 5.8% of the diagonal
                           {"on_surface", onSurface},
                           {"slightly_off", vertex * 1.001},
                           {"marked_missing", std::nullopt}};
  const ms::LandmarkProjectionResult result = ms::projectLandmarks(mesh, list, names);
  ASSERT_EQ(result.landmarks.size(), 5);
  ASSERT_EQ(result.reports.size(), 5u);
  EXPECT_LT(result.reports[0].distance, 1e-12);
  EXPECT_EQ(result.landmarks.entries[0]->surface.triangle, 5);
  EXPECT_NEAR(result.reports[1].distance, 0.05, 1e-9);
  EXPECT_FALSE(result.reports[1].warning);
  EXPECT_NEAR(result.reports[2].distance, 10.0, 1e-9);
  EXPECT_NEAR(result.reports[2].relativeDistance, 10.0 / diagonal, 1e-12);
  EXPECT_TRUE(result.reports[2].warning);
  EXPECT_TRUE(result.reports[3].missing);
  EXPECT_TRUE(result.reports[4].missing);
  EXPECT_FALSE(result.landmarks.entries[3].has_value());
  EXPECT_FALSE(result.landmarks.entries[4].has_value());
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_NE(result.warnings[0].find("far_off"), std::string::npos);
  EXPECT_NEAR(result.maxDistance, 10.0, 1e-9);
  for (const auto& entry : result.landmarks.entries) {
    if (entry) {
      EXPECT_EQ(entry->position, ms::evaluateSurfacePoint(mesh, entry->surface));
    }
  }

  ms::ProjectLandmarksOptions strict;
  strict.warnRelativeDistance = 1e-4;
  EXPECT_EQ(ms::projectLandmarks(mesh, list, names, strict).warnings.size(), 2u);
}

TEST(ProjectLandmarks, UnknownAndDuplicateNamesAreNamedInTheError) {
  const ms::TriangleMesh mesh = ms::makeIcosphere(1);
  const ms::LandmarkTemplate names{{"a", "b"}};
  try {
    ms::projectLandmarks(mesh, {{"a", Vec3::Zero()}, {"zygion", Vec3::Zero()}, {"a", Vec3::Zero()}}, names, {},
                         "specimen S1");
    FAIL() << "expected InvalidInputError";
  } catch (const ms::InvalidInputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("specimen S1"), std::string::npos);
    EXPECT_NE(message.find("'zygion'"), std::string::npos);
    EXPECT_NE(message.find("'a' given more than once"), std::string::npos);
  }
}

TEST(LandmarkTemplate, ValidationNamesEveryProblem) {
  EXPECT_NO_THROW(ms::validateLandmarkTemplate(ms::LandmarkTemplate{{"a", "b"}}));
  try {
    ms::validateLandmarkTemplate(ms::LandmarkTemplate{{"a", "", "b", "a"}}, "project.json");
    FAIL();
  } catch (const ms::InvalidInputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("project.json"), std::string::npos);
    EXPECT_NE(message.find("landmark 2 has an empty name"), std::string::npos);
    EXPECT_NE(message.find("'a' appears more than once"), std::string::npos);
  }
  EXPECT_EQ(ms::LandmarkTemplate({{"x", "y"}}).indexOf("y"), 1);
  EXPECT_EQ(ms::LandmarkTemplate({{"x", "y"}}).indexOf("z"), -1);
}

}  // namespace
