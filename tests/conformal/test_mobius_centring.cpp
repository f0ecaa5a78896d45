// Möbius zero-mass-centre normalization.
#include <gtest/gtest.h>

#include "core/common/errors.h"
#include "core/conformal/mobius_centring.h"
#include "conformal_test_meshes.h"

namespace ms {
namespace {

// The ball boost phi_c restricted to the sphere, written independently of the library.
Vec3 applyBoost(const Vec3& x, const Vec3& c) {
  const double c2 = c.squaredNorm(), cx = c.dot(x);
  return (((1.0 - c2) * x + 2.0 * (1.0 + cx) * c) / (1.0 + 2.0 * cx + c2)).normalized();
}

TEST(MobiusCentring, ConvergesFromADeliberatelyOffCentreStart) {
  const TriangleMesh sphere = makeIcosphere(4);
  const std::vector<double> areas = vertexAreas(sphere);
  std::vector<Vec3> moved;
  for (const Vec3& v : sphere.vertices) moved.push_back(applyBoost(v, Vec3(0.55, -0.35, 0.6)));
  ASSERT_GT(weightedCentre(moved, areas).norm(), 0.5);
  const MobiusCentringResult result = centreOnSphere(moved, areas);
  EXPECT_TRUE(result.converged);
  EXPECT_GT(result.initialCentreNorm, 0.5);
  EXPECT_LE(result.finalCentreNorm, 1e-10);
  EXPECT_LE(weightedCentre(moved, areas).norm(), 1e-10);
  // The centred configuration of a Möbius orbit is unique up to rotation: we get the symmetric
  // icosphere back, rotated.
  EXPECT_LT(test::rotationResidual(sphere.vertices, moved), 1e-8);
  for (const Vec3& v : moved) EXPECT_NEAR(v.norm(), 1.0, 1e-14);
}

TEST(MobiusCentring, ConvergesQuadraticallyNearTheSolution) {
  const TriangleMesh sphere = makeIcosphere(3);
  const std::vector<double> areas = vertexAreas(sphere);
  std::vector<Vec3> moved;
  for (const Vec3& v : sphere.vertices) moved.push_back(applyBoost(v, Vec3(0.05, 0.02, -0.03)));
  const MobiusCentringResult result = centreOnSphere(moved, areas);
  EXPECT_LE(result.finalCentreNorm, 1e-10);
  EXPECT_LE(result.iterations, 6);
}

TEST(MobiusCentring, AlreadyCentredIsLeftAlone) {
  const TriangleMesh sphere = makeIcosphere(3);
  std::vector<Vec3> copy = sphere.vertices;
  const MobiusCentringResult result = centreOnSphere(copy, vertexAreas(sphere));
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(copy, sphere.vertices);
}

TEST(MobiusCentring, RejectsMismatchedAreas) {
  std::vector<Vec3> points = makeIcosphere(1).vertices;
  EXPECT_THROW(centreOnSphere(points, std::vector<double>(3, 1.0)), InvalidInputError);
}

}  // namespace
}  // namespace ms
