// Spherical generalized Procrustes: known rotations recovered, canonical orientation, missing
// landmarks, and the rotation fit against Horn's independent quaternion solution.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <random>

#include "core/common/errors.h"
#include "core/correspondence/sphere_geometry.h"
#include "core/correspondence/spherical_procrustes.h"

namespace ms {
namespace {

Eigen::Matrix3d randomRotation(std::mt19937_64& random) {
  std::normal_distribution<double> gauss;
  return Eigen::Quaterniond(gauss(random), gauss(random), gauss(random), gauss(random)).normalized().toRotationMatrix();
}

std::vector<Vec3> randomUnitPoints(std::mt19937_64& random, int n) {
  std::normal_distribution<double> gauss;
  std::vector<Vec3> points;
  for (int k = 0; k < n; ++k) points.push_back(Vec3(gauss(random), gauss(random), gauss(random)).normalized());
  return points;
}

// Horn (J. Opt. Soc. Am. A 4, 1987): the optimal rotation is the top eigenvector of a 4x4 matrix.
Eigen::Matrix3d hornRotation(const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < from.size(); ++k) s += from[k] * to[k].transpose();
  Eigen::Matrix4d n;
  n << s(0, 0) + s(1, 1) + s(2, 2), s(1, 2) - s(2, 1), s(2, 0) - s(0, 2), s(0, 1) - s(1, 0),
      s(1, 2) - s(2, 1), s(0, 0) - s(1, 1) - s(2, 2), s(0, 1) + s(1, 0), s(2, 0) + s(0, 2),
      s(2, 0) - s(0, 2), s(0, 1) + s(1, 0), -s(0, 0) + s(1, 1) - s(2, 2), s(1, 2) + s(2, 1),
      s(0, 1) - s(1, 0), s(2, 0) + s(0, 2), s(1, 2) + s(2, 1), -s(0, 0) - s(1, 1) + s(2, 2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(n);
  const Eigen::Vector4d q = eigen.eigenvectors().col(3);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

TEST(SphericalProcrustes, RotationFitAgreesWithHornsQuaternionMethod) {
  std::mt19937_64 random(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<Vec3> from = randomUnitPoints(random, 6);
    const Eigen::Matrix3d r = randomRotation(random);
    std::vector<Vec3> to;
    for (const Vec3& p : from) to.push_back((r * p + Vec3(noise(random), noise(random), noise(random))).normalized());
    const Eigen::Matrix3d kabsch = bestRotation(from, to);
    EXPECT_NEAR(kabsch.determinant(), 1.0, 1e-12);
    EXPECT_LE((kabsch - hornRotation(from, to)).norm(), 1e-10);
  }
}

TEST(SphericalProcrustes, RecoversKnownRotationsAndFixesTheCanonicalOrientation) {
  std::mt19937_64 random(11);
  const std::vector<Vec3> base = randomUnitPoints(random, 7);
  std::vector<Eigen::Matrix3d> truth;
  SphericalLandmarkSets sets;
  for (int i = 0; i < 5; ++i) {
    truth.push_back(randomRotation(random));
    std::vector<std::optional<Vec3>> s;
    for (const Vec3& p : base) s.push_back(truth.back() * p);
    sets.push_back(s);
  }
  const SphericalProcrustesResult result = alignSphericalLandmarks(sets);
  EXPECT_LE(result.residual, 1e-12);
  EXPECT_LE(result.maxResidual, 1e-12);
  // g_i = Q truth_i^T for one global rotation Q, so g_i truth_i is the same for every specimen.
  const Eigen::Matrix3d q = result.rotations[0] * truth[0];
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(result.rotations[i].determinant(), 1.0, 1e-12);
    EXPECT_LE((result.rotations[i] * truth[i] - q).norm(), 1e-12);
  }
  for (size_t j = 0; j < base.size(); ++j) EXPECT_LE((result.consensus[j] - q * base[j]).norm(), 1e-12);
  EXPECT_LE((result.consensus[0] - Vec3::UnitZ()).norm(), 1e-14);
  EXPECT_NEAR(result.consensus[1].y(), 0.0, 1e-14);
  EXPECT_GT(result.consensus[1].x(), 0.0);
}

TEST(SphericalProcrustesNoise, ConvergesToTheAlternatingFixedPointAndIsInvariantToInputRotations) {
  std::mt19937_64 random(5);
  std::normal_distribution<double> noise(0.0, 0.08);
  const std::vector<Vec3> base = randomUnitPoints(random, 8);
  SphericalLandmarkSets sets, rotatedSets;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Matrix3d r = randomRotation(random), extra = randomRotation(random);
    std::vector<std::optional<Vec3>> s, t;
    for (const Vec3& p : base) {
      const Vec3 x = (r * p + Vec3(noise(random), noise(random), noise(random))).normalized();
      s.push_back(x);
      t.push_back(extra * x);
    }
    sets.push_back(s);
    rotatedSets.push_back(t);
  }
  const SphericalProcrustesResult a = alignSphericalLandmarks(sets);
  const SphericalProcrustesResult b = alignSphericalLandmarks(rotatedSets);
  EXPECT_GT(a.residual, 0.01);
  EXPECT_GT(a.iterations, 1);
  for (size_t j = 0; j < base.size(); ++j) {
    EXPECT_LE((a.consensus[j] - b.consensus[j]).norm(), 1e-10);
    // Fixed point: c_j is the normalized sum of the aligned points ...
    Vec3 sum = Vec3::Zero();
    for (const auto& s : a.aligned) sum += *s[j];
    EXPECT_LE((sum.normalized() - a.consensus[j]).norm(), 1e-11);
  }
  // ... and every rotation is the best fit to the consensus.
  for (size_t i = 0; i < sets.size(); ++i) {
    std::vector<Vec3> from, to;
    for (size_t j = 0; j < base.size(); ++j) from.push_back(*sets[i][j]), to.push_back(a.consensus[j]);
    EXPECT_LE((hornRotation(from, to) - a.rotations[i]).norm(), 1e-10);
    EXPECT_NEAR(a.specimenResidual[i], b.specimenResidual[i], 1e-10);
  }
}

TEST(SphericalProcrustes, MissingLandmarksAreLeftOutOfTheFitAndTheConsensus) {
  std::mt19937_64 random(21);
  const std::vector<Vec3> base = randomUnitPoints(random, 6);
  SphericalLandmarkSets sets;
  std::vector<Eigen::Matrix3d> truth;
  for (int i = 0; i < 4; ++i) {
    truth.push_back(randomRotation(random));
    std::vector<std::optional<Vec3>> s;
    for (const Vec3& p : base) s.push_back(truth.back() * p);
    sets.push_back(s);
  }
  sets[0][0].reset();  // specimen 0 lacks the first landmark
  sets[2][4].reset();
  const SphericalProcrustesResult result = alignSphericalLandmarks(sets);
  EXPECT_FALSE(result.aligned[0][0].has_value());
  EXPECT_FALSE(result.aligned[2][4].has_value());
  EXPECT_LE(result.maxResidual, 1e-12);
  const Eigen::Matrix3d q = result.rotations[1] * truth[1];
  for (int i = 0; i < 4; ++i) EXPECT_LE((result.rotations[i] * truth[i] - q).norm(), 1e-12);
}

TEST(SphericalProcrustes, RefusesASpecimenWithoutTwoUsableLandmarks) {
  SphericalLandmarkSets sets = {{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}, {Vec3::UnitX(), std::nullopt, std::nullopt}};
  SphericalProcrustesOptions options;
  options.specimenNames = {"a", "b"};
  try {
    alignSphericalLandmarks(sets, options);
    FAIL() << "accepted";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("specimen 'b'"), std::string::npos) << e.what();
  }
  SphericalLandmarkSets nobody = {{Vec3::UnitX(), Vec3::UnitY(), std::nullopt}, {Vec3::UnitX(), Vec3::UnitY(), std::nullopt}};
  EXPECT_THROW(alignSphericalLandmarks(nobody), InvalidInputError);
}

}  // namespace
}  // namespace ms
