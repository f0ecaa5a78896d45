#include <random>

#include <gtest/gtest.h>

#include "analysis_test_shapes.h"
#include "core/analysis/thin_plate_spline.h"
#include "core/common/errors.h"

namespace ms {
namespace {

std::vector<Vec3> randomLandmarks(std::mt19937& rng, int count) {
  std::vector<Vec3> points;
  for (int k = 0; k < count; ++k) points.push_back(test::randomVector(rng, 1.0));
  return points;
}

TEST(ThinPlateSpline, ReproducesTheLandmarksExactly) {
  std::mt19937 rng(4);
  const std::vector<Vec3> source = randomLandmarks(rng, 12);
  std::vector<Vec3> target;
  for (const Vec3& p : source) target.push_back(p + 0.2 * test::randomVector(rng, 1.0) + Vec3(0.0, 0.0, p.x() * p.y()));
  const ThinPlateSpline spline = fitThinPlateSpline(source, target);
  for (std::size_t i = 0; i < source.size(); ++i) EXPECT_LT((spline(source[i]) - target[i]).norm(), 1e-12);
  EXPECT_LT(spline.maxLandmarkError, 1e-12);
  EXPECT_GT(spline.bendingEnergy, 0.0);  // a non-affine warp bends
  // Side conditions Pᵀ W = 0.
  EXPECT_LT(spline.weights.colwise().sum().norm(), 1e-10);
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < source.size(); ++i) moment += source[i] * spline.weights.row(i);
  EXPECT_LT(moment.norm(), 1e-10);
  // A warped point cloud is the spline applied point by point.
  const std::vector<Vec3> warped = warpPoints(spline, source);
  EXPECT_LT(test::maxDistance(warped, target), 1e-12);
}

TEST(ThinPlateSpline, ReproducesAnAffineMapExactlyEverywhere) {
  std::mt19937 rng(9);
  const std::vector<Vec3> source = randomLandmarks(rng, 10);
  Eigen::Matrix3d a;
  a << 1.2, 0.3, -0.1, 0.0, 0.8, 0.4, 0.2, -0.5, 1.5;
  const Vec3 b(0.3, -1.0, 2.0);
  std::vector<Vec3> target;
  for (const Vec3& p : source) target.push_back(a * p + b);
  const ThinPlateSpline spline = fitThinPlateSpline(source, target);
  EXPECT_LT(spline.weights.norm(), 1e-12);
  EXPECT_NEAR(spline.bendingEnergy, 0.0, 1e-12);
  for (int k = 0; k < 200; ++k) {
    const Vec3 x = test::randomVector(rng, 3.0);
    EXPECT_LT((spline(x) - (a * x + b)).norm(), 1e-12);
  }
}

TEST(ThinPlateSpline, RefusesCoincidentLandmarksNamingThem) {
  std::mt19937 rng(1);
  std::vector<Vec3> source = randomLandmarks(rng, 6);
  source[4] = source[1];
  try {
    fitThinPlateSpline(source, source, {"a", "bregma", "c", "d", "lambda", "f"});
    FAIL() << "coincident landmarks accepted";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("bregma"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lambda"), std::string::npos) << e.what();
  }
}

TEST(ThinPlateSpline, RefusesCoplanarOrTooFewLandmarks) {
  const std::vector<Vec3> planar = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(0.5, 0.3, 0)};
  EXPECT_THROW(fitThinPlateSpline(planar, planar), InvalidInputError);
  const std::vector<Vec3> three = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  EXPECT_THROW(fitThinPlateSpline(three, three), InvalidInputError);
  EXPECT_THROW(fitThinPlateSpline(three, {Vec3::Zero()}), InvalidInputError);
}

}  // namespace
}  // namespace ms
