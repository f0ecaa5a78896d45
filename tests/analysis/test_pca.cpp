#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "analysis_test_shapes.h"
#include "core/analysis/pca.h"
#include "core/common/errors.h"

namespace ms {
namespace {

std::vector<std::vector<Vec3>> randomShapes(std::mt19937& rng, int n, int points) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::vector<Vec3>> shapes(n, std::vector<Vec3>(points));
  for (auto& s : shapes) {
    for (int k = 0; k < points; ++k) {
      // Anisotropic so that eigenvalues are well separated.
      s[k] = Vec3(3.0 * normal(rng), 1.0 * normal(rng), 0.3 * normal(rng)) * (1.0 + 0.1 * k);
    }
  }
  return shapes;
}

// n × p data matrix, one row per shape.
Eigen::MatrixXd dataMatrix(const std::vector<std::vector<Vec3>>& shapes) {
  Eigen::MatrixXd x(shapes.size(), 3 * shapes.front().size());
  for (std::size_t i = 0; i < shapes.size(); ++i)
    for (std::size_t k = 0; k < shapes[i].size(); ++k) x.block<1, 3>(i, 3 * k) = shapes[i][k].transpose();
  return x;
}

TEST(Pca, AgreesWithANaiveCovarianceEigenDecomposition) {
  std::mt19937 rng(8);
  const auto shapes = randomShapes(rng, 6, 5);  // 15 variables > 6 specimens
  const PcaResult pca = shapePca(shapes, {1e-12, 5});
  const Eigen::MatrixXd x = dataMatrix(shapes);
  const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
  const Eigen::MatrixXd covariance = centred.transpose() * centred / 5.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  ASSERT_EQ(pca.componentCount(), 5);  // n − 1
  const double total = covariance.trace();
  EXPECT_NEAR(pca.totalVariance, total, 1e-12 * total);
  for (int c = 0; c < 5; ++c) {
    const Eigen::Index j = 14 - c;  // ascending order in the reference
    EXPECT_NEAR(pca.eigenvalues[c], solver.eigenvalues()(j), 1e-10 * solver.eigenvalues()(14));
    const Eigen::VectorXd v = solver.eigenvectors().col(j);
    const Eigen::VectorXd referenceScores = centred * v;
    const Eigen::Map<const Eigen::VectorXd> direction(pca.directions[c].front().data(), 15);
    const double sign = direction.dot(v) > 0.0 ? 1.0 : -1.0;
    EXPECT_LT((direction - sign * v).norm(), 1e-9);
    EXPECT_LT((pca.scores.col(c) - sign * referenceScores).norm(), 1e-9 * referenceScores.norm());
    EXPECT_NEAR(pca.percent[c], 100.0 * solver.eigenvalues()(j) / total, 1e-9);
  }
  EXPECT_NEAR(pca.cumulativePercent.back(), 100.0, 1e-9);
  for (int c = 1; c < 5; ++c) EXPECT_GE(pca.eigenvalues[c - 1], pca.eigenvalues[c]);
}

TEST(Pca, SignConventionMakesTheLargestScorePositive) {
  std::mt19937 rng(13);
  const auto shapes = randomShapes(rng, 7, 4);
  const PcaResult pca = shapePca(shapes);
  for (int c = 0; c < pca.componentCount(); ++c) {
    Eigen::Index largest = 0;
    pca.scores.col(c).cwiseAbs().maxCoeff(&largest);
    EXPECT_GT(pca.scores(largest, c), 0.0) << "PC" << c + 1;
  }
  // Negating all data keeps the scores (the convention fixes their sign) and negates the directions.
  std::vector<std::vector<Vec3>> mirrored = shapes;
  for (auto& s : mirrored)
    for (Vec3& p : s) p = -p;
  const PcaResult other = shapePca(mirrored);
  EXPECT_LT((other.scores - pca.scores).norm(), 1e-9 * pca.scores.norm());
  for (std::size_t c = 0; c < pca.directions.size(); ++c) {
    for (std::size_t k = 0; k < pca.directions[c].size(); ++k) {
      EXPECT_LT((other.directions[c][k] + pca.directions[c][k]).norm(), 1e-9);
    }
  }
}

TEST(Pca, BlockedGramMatchesAThinSvdOnManyVariables) {
  // 9,000 points = 27,000 variables: several Gram blocks.
  std::mt19937 rng(2);
  const auto shapes = randomShapes(rng, 5, 9000);
  const PcaResult pca = shapePca(shapes, {1e-12, 2});
  const Eigen::MatrixXd x = dataMatrix(shapes);
  const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU | Eigen::ComputeThinV);
  ASSERT_EQ(pca.componentCount(), 4);
  for (int c = 0; c < 4; ++c) {
    const double lambda = svd.singularValues()(c) * svd.singularValues()(c) / 4.0;
    EXPECT_NEAR(pca.eigenvalues[c], lambda, 1e-10 * pca.eigenvalues[0]);
    const Eigen::VectorXd u = svd.matrixU().col(c) * svd.singularValues()(c);  // scores up to sign
    const double sign = u.dot(pca.scores.col(c)) > 0.0 ? 1.0 : -1.0;
    EXPECT_LT((pca.scores.col(c) - sign * u).norm(), 1e-8 * u.norm());
  }
  // PC shapes: (shape − mean) = k·√λ·v, and v has unit length.
  for (int c = 0; c < 2; ++c) {
    const std::vector<Vec3> plus = principalComponentShape(pca, c, 2.0);
    double along = 0.0;
    double length2 = 0.0;
    for (std::size_t k = 0; k < plus.size(); ++k) {
      along += (plus[k] - pca.mean[k]).dot(pca.directions[c][k]);
      length2 += pca.directions[c][k].squaredNorm();
    }
    EXPECT_NEAR(length2, 1.0, 1e-12);
    EXPECT_NEAR(along, 2.0 * std::sqrt(pca.eigenvalues[c]), 1e-9 * std::sqrt(pca.eigenvalues[c]));
  }
  EXPECT_THROW(principalComponentShape(pca, 2, 1.0), InvalidInputError);
}

TEST(Pca, IdenticalShapesHaveNoComponents) {
  const std::vector<std::vector<Vec3>> shapes(4, {Vec3(1, 2, 3), Vec3(0, 1, 0)});
  const PcaResult pca = shapePca(shapes);
  EXPECT_EQ(pca.componentCount(), 0);
  EXPECT_EQ(pca.scores.rows(), 4);
}

}  // namespace
}  // namespace ms
