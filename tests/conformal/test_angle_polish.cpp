// The corner-angle polish lowers the mean angle distortion (the quality report's measure, computed
// independently here) without folding or thinning a triangle, with the same bits on any number of
// threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "conformal_test_meshes.h"
#include "core/conformal/angle_polish.h"
#include "core/conformal/fold_untangling.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/mesh/sphere_folds.h"

namespace ms {
namespace {

double worstShape(const TriangleMesh& sphere) {
  double worst = std::numeric_limits<double>::infinity();
  for (const Triangle& t : sphere.triangles)
    worst = std::min(worst, chordalShapeQuality(sphere.vertices[t[0]], sphere.vertices[t[1]], sphere.vertices[t[2]]));
  return worst;
}

// The map of a ridged sphere (deep, narrow valleys, as in test_fold_free_map.cpp) without the
// polish, as the pipeline hands it over. On the icosphere's regular triangles the polish has little
// to do (a bumpy level-5 sphere: 0.6026 -> 0.6024 degrees); on ridges and on scanned meshes it does.
struct Unpolished {
  TriangleMesh surface;
  TriangleMesh sphere;
};

Unpolished unpolishedMap() {
  Unpolished map{test::radialSurface(5,
                                     [](const Vec3& d) {
                                       const double polar = std::acos(std::clamp(d.z(), -1.0, 1.0));
                                       return 1.0 + 0.3 * std::sin(9.0 * polar) * std::cos(7.0 * std::atan2(d.y(), d.x()));
                                     }),
                 {}};
  SphericalConformalMapOptions options;
  options.anglePolishSweeps = 0;
  map.sphere = computeSphericalConformalMap(map.surface, options).sphere;
  return map;
}

TEST(AnglePolish, LowersTheMeanAngleDistortionWithoutFoldingOrThinning) {
  const Unpolished map = unpolishedMap();
  const ConformalQualityReference reference = conformalQualityReference(map.surface);
  const ConformalQuality before = measureConformalQuality(map.surface, reference, map.sphere);
  ASSERT_EQ(before.foldedTriangles, 0);
  TriangleMesh polished = map.sphere;
  const AnglePolishResult result = polishCornerAngles(polished.triangles, reference.cornerAngles, polished.vertices);
  const ConformalQuality after = measureConformalQuality(map.surface, reference, polished);
  EXPECT_GT(result.movedVertices, map.surface.vertexCount() / 2);
  // Measured: 5.745 -> 5.185 degrees.
  EXPECT_LT(after.angleDistortionMeanDeg, 0.95 * before.angleDistortionMeanDeg);
  EXPECT_EQ(countSphericalFolds(polished.triangles, polished.vertices), 0);
  EXPECT_GE(worstShape(polished), std::min(AnglePolishOptions{}.minShapeQuality, worstShape(map.sphere)));
  for (const Vec3& f : polished.vertices) ASSERT_NEAR(f.norm(), 1.0, 1e-12);
}

TEST(AnglePolish, SameBitsOnOneOrTwoThreads) {
  const Unpolished map = unpolishedMap();
  const ConformalQualityReference reference = conformalQualityReference(map.surface);
  std::vector<std::vector<Vec3>> results;
  for (const int threads : {1, 2, 3}) {
    std::vector<Vec3> sphere = map.sphere.vertices;
    AnglePolishOptions options;
    options.sweeps = 2;
    options.threads = threads;
    polishCornerAngles(map.sphere.triangles, reference.cornerAngles, sphere, options);
    results.push_back(std::move(sphere));
  }
  for (size_t i = 1; i < results.size(); ++i)
    EXPECT_EQ(std::memcmp(results[0].data(), results[i].data(), results[0].size() * sizeof(Vec3)), 0)
        << "threads " << i + 1;
}

}  // namespace
}  // namespace ms
