// Closest surface points for landmarks: the SurfacePoint adapter, projection reports, templates.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/errors.h"
#include "core/landmarks/closest_point.h"
#include "core/landmarks/landmark_projection.h"
#include "core/mesh/icosphere.h"

namespace {

using ms::Vec3;

// The tree itself is tested against brute force in tests/mesh/triangle_bvh_test.cpp; here only the
// SurfacePoint adapter: the same triangle and weights, the position evaluateSurfacePoint gives.
TEST(ClosestSurfacePoint, IsTheTreeHitAsASurfacePoint) {
  ms::TriangleMesh mesh = ms::makeIcosphere(3);
  for (Vec3& v : mesh.vertices) v = Vec3(3.0 * v.x(), 2.0 * v.y(), v.z());
  const ms::TriangleBvh tree(mesh);
  for (int k = 0; k < 50; ++k) {
    const Vec3 query(std::sin(1.3 * k) * 4.0, std::cos(0.7 * k) * 3.0, std::sin(0.4 * k + 1.0) * 2.0);
    const ms::TriangleHit hit = tree.closest(query);
    const ms::ClosestPointResult result = ms::closestSurfacePoint(tree, query);
    EXPECT_EQ(result.surface.triangle, hit.triangle);
    EXPECT_EQ(result.surface.barycentric, hit.barycentric);
    EXPECT_TRUE(ms::isValidSurfacePoint(mesh, result.surface));
    EXPECT_EQ(result.position, ms::evaluateSurfacePoint(mesh, result.surface));
    EXPECT_EQ(result.distance, (result.position - query).norm());
  }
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
