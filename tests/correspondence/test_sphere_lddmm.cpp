// LDDMM on the sphere: analytic one- and two-landmark geodesics, identity, rotation equivariance,
// large moves without folds, points kept on the sphere.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/common/errors.h"
#include "core/correspondence/sphere_geometry.h"
#include "core/correspondence/sphere_lddmm.h"
#include "core/mesh/icosphere.h"
#include "core/mesh/sphere_folds.h"

namespace ms {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 spherical(double latitudeDeg, double longitudeDeg) {
  const double la = latitudeDeg * kPi / 180.0, lo = longitudeDeg * kPi / 180.0;
  return {std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la)};
}

std::vector<Vec3> scatteredLandmarks() {
  return {spherical(80, 10), spherical(30, 0), spherical(20, 100), spherical(-10, 200), spherical(-50, 300),
          spherical(0, 250)};
}

// Moves every point by `angleDeg` along a direction that turns with its index.
std::vector<Vec3> moved(const std::vector<Vec3>& points, double angleDeg) {
  std::vector<Vec3> out;
  for (size_t k = 0; k < points.size(); ++k) {
    Vec3 e1, e2;
    sphere::tangentBasis(points[k], e1, e2);
    const double turn = 2.0 * kPi * k / points.size();
    const Vec3 direction = std::cos(turn) * e1 + std::sin(turn) * e2;
    out.push_back(sphere::expMap(points[k], direction * (angleDeg * kPi / 180.0)));
  }
  return out;
}

double maxUnitError(const std::vector<Vec3>& points) {
  double m = 0.0;
  for (const Vec3& p : points) m = std::max(m, std::abs(p.norm() - 1.0));
  return m;
}

TEST(SphereLddmm, IdenticalSourceAndTargetGiveTheIdentity) {
  const std::vector<Vec3> landmarks = scatteredLandmarks();
  const SphereLddmmResult result = shootSphereLandmarks(landmarks, landmarks);
  EXPECT_EQ(result.energy, 0.0);
  EXPECT_EQ(result.landmarkResidual, 0.0);
  const TriangleMesh grid = makeIcosphere(3);
  std::vector<Vec3> points = grid.vertices;
  flowOnSphere(result.flow, points);
  for (size_t i = 0; i < points.size(); ++i) EXPECT_LE((points[i] - grid.vertices[i]).norm(), 1e-15);
}

TEST(SphereLddmm, OneLandmarkMovesAlongTheGreatCircleWithEnergyHalfTheSquaredAngle) {
  const Vec3 source = spherical(10, 20), target = spherical(-30, 60);
  const double angle = sphere::geodesicDistance(source, target);
  SphereLddmmOptions options;
  options.kernelWidth = 0.8;
  const SphereLddmmResult result = shootSphereLandmarks({source}, {target}, options);
  EXPECT_LE(result.landmarkResidual, 1e-9);
  // H = 1/2 |a|^2 is conserved and the landmark runs the geodesic at speed |a| = angle.
  EXPECT_NEAR(result.initialMomenta[0].norm(), angle, 1e-6 * angle);
  EXPECT_NEAR(result.energy, 0.5 * angle * angle, 1e-6 * angle * angle);
  EXPECT_NEAR(result.initialMomenta[0].normalized().dot(sphere::logMap(source, target).normalized()), 1.0, 1e-12);
  const Vec3 plane = source.cross(target).normalized();
  for (const auto& stage : result.flow.stagePositions) EXPECT_LE(std::abs(stage[0].dot(plane)), 1e-12);
  // Compact support: a point farther than the width from the whole arc never moves.
  std::vector<Vec3> far = {-source, -target, plane, -plane};
  const std::vector<Vec3> before = far;
  flowOnSphere(result.flow, far);
  for (size_t i = 0; i < far.size(); ++i) EXPECT_EQ(far[i], before[i]);
}

TEST(SphereLddmm, TwoAntipodalLandmarksTurningTogetherMatchTheCoupledAnalyticEnergy) {
  // x1 = e_x, x2 = -e_x both turn by theta about z. By symmetry a2 = -a1 and both move along the
  // equator at speed (1 - phi(2)) |a|, so theta = (1 - phi(2)) |a| and H = theta^2 / (1 - phi(2)).
  const double theta = 0.7;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
  const std::vector<Vec3> sources = {Vec3::UnitX(), -Vec3::UnitX()};
  const std::vector<Vec3> targets = {turn * sources[0], turn * sources[1]};
  SphereLddmmOptions options;
  options.kernelWidth = 3.0;  // wider than the sphere: the two landmarks are coupled
  const SphereLddmmResult result = shootSphereLandmarks(sources, targets, options);
  const double phi2 = WendlandKernel{3.0}.value(4.0);
  ASSERT_GT(phi2, 0.0);
  EXPECT_LE(result.landmarkResidual, 1e-9);
  EXPECT_NEAR(result.energy, theta * theta / (1.0 - phi2), 1e-6);
  EXPECT_NEAR((result.initialMomenta[0] + result.initialMomenta[1]).norm(), 0.0, 1e-9);
  for (const auto& stage : result.flow.stagePositions) {
    EXPECT_LE(std::abs(stage[0].z()), 1e-12);
    EXPECT_LE((stage[0] + stage[1]).norm(), 1e-12);
  }
}

TEST(SphereLddmm, PureRotationOfAllLandmarksIsMatchedWithoutFolds) {
  const std::vector<Vec3> sources = scatteredLandmarks();
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.5, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Vec3> targets;
  for (const Vec3& s : sources) targets.push_back(rotation * s);
  const SphereLddmmResult result = shootSphereLandmarks(sources, targets);
  EXPECT_LE(result.landmarkResidual, 1e-9);
  const TriangleMesh grid = makeIcosphere(4);
  std::vector<Vec3> points = grid.vertices;
  flowOnSphere(result.flow, points);
  const SphereFoldReport folds = measureSphereFolds(grid.triangles, grid.vertices, points);
  EXPECT_EQ(folds.foldedTriangles, 0);
  EXPECT_GT(folds.minAreaRatio, 0.0);
}

TEST(SphereLddmm, IsEquivariantUnderRotations) {
  const std::vector<Vec3> sources = scatteredLandmarks();
  const std::vector<Vec3> targets = moved(sources, 20.0);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(1.3, Vec3(-1, 0.5, 2).normalized()).toRotationMatrix();
  std::vector<Vec3> rs, rt;
  for (size_t k = 0; k < sources.size(); ++k) rs.push_back(r * sources[k]), rt.push_back(r * targets[k]);
  SphereLddmmOptions options;
  options.kernelWidth = 1.2;
  const SphereLddmmResult a = shootSphereLandmarks(sources, targets, options);
  const SphereLddmmResult b = shootSphereLandmarks(rs, rt, options);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_NEAR(a.energy, b.energy, 1e-9 * a.energy);
  const TriangleMesh grid = makeIcosphere(3);
  std::vector<Vec3> pa = grid.vertices, pb;
  for (const Vec3& v : grid.vertices) pb.push_back(r * v);
  flowOnSphere(a.flow, pa);
  flowOnSphere(b.flow, pb);
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_LE((r * pa[i] - pb[i]).norm(), 1e-9);
}

TEST(SphereLddmm, LandmarksMovedBySixtyDegreesStillGiveABijectiveMapAndStayOnTheSphere) {
  const std::vector<Vec3> sources = scatteredLandmarks();
  const std::vector<Vec3> targets = moved(sources, 60.0);
  const SphereLddmmResult result = shootSphereLandmarks(sources, targets);
  EXPECT_LE(result.landmarkResidual, 1e-9);
  // Flowing the sources as ordinary points reproduces the landmark trajectories bit for bit.
  std::vector<Vec3> flowedSources = sources;
  flowOnSphere(result.flow, flowedSources);
  for (size_t k = 0; k < sources.size(); ++k) {
    EXPECT_EQ(flowedSources[k], result.reached[k]);
    EXPECT_LE(sphere::geodesicDistance(flowedSources[k], targets[k]), 1e-9);
  }
  const TriangleMesh grid = makeIcosphere(5);
  std::vector<Vec3> points = grid.vertices;
  flowOnSphere(result.flow, points);
  EXPECT_LE(maxUnitError(points), 1e-12);
  const SphereFoldReport folds = measureSphereFolds(grid.triangles, grid.vertices, points);
  EXPECT_EQ(folds.foldedTriangles, 0);
  EXPECT_GT(folds.minAreaRatio, 0.0);
  EXPECT_EQ(folds.nonPositiveBefore, 0);
}

TEST(SphereLddmm, RandomMovesReachTheTargetsWithinTheRequiredTolerance) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<Vec3> sources;
    for (int k = 0; k < 9; ++k) sources.push_back(Vec3(gauss(random), gauss(random), gauss(random)).normalized());
    const std::vector<Vec3> targets = moved(sources, 8.0);
    const SphereLddmmResult result = shootSphereLandmarks(sources, targets);
    EXPECT_LE(result.landmarkResidual, 1e-9) << "trial " << trial;
    EXPECT_GT(result.energy, 0.0);
  }
}

TEST(SphereLddmm, CoincidingLandmarksAreRefusedByName) {
  std::vector<Vec3> sources = scatteredLandmarks();
  sources[3] = sources[1];
  SphereLddmmOptions options;
  options.landmarkNames = {"a", "bregma", "c", "lambda", "e", "f"};
  options.context = "specimen 'X'";
  try {
    shootSphereLandmarks(sources, scatteredLandmarks(), options);
    FAIL() << "coinciding landmarks were accepted";
  } catch (const InvalidInputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'bregma'"), std::string::npos) << message;
    EXPECT_NE(message.find("'lambda'"), std::string::npos) << message;
    EXPECT_NE(message.find("specimen 'X'"), std::string::npos) << message;
  }
}

// Two landmarks 1e-5 rad apart that must end 0.3 rad apart: no field of this width separates them.
// The failure names both landmarks and the specimen, and says which kernel width would work.
TEST(SphereLddmm, NearlyCoincidingLandmarksThatMustSeparateAreNamedNotFolded) {
  std::vector<Vec3> sources = scatteredLandmarks();
  std::vector<Vec3> targets = sources;
  Vec3 e1, e2;
  sphere::tangentBasis(sources[1], e1, e2);
  sources[3] = sphere::expMap(sources[1], 1e-5 * e1);
  targets[3] = sphere::expMap(sources[1], 0.3 * e2);
  SphereLddmmOptions options;
  options.landmarkNames = {"a", "bregma", "c", "lambda", "e", "f"};
  options.context = "specimen 'X'";
  try {
    shootSphereLandmarks(sources, targets, options);
    FAIL() << "a field this smooth cannot separate the pair; the shooting must not report success";
  } catch (const NumericalError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("specimen 'X'"), std::string::npos) << message;
    EXPECT_NE(message.find("'bregma' and 'lambda'"), std::string::npos) << message;
    EXPECT_NE(message.find("kernel_width of about"), std::string::npos) << message;
  }
}

// Landmarks moved by 90 degrees in six different directions: the shooting converges, and the map
// of a fine grid is measured, not assumed, to be fold-free: here it folds (the flow compresses
// the regions between the landmarks below the grid's resolution), and measureSphereFolds reports it,
// which is what makes the pipeline refuse the specimen (docs/correspondence.md, Bijectivity).
TEST(SphereLddmm, VeryLargeDeformationsConvergeAndTheirFoldsAreReported) {
  const std::vector<Vec3> sources = scatteredLandmarks();
  const SphereLddmmResult result = shootSphereLandmarks(sources, moved(sources, 90.0));
  EXPECT_LE(result.landmarkResidual, 1e-9);
  const TriangleMesh grid = makeIcosphere(4);
  std::vector<Vec3> points = grid.vertices;
  flowOnSphere(result.flow, points);
  const SphereFoldReport folds = measureSphereFolds(grid.triangles, grid.vertices, points);
  EXPECT_GT(folds.foldedTriangles, 0);
  EXPECT_LT(folds.minAreaRatio, 0.0);
  // At 20 degrees the same configuration is matched without a fold.
  const SphereLddmmResult gentle = shootSphereLandmarks(sources, moved(sources, 20.0));
  std::vector<Vec3> gentlePoints = grid.vertices;
  flowOnSphere(gentle.flow, gentlePoints);
  EXPECT_EQ(measureSphereFolds(grid.triangles, grid.vertices, gentlePoints).foldedTriangles, 0);
}

}  // namespace
}  // namespace ms
