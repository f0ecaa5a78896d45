// Spherical conformal map on synthetic closed surfaces: analytic cases, invariances, refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/common/errors.h"
#include "core/conformal/conformal_refinement.h"
#include "core/conformal/spherical_conformal_map.h"
#include "conformal_test_meshes.h"

namespace ms {
namespace {

void expectOnUnitSphere(const TriangleMesh& sphere) {
  for (const Vec3& v : sphere.vertices) ASSERT_NEAR(v.norm(), 1.0, 1e-12);
}

TEST(SphericalConformalMap, RoundSphereMapsToItselfUpToRotation) {
  const TriangleMesh surface = makeIcosphere(4);
  const SphericalMapResult result = computeSphericalConformalMap(surface);
  expectOnUnitSphere(result.sphere);
  EXPECT_EQ(result.sphere.triangles, surface.triangles);
  EXPECT_LT(test::rotationResidual(surface.vertices, result.sphere.vertices), 1e-3);
  EXPECT_LT(result.quality.angleDistortionMeanDeg, 0.01);
  EXPECT_EQ(result.quality.foldedTriangles, 0);
}

TEST(SphericalConformalMap, EllipsoidHasNoFoldsAndLowDistortion) {
  const TriangleMesh surface = test::ellipsoid(4, 1.0, 0.8, 0.6);
  const SphericalMapResult result = computeSphericalConformalMap(surface);
  expectOnUnitSphere(result.sphere);
  EXPECT_EQ(result.quality.foldedTriangles, 0);
  EXPECT_LT(result.quality.angleDistortionMeanDeg, 0.5);
  EXPECT_LE(result.quality.massCentreNorm, 1e-9);
}

TEST(SphericalConformalMap, BumpySphereHasNoFoldsAndLowDistortion) {
  const TriangleMesh surface = test::bumpySphere(5, 0.15);
  const SphericalMapResult result = computeSphericalConformalMap(surface);
  EXPECT_EQ(result.quality.foldedTriangles, 0);
  EXPECT_LT(result.quality.angleDistortionMeanDeg, 1.0);
  EXPECT_LE(result.quality.massCentreNorm, 1e-9);
}

TEST(SphericalConformalMap, RefinementLowersDistortionBelowPlainFlash) {
  const TriangleMesh surface = test::bumpySphere(4, 0.2);
  SphericalConformalMapOptions flash;
  flash.southPoleFixedFraction = 0.1;
  flash.refinementIterations = 0;
  const SphericalMapResult plain = computeSphericalConformalMap(surface, flash);
  const SphericalMapResult refined = computeSphericalConformalMap(surface);
  EXPECT_EQ(refined.quality.foldedTriangles, 0);
  EXPECT_LT(refined.quality.angleDistortionMeanDeg, plain.quality.angleDistortionMeanDeg);
  EXPECT_LT(sphericalConformalEnergy(surface, refined.sphere.vertices),
            sphericalConformalEnergy(surface, plain.sphere.vertices));
}

TEST(SphericalConformalMap, MassCentreIsTheOriginByIndependentSum) {
  const TriangleMesh surface = test::ellipsoid(3, 1.5, 1.0, 0.7);
  const SphericalMapResult result = computeSphericalConformalMap(surface);
  // Independent computation of sum_v A_v f(v) with A_v a third of the incident triangle areas.
  Vec3 sum = Vec3::Zero();
  double total = 0.0;
  for (const Triangle& t : surface.triangles) {
    const double third = (surface.vertices[t[1]] - surface.vertices[t[0]])
                             .cross(surface.vertices[t[2]] - surface.vertices[t[0]]).norm() / 6.0;
    for (int corner : t) sum += third * result.sphere.vertices[corner];
    total += 3.0 * third;
  }
  EXPECT_LE((sum / total).norm(), 1e-9);
  EXPECT_NEAR(result.quality.massCentreNorm, (sum / total).norm(), 1e-12);
}

TEST(SphericalConformalMap, RotatingTheInputRotatesTheOutput) {
  const TriangleMesh surface = test::bumpySphere(4, 0.12);
  TriangleMesh rotated = surface;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  for (Vec3& v : rotated.vertices) v = r * v;
  const SphericalMapResult a = computeSphericalConformalMap(surface);
  const SphericalMapResult b = computeSphericalConformalMap(rotated);
  EXPECT_LT(test::rotationResidual(a.sphere.vertices, b.sphere.vertices), 1e-6);
  EXPECT_NEAR(a.quality.angleDistortionMeanDeg, b.quality.angleDistortionMeanDeg, 1e-6);
  EXPECT_EQ(a.quality.foldedTriangles, b.quality.foldedTriangles);
}

TEST(SphericalConformalMap, OutputKeepsTheInputOrientation) {
  const TriangleMesh surface = test::ellipsoid(3, 1.0, 1.3, 0.9);
  const SphericalMapResult result = computeSphericalConformalMap(surface);
  for (const Triangle& t : result.sphere.triangles) {
    const Vec3& a = result.sphere.vertices[t[0]];
    ASSERT_GT(a.dot(result.sphere.vertices[t[1]].cross(result.sphere.vertices[t[2]])), 0.0);
  }
}

TEST(SphericalConformalMap, IsDeterministicBitForBit) {
  const TriangleMesh surface = test::bumpySphere(4, 0.15);
  const SphericalMapResult a = computeSphericalConformalMap(surface);
  const SphericalMapResult b = computeSphericalConformalMap(surface);
  ASSERT_EQ(a.sphere.vertices.size(), b.sphere.vertices.size());
  EXPECT_EQ(std::memcmp(a.sphere.vertices.data(), b.sphere.vertices.data(), a.sphere.vertices.size() * sizeof(Vec3)), 0);
}

TEST(SphericalConformalMap, SameBitsWithAnyNumberOfThreads) {
  // Level 5: 20,480 triangles, five chunks of the parallel loops, so the threads really share work.
  const TriangleMesh surface = test::bumpySphere(5, 0.15);
  SphericalConformalMapOptions one, three;
  one.threads = 1;
  three.threads = 3;
  const SphericalMapResult a = computeSphericalConformalMap(surface, one);
  const SphericalMapResult b = computeSphericalConformalMap(surface, three);
  ASSERT_EQ(a.sphere.vertices.size(), b.sphere.vertices.size());
  EXPECT_EQ(std::memcmp(a.sphere.vertices.data(), b.sphere.vertices.data(), a.sphere.vertices.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(a.quality.angleDistortionMeanDeg, b.quality.angleDistortionMeanDeg);
}

TEST(SphericalConformalMap, ReportsStageTimes) {
  const SphericalMapResult result = computeSphericalConformalMap(makeIcosphere(2));
  ASSERT_GE(result.stageSeconds.size(), 4u);
  double sum = 0.0;
  for (const auto& stage : result.stageSeconds) sum += stage.second;
  EXPECT_LE(sum, result.seconds + 1e-9);
}

std::string refusal(const TriangleMesh& mesh) {
  try {
    computeSphericalConformalMap(mesh);
  } catch (const InvalidInputError& e) {
    return e.what();
  }
  return "";
}

TEST(SphericalConformalMap, RefusesATorus) {
  const std::string message = refusal(test::torus(24, 12));
  EXPECT_NE(message.find("not genus 0"), std::string::npos) << message;
  EXPECT_NE(message.find("genus 1"), std::string::npos) << message;
}

TEST(SphericalConformalMap, RefusesAnOpenMesh) {
  TriangleMesh open = makeIcosphere(2);
  open.triangles.pop_back();
  const std::string message = refusal(open);
  EXPECT_NE(message.find("not closed"), std::string::npos) << message;
}

TEST(SphericalConformalMap, RefusesTwoComponents) {
  TriangleMesh two = makeIcosphere(1);
  const TriangleMesh second = makeIcosphere(1);
  const int offset = two.vertexCount();
  for (const Vec3& v : second.vertices) two.vertices.push_back(v + Vec3(3.0, 0.0, 0.0));
  for (Triangle t : second.triangles) two.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  EXPECT_NE(refusal(two).find("2 connected components"), std::string::npos) << refusal(two);
}

TEST(SphericalConformalMap, RefusesInconsistentOrientation) {
  TriangleMesh flipped = makeIcosphere(2);
  std::swap(flipped.triangles[5][1], flipped.triangles[5][2]);
  EXPECT_NE(refusal(flipped).find("not consistently oriented"), std::string::npos) << refusal(flipped);
}

TEST(ConformalQuality, IdentityOfASphereMeshIsUndistorted) {
  const TriangleMesh sphere = makeIcosphere(3);
  const ConformalQuality q = measureConformalQuality(sphere, sphere);
  EXPECT_EQ(q.angleDistortionMeanDeg, 0.0);
  EXPECT_EQ(q.angleDistortionMaxDeg, 0.0);
  EXPECT_NEAR(q.areaDistortion, 0.0, 1e-12);
  EXPECT_EQ(q.foldedTriangles, 0);
  EXPECT_LT(q.massCentreNorm, 1e-12);
}

TEST(ConformalQuality, CountsAFoldedTriangle) {
  const TriangleMesh surface = makeIcosphere(2);
  TriangleMesh sphere = surface;
  // Pull one vertex across its neighbours: its fan turns over.
  sphere.vertices[0] = (surface.vertices[0] * -0.02 + surface.vertices[12] * 1.0).normalized();
  EXPECT_GT(measureConformalQuality(surface, sphere).foldedTriangles, 0);
}

TEST(ConformalQuality, AngleDistortionAgreesWithAnIndependentSumOverEveryCorner) {
  const TriangleMesh surface = test::bumpySphere(3, 0.2);
  const SphericalMapResult result = computeSphericalConformalMap(surface);
  // Three atan2 angles per corner triple, summed here without any of the measure's shortcuts.
  double sum = 0.0, max = 0.0;
  for (const Triangle& tri : surface.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto angle = [&](const std::vector<Vec3>& p) {
        const Vec3 u = p[tri[(k + 1) % 3]] - p[tri[k]], w = p[tri[(k + 2) % 3]] - p[tri[k]];
        return std::atan2(u.cross(w).norm(), u.dot(w));
      };
      const double difference = std::abs(angle(result.sphere.vertices) - angle(surface.vertices)) * 180.0 / M_PI;
      sum += difference;
      max = std::max(max, difference);
    }
  EXPECT_NEAR(result.quality.angleDistortionMeanDeg, sum / (3.0 * surface.triangleCount()), 1e-11);
  EXPECT_NEAR(result.quality.angleDistortionMaxDeg, max, 1e-10);
}

TEST(ConformalQuality, PreparedReferenceGivesTheSameFigures) {
  const TriangleMesh surface = test::bumpySphere(3, 0.2);
  const TriangleMesh sphere = computeSphericalConformalMap(surface).sphere;
  const ConformalQuality direct = measureConformalQuality(surface, sphere);
  const ConformalQuality prepared = measureConformalQuality(surface, conformalQualityReference(surface), sphere);
  EXPECT_EQ(direct.angleDistortionMeanDeg, prepared.angleDistortionMeanDeg);
  EXPECT_EQ(direct.angleDistortionSdDeg, prepared.angleDistortionSdDeg);
  EXPECT_EQ(direct.areaDistortion, prepared.areaDistortion);
  EXPECT_EQ(direct.massCentreNorm, prepared.massCentreNorm);
  EXPECT_THROW(measureConformalQuality(surface, conformalQualityReference(makeIcosphere(1)), sphere), InvalidInputError);
}

}  // namespace
}  // namespace ms

namespace ms {
namespace {

TEST(SphericalConformalMapper, MapsSurfacesOfOneConnectivityAsTheOneOffFunctionDoesBitForBit) {
  const TriangleMesh first = test::bumpySphere(4, 0.2);
  TriangleMesh second = first;
  for (Vec3& p : second.vertices) p = Vec3(1.3 * p.x(), p.y(), 0.8 * p.z() + 0.1 * p.x() * p.y());
  SphericalConformalMapper mapper(first);
  const TriangleMesh* surfaces[] = {&first, &second, &first};
  for (const TriangleMesh* surface : surfaces) {
    const SphericalMapResult reused = mapper.map(*surface);
    const SphericalMapResult oneOff = computeSphericalConformalMap(*surface);
    EXPECT_EQ(reused.sphere.vertices, oneOff.sphere.vertices);
    EXPECT_EQ(reused.notes, oneOff.notes);
    EXPECT_EQ(reused.quality.angleDistortionMeanDeg, oneOff.quality.angleDistortionMeanDeg);
  }
  EXPECT_EQ(mapper.mapsComputed(), 3);
  EXPECT_THROW(mapper.map(test::bumpySphere(3, 0.2)), InvalidInputError);  // other triangles
}

}  // namespace
}  // namespace ms
