#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "analysis_test_shapes.h"
#include "core/analysis/procrustes.h"
#include "core/analysis/rigid_alignment.h"
#include "core/common/errors.h"

namespace ms {
namespace {

std::vector<Vec3> randomPoints(std::mt19937& rng, int count) {
  std::vector<Vec3> points;
  for (int k = 0; k < count; ++k) points.push_back(test::randomVector(rng, 1.0));
  return points;
}

std::vector<Vec3> moved(const std::vector<Vec3>& points, const Eigen::Matrix3d& r, const Vec3& t) {
  std::vector<Vec3> out;
  for (const Vec3& p : points) out.push_back(r * p + t);
  return out;
}

// Reference rotation fit by Horn's unit quaternion method (Horn 1987, sec. 4): the rotation is the
// eigenvector of the largest eigenvalue of the symmetric 4×4 matrix N built from the centred
// cross-covariance. Independent of the SVD used by the library.
Eigen::Matrix3d hornRotation(const std::vector<Vec3>& source, const std::vector<Vec3>& target) {
  Vec3 cs = Vec3::Zero();
  Vec3 ct = Vec3::Zero();
  for (std::size_t k = 0; k < source.size(); ++k) {
    cs += source[k];
    ct += target[k];
  }
  cs /= static_cast<double>(source.size());
  ct /= static_cast<double>(source.size());
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < source.size(); ++k) m += (source[k] - cs) * (target[k] - ct).transpose();
  const double sxx = m(0, 0), sxy = m(0, 1), sxz = m(0, 2), syx = m(1, 0), syy = m(1, 1), syz = m(1, 2), szx = m(2, 0),
               szy = m(2, 1), szz = m(2, 2);
  Eigen::Matrix4d n;
  n << sxx + syy + szz, syz - szy, szx - sxz, sxy - syx,  //
      syz - szy, sxx - syy - szz, sxy + syx, szx + sxz,   //
      szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy,  //
      sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(n);
  const Eigen::Vector4d q = solver.eigenvectors().col(3);
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
}

// Plain reference GPA: centre, rotate onto the first, then repeatedly rotate onto the mean (fixed 200 rounds).
struct ReferenceGpa {
  std::vector<std::vector<Vec3>> aligned;
  std::vector<Vec3> mean;
  double sumOfSquares = 0.0;
};
ReferenceGpa referenceGpa(std::vector<std::vector<Vec3>> shapes) {
  for (auto& s : shapes) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : s) c += p;
    c /= static_cast<double>(s.size());
    for (Vec3& p : s) p -= c;
  }
  for (std::size_t i = 1; i < shapes.size(); ++i) shapes[i] = moved(shapes[i], hornRotation(shapes[i], shapes[0]), Vec3::Zero());
  std::vector<Vec3> mean;
  for (int round = 0; round < 200; ++round) {
    mean.assign(shapes[0].size(), Vec3::Zero());
    for (const auto& s : shapes)
      for (std::size_t k = 0; k < s.size(); ++k) mean[k] += s[k] / static_cast<double>(shapes.size());
    for (auto& s : shapes) s = moved(s, hornRotation(s, mean), Vec3::Zero());
  }
  mean.assign(shapes[0].size(), Vec3::Zero());
  for (const auto& s : shapes)
    for (std::size_t k = 0; k < s.size(); ++k) mean[k] += s[k] / static_cast<double>(shapes.size());
  ReferenceGpa result{shapes, mean, 0.0};
  for (const auto& s : shapes)
    for (std::size_t k = 0; k < s.size(); ++k) result.sumOfSquares += (s[k] - mean[k]).squaredNorm();
  return result;
}

TEST(RigidAlignment, RecoversAKnownRotationAndTranslationWithoutReflection) {
  std::mt19937 rng(11);
  const std::vector<Vec3> source = randomPoints(rng, 40);
  const Eigen::Matrix3d r = test::randomRotation(rng);
  const Vec3 t(3.0, -2.0, 0.5);
  const RigidTransform fit = fitRigidTransform(source, moved(source, r, t));
  EXPECT_LT((fit.rotation - r).norm(), 1e-12);
  EXPECT_LT((fit.translation - t).norm(), 1e-12);
  // A mirror image cannot be matched by a proper rotation: det stays +1.
  std::vector<Vec3> mirrored = source;
  for (Vec3& p : mirrored) p.x() = -p.x();
  EXPECT_NEAR(fitRigidTransform(source, mirrored).rotation.determinant(), 1.0, 1e-12);
}

TEST(Procrustes, RecoversKnownRotationsAndTranslations) {
  std::mt19937 rng(5);
  const std::vector<Vec3> base = randomPoints(rng, 60);
  std::vector<std::vector<Vec3>> shapes;
  std::vector<Eigen::Matrix3d> rotations;
  std::vector<Vec3> translations;
  for (int i = 0; i < 6; ++i) {
    rotations.push_back(test::randomRotation(rng));
    translations.push_back(test::randomVector(rng, 10.0));
    shapes.push_back(moved(base, rotations.back(), translations.back()));
  }
  const ProcrustesResult result = generalizedProcrustes(shapes);
  // Identical shapes: every aligned copy equals the mean, residuals vanish.
  for (const auto& aligned : result.aligned) EXPECT_LT(test::maxDistance(aligned, result.mean), 1e-12);
  EXPECT_LT(result.sumOfSquaresPerIteration.back(), 1e-20);
  // T_i undoes (R_i, t_i) up to one common rigid motion: T_i.R · R_i is the same for all i.
  const Eigen::Matrix3d common = result.transforms[0].rotation * rotations[0];
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    EXPECT_NEAR(result.transforms[i].rotation.determinant(), 1.0, 1e-12);
    EXPECT_LT((result.transforms[i].rotation * rotations[i] - common).norm(), 1e-12);
    for (std::size_t k = 0; k < base.size(); ++k) {
      EXPECT_LT((result.transforms[i].apply(shapes[i][k]) - result.aligned[i][k]).norm(), 1e-12);
    }
  }
  // The mean is centred.
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : result.mean) centroid += p;
  EXPECT_LT(centroid.norm() / static_cast<double>(base.size()), 1e-14);
}

TEST(Procrustes, AgreesWithAPlainQuaternionReferenceOnNoisyShapes) {
  std::mt19937 rng(21);
  const std::vector<Vec3> base = randomPoints(rng, 80);
  std::vector<std::vector<Vec3>> shapes;
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int i = 0; i < 7; ++i) {
    std::vector<Vec3> s = base;
    for (Vec3& p : s) p += Vec3(noise(rng), noise(rng), noise(rng));
    shapes.push_back(moved(s, test::randomRotation(rng), test::randomVector(rng, 5.0)));
  }
  const ProcrustesResult result = generalizedProcrustes(shapes);
  const ReferenceGpa reference = referenceGpa(shapes);
  EXPECT_GT(result.iterations, 0);
  EXPECT_NEAR(result.sumOfSquaresPerIteration.back(), reference.sumOfSquares, 1e-10 * reference.sumOfSquares);
  // Same alignment up to one global rotation: compare after aligning the reference mean onto ours.
  const RigidTransform global = fitRigidTransform(reference.mean, result.mean);
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    EXPECT_LT(test::maxDistance(moved(reference.aligned[i], global.rotation, global.translation), result.aligned[i]), 1e-8);
  }
  // The sum of squares never increases from round to round.
  for (std::size_t r = 1; r < result.sumOfSquaresPerIteration.size(); ++r) {
    EXPECT_LE(result.sumOfSquaresPerIteration[r], result.sumOfSquaresPerIteration[r - 1] * (1.0 + 1e-12));
  }
}

TEST(Procrustes, NeverRescalesShapes) {
  std::mt19937 rng(3);
  const std::vector<Vec3> base = randomPoints(rng, 30);
  std::vector<Vec3> doubled = base;
  for (Vec3& p : doubled) p *= 2.0;
  const ProcrustesResult result = generalizedProcrustes({base, doubled});
  auto centroidSize = [](const std::vector<Vec3>& s) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : s) c += p;
    c /= static_cast<double>(s.size());
    double sum = 0.0;
    for (const Vec3& p : s) sum += (p - c).squaredNorm();
    return std::sqrt(sum);
  };
  EXPECT_NEAR(centroidSize(result.aligned[1]) / centroidSize(result.aligned[0]), 2.0, 1e-12);
}

TEST(Procrustes, RefusesConfigurationsOfDifferentSize) {
  EXPECT_THROW(generalizedProcrustes({{Vec3::Zero(), Vec3::UnitX()}, {Vec3::Zero()}}), InvalidInputError);
}

}  // namespace
}  // namespace ms
