#include "core/analysis/procrustes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/common/errors.h"
#include "core/common/parallel_for.h"

namespace ms {
namespace {

double sumOfSquaredDistances(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).squaredNorm();
  return sum;
}

// Per configuration in parallel, summed in configuration order: the bits of the serial sum.
double procrustesSumOfSquares(const std::vector<std::vector<Vec3>>& configurations, const std::vector<Vec3>& mean,
                              int threads) {
  std::vector<double> parts(configurations.size());
  parallelFor(static_cast<std::int64_t>(configurations.size()), threads,
              [&](std::int64_t i) { parts[i] = sumOfSquaredDistances(configurations[i], mean); }, 1);
  double total = 0.0;
  for (const double part : parts) total += part;
  return total;
}

// Aligns `configuration` to `target` in place, composes the update into `transform` and returns
// ‖R − I‖_F of the update.
double alignTo(std::vector<Vec3>& configuration, const std::vector<Vec3>& target, RigidTransform& transform) {
  const RigidTransform update = fitRigidTransform(configuration, target);
  applyInPlace(update, configuration);
  transform = update.after(transform);
  return (update.rotation - Eigen::Matrix3d::Identity()).norm();
}

}  // namespace

std::vector<Vec3> meanConfiguration(const std::vector<std::vector<Vec3>>& configurations, int threads) {
  if (configurations.empty()) return {};
  std::vector<Vec3> mean(configurations.front().size(), Vec3::Zero());
  const double inverse = 1.0 / static_cast<double>(configurations.size());
  parallelForChunks(static_cast<std::int64_t>(mean.size()), threads, [&](std::int64_t begin, std::int64_t end, std::int64_t) {
    for (const auto& c : configurations)
      for (std::int64_t k = begin; k < end; ++k) mean[k] += c[k];
    for (std::int64_t k = begin; k < end; ++k) mean[k] *= inverse;
  });
  return mean;
}

ProcrustesResult generalizedProcrustes(std::vector<std::vector<Vec3>> configurations, const ProcrustesOptions& options,
                                       const Progress& progress) {
  if (configurations.empty()) throw InvalidInputError("Procrustes alignment needs at least one configuration.");
  const std::size_t points = configurations.front().size();
  if (points == 0) throw InvalidInputError("Procrustes alignment needs configurations with at least one point.");
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    if (configurations[i].size() != points) {
      throw InvalidInputError("Procrustes alignment: configuration " + std::to_string(i) + " has " +
                              std::to_string(configurations[i].size()) + " points, configuration 0 has " +
                              std::to_string(points) + ".");
    }
  }
  const std::size_t n = configurations.size();
  ProcrustesResult result;
  result.transforms.resize(n);

  // Centre every configuration at the origin, then rotate each onto the first: a start near the optimum.
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : configurations[i]) centroid += p;
    centroid /= static_cast<double>(points);
    for (Vec3& p : configurations[i]) p -= centroid;
    result.transforms[i].translation = -centroid;
  }
  const int threads = options.threads;
  parallelFor(static_cast<std::int64_t>(n) - 1, threads,
              [&](std::int64_t k) { alignTo(configurations[k + 1], configurations[0], result.transforms[k + 1]); }, 1);
  std::vector<Vec3> mean = meanConfiguration(configurations, threads);
  result.sumOfSquaresPerIteration.push_back(procrustesSumOfSquares(configurations, mean, threads));

  bool converged = n == 1;
  while (!converged) {
    if (result.iterations >= options.maxIterations) {
      throw NumericalError("Generalized Procrustes alignment did not converge in " +
                           std::to_string(options.maxIterations) + " rounds (last rotation update " +
                           std::to_string(result.finalRotationUpdate) + ", tolerance " +
                           std::to_string(options.rotationTolerance) + ").");
    }
    progress.step(std::min(1.0, static_cast<double>(result.iterations) / 10.0), "Procrustes alignment");
    std::vector<double> updates(n);
    parallelFor(static_cast<std::int64_t>(n), threads,
                [&](std::int64_t i) { updates[i] = alignTo(configurations[i], mean, result.transforms[i]); }, 1);
    double largestUpdate = 0.0;
    for (const double update : updates) largestUpdate = std::max(largestUpdate, update);
    mean = meanConfiguration(configurations, threads);
    ++result.iterations;
    result.finalRotationUpdate = largestUpdate;
    result.sumOfSquaresPerIteration.push_back(procrustesSumOfSquares(configurations, mean, threads));
    converged = largestUpdate <= options.rotationTolerance;
  }

  result.rmsResidual.resize(n);
  parallelFor(static_cast<std::int64_t>(n), threads, [&](std::int64_t i) {
    result.rmsResidual[i] = std::sqrt(sumOfSquaredDistances(configurations[i], mean) / static_cast<double>(points));
  }, 1);
  result.mean = std::move(mean);
  result.aligned = std::move(configurations);
  progress.step(1.0, "Procrustes alignment");
  return result;
}

}  // namespace ms
