#include "core/analysis/pca.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/analysis/procrustes.h"
#include "core/common/errors.h"
#include "core/common/parallel_for.h"

namespace ms {
namespace {

// Rows of the coordinate matrix are processed in blocks so that the centred data never exists as a
// whole (a 200 × 491,526 copy would be 786 MB).
constexpr Eigen::Index kBlockRows = 6144;
// The Gram matrix is the sum of this many slabs of consecutive blocks, each accumulated on one thread
// in block order and then added in slab order: the same bits on any number of threads.
constexpr Eigen::Index kGramSlabs = 8;

// Fills block (rows × n) with the centred coordinates [first, first + rows) of every shape.
void centredBlock(const std::vector<std::vector<Vec3>>& shapes, const Eigen::VectorXd& mean, Eigen::Index first,
                  Eigen::Index rows, Eigen::MatrixXd& block) {
  block.resize(rows, static_cast<Eigen::Index>(shapes.size()));
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Eigen::Map<const Eigen::VectorXd> coordinates(shapes[i].front().data(), 3 * static_cast<Eigen::Index>(shapes[i].size()));
    block.col(static_cast<Eigen::Index>(i)) = coordinates.segment(first, rows) - mean.segment(first, rows);
  }
}

}  // namespace

PcaResult shapePca(const std::vector<std::vector<Vec3>>& shapes, const PcaOptions& options, const Progress& progress) {
  if (shapes.empty()) throw InvalidInputError("PCA needs at least one shape.");
  const std::size_t points = shapes.front().size();
  if (points == 0) throw InvalidInputError("PCA needs shapes with at least one point.");
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (shapes[i].size() != points) {
      throw InvalidInputError("PCA: shape " + std::to_string(i) + " has " + std::to_string(shapes[i].size()) +
                              " points, shape 0 has " + std::to_string(points) + ".");
    }
  }
  const Eigen::Index n = static_cast<Eigen::Index>(shapes.size());
  const Eigen::Index variables = 3 * static_cast<Eigen::Index>(points);

  PcaResult result;
  result.mean = meanConfiguration(shapes, options.threads);
  const Eigen::Map<const Eigen::VectorXd> mean(result.mean.front().data(), variables);
  const Eigen::VectorXd meanVector = mean;

  // Gram matrix G = Σ_blocks Bᵀ B (lower triangle, symmetric rank-k updates), slab by slab.
  const Eigen::Index blocks = (variables + kBlockRows - 1) / kBlockRows;
  const Eigen::Index slabs = std::min(kGramSlabs, blocks);
  std::vector<Eigen::MatrixXd> slabGrams(static_cast<std::size_t>(slabs));
  std::mutex progressMutex;
  Eigen::Index blocksDone = 0;
  parallelFor(slabs, options.threads, [&](std::int64_t slab) {
    Eigen::MatrixXd& part = slabGrams[static_cast<std::size_t>(slab)];
    part = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXd block;
    for (Eigen::Index b = slab * blocks / slabs; b < (slab + 1) * blocks / slabs; ++b) {
      progress.throwIfCancelled();
      const Eigen::Index first = b * kBlockRows, rows = std::min(kBlockRows, variables - first);
      centredBlock(shapes, meanVector, first, rows, block);
      part.selfadjointView<Eigen::Lower>().rankUpdate(block.transpose());
      const std::lock_guard<std::mutex> lock(progressMutex);
      ++blocksDone;
      progress.report(0.8 * static_cast<double>(blocksDone) / static_cast<double>(blocks), "PCA: Gram matrix");
    }
  }, 1);
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(n, n);
  for (const Eigen::MatrixXd& part : slabGrams) gram.triangularView<Eigen::Lower>() += part;
  gram.triangularView<Eigen::StrictlyUpper>() = gram.transpose();

  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
  if (solver.info() != Eigen::Success) throw NumericalError("PCA: the eigen-decomposition of the Gram matrix failed.");
  const double denominator = n > 1 ? static_cast<double>(n - 1) : 1.0;
  result.totalVariance = gram.trace() / denominator;

  // Eigen sorts ascending; take the largest first and keep the non-null ones.
  std::vector<Eigen::Index> kept;
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    const double lambda = solver.eigenvalues()(j) / denominator;
    if (n > 1 && lambda > options.relativeEigenvalueTolerance * result.totalVariance) kept.push_back(j);
  }
  const Eigen::Index m = static_cast<Eigen::Index>(kept.size());
  result.scores.resize(n, m);
  std::vector<Eigen::VectorXd> gramVectors;
  double cumulative = 0.0;
  for (Eigen::Index c = 0; c < m; ++c) {
    Eigen::VectorXd u = solver.eigenvectors().col(kept[c]);
    Eigen::Index largest = 0;
    for (Eigen::Index i = 1; i < n; ++i) {
      if (std::abs(u(i)) > std::abs(u(largest))) largest = i;
    }
    if (u(largest) < 0.0) u = -u;
    const double mu = solver.eigenvalues()(kept[c]);
    const double lambda = mu / denominator;
    result.eigenvalues.push_back(lambda);
    result.percent.push_back(100.0 * lambda / result.totalVariance);
    cumulative += result.percent.back();
    result.cumulativePercent.push_back(cumulative);
    result.scores.col(c) = std::sqrt(mu) * u;
    gramVectors.push_back(u / std::sqrt(mu));
  }

  // Directions v_j = X_cᵀ u_j / √μ_j, block by block.
  const Eigen::Index directionCount = std::min<Eigen::Index>(std::max(0, options.directionCount), m);
  std::vector<Eigen::VectorXd> directions(directionCount, Eigen::VectorXd(variables));
  if (directionCount > 0) {
    blocksDone = 0;
    parallelFor(blocks, options.threads, [&](std::int64_t b) {
      progress.throwIfCancelled();
      const Eigen::Index first = b * kBlockRows, rows = std::min(kBlockRows, variables - first);
      Eigen::MatrixXd block;
      centredBlock(shapes, meanVector, first, rows, block);
      for (Eigen::Index c = 0; c < directionCount; ++c) directions[c].segment(first, rows).noalias() = block * gramVectors[c];
      const std::lock_guard<std::mutex> lock(progressMutex);
      ++blocksDone;
      progress.report(0.8 + 0.2 * static_cast<double>(blocksDone) / static_cast<double>(blocks), "PCA: directions");
    }, 1);
  }
  for (const Eigen::VectorXd& v : directions) {
    std::vector<Vec3> direction(points);
    for (std::size_t k = 0; k < points; ++k) direction[k] = v.segment<3>(3 * static_cast<Eigen::Index>(k));
    result.directions.push_back(std::move(direction));
  }
  progress.step(1.0, "PCA");
  return result;
}

std::vector<Vec3> principalComponentShape(const PcaResult& pca, int component, double standardDeviations) {
  if (component < 0 || component >= static_cast<int>(pca.directions.size())) {
    throw InvalidInputError("PC" + std::to_string(component + 1) + " has no computed direction (" +
                            std::to_string(pca.directions.size()) + " directions available).");
  }
  const double amount = standardDeviations * std::sqrt(pca.eigenvalues[component]);
  const std::vector<Vec3>& direction = pca.directions[component];
  std::vector<Vec3> shape(pca.mean.size());
  for (std::size_t k = 0; k < shape.size(); ++k) shape[k] = pca.mean[k] + amount * direction[k];
  return shape;
}

}  // namespace ms
