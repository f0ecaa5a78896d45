// The map folds no triangle on surfaces with deep folds, and its distortion grows smoothly with
// their depth (no jump where a repair starts); the fold test is exact for tiny triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "conformal_test_meshes.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/mesh/sphere_folds.h"

namespace ms {
namespace {

// A sphere with radial sinusoidal ridges r = 1 + a sin(k theta) sin(k phi)-like: at large a the
// valleys are deep, narrow folds (the harmonic step folds there).
TriangleMesh ridgedSphere(double amplitude) {
  return test::radialSurface(5, [amplitude](const Vec3& d) {
    const double polar = std::acos(std::clamp(d.z(), -1.0, 1.0)), azimuth = std::atan2(d.y(), d.x());
    return 1.0 + amplitude * std::sin(9.0 * polar) * std::cos(7.0 * azimuth);
  });
}

// Measured: 0.002, 1.47, 3.71, 5.74, 7.66, 10.06 degrees; FLASH's steps fold 0, 0, 0, 11, 180 and
// 622 triangles, repaired from amplitude 0.3 on.
TEST(FoldFreeMap, RidgesOfGrowingDepthFoldNothingAndDistortSmoothly) {
  double previous = 0.0, largestStep = 0.0;
  for (const double amplitude : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5}) {
    const TriangleMesh surface = ridgedSphere(amplitude);
    const SphericalMapResult map = computeSphericalConformalMap(surface);
    EXPECT_EQ(map.quality.foldedTriangles, 0) << "amplitude " << amplitude;
    EXPECT_EQ(countSphericalFolds(map.sphere.triangles, map.sphere.vertices), 0) << "amplitude " << amplitude;
    EXPECT_LE(map.quality.massCentreNorm, 1e-9) << "amplitude " << amplitude;
    const double distortion = map.quality.angleDistortionMeanDeg;
    EXPECT_GT(distortion, previous) << "amplitude " << amplitude;  // monotone
    // No jump where the repair starts: a step of 0.1 in amplitude adds at most twice the
    // largest increment so far (the steps grow about linearly, ~2 degrees each).
    if (amplitude >= 0.2) {
      EXPECT_LE(distortion - previous, 2.0 * largestStep) << "amplitude " << amplitude;
    }
    largestStep = std::max(largestStep, distortion - previous);
    previous = distortion;
  }
}

// b = a + d u and c = a + d v are exact in double (a on a 2^-20 grid, d = 2^-k, small integer u, v),
// so det(a, b, c) = d^2 det(a, u, v) exactly, with det(a, u, v) an exact small-number sum.
TEST(FoldFreeMap, ExactOrientationOfTinyTriangles) {
  const Vec3 a = Vec3(std::ldexp(314159.0, -20), std::ldexp(-271828.0, -20), std::ldexp(577215.0, -20));
  const Vec3 u(3.0, 1.0, -2.0), v(-1.0, 2.0, 1.0);
  const double sign = a.dot(u.cross(v));  // exact: products of a 20-bit grid and small integers
  ASSERT_NE(sign, 0.0);
  int naiveWrong = 0;
  for (int k = 20; k <= 50; k += 5) {  // a has ulp 2^-54: every b, c stays exact
    const double d = std::ldexp(1.0, -k);
    const Vec3 b = a + d * u, c = a + d * v;
    ASSERT_EQ(b - a, d * u);  // exact
    EXPECT_EQ(sphericalOrientation(a, b, c), sign > 0 ? 1 : -1) << "edge 2^-" << k;
    EXPECT_EQ(sphericalOrientation(a, c, b), sign > 0 ? -1 : 1) << "edge 2^-" << k;
    const double naive = a.dot(b.cross(c));
    if (!(naive * sign > 0.0)) ++naiveWrong;
    // Collinear corners: exactly zero, so folded.
    EXPECT_EQ(sphericalOrientation(a, b, a + 2.0 * d * u), 0) << "edge 2^-" << k;
    EXPECT_TRUE(isFoldedOnSphere(a, b, a + 2.0 * d * u));
  }
  EXPECT_GT(naiveWrong, 0) << "the plain determinant should lose the sign at some of these sizes";
}

}  // namespace
}  // namespace ms
