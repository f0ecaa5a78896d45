#include "core/analysis/procrustes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/errors.h"

namespace ms {
namespace {

double sumOfSquaredDistances(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).squaredNorm();
  return sum;
}

double procrustesSumOfSquares(const std::vector<std::vector<Vec3>>& configurations, const std::vector<Vec3>& mean) {
  double total = 0.0;
  for (const auto& c : configurations) total += sumOfSquaredDistances(c, mean);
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

std::vector<Vec3> meanConfiguration(const std::vector<std::vector<Vec3>>& configurations) {
  if (configurations.empty()) return {};
  std::vector<Vec3> mean(configurations.front().size(), Vec3::Zero());
  for (const auto& c : configurations) {
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] += c[k];
  }
  const double inverse = 1.0 / static_cast<double>(configurations.size());
  for (Vec3& m : mean) m *= inverse;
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
  for (std::size_t i = 1; i < n; ++i) alignTo(configurations[i], configurations[0], result.transforms[i]);
  std::vector<Vec3> mean = meanConfiguration(configurations);
  result.sumOfSquaresPerIteration.push_back(procrustesSumOfSquares(configurations, mean));

  bool converged = n == 1;
  while (!converged) {
    if (result.iterations >= options.maxIterations) {
      throw NumericalError("Generalized Procrustes alignment did not converge in " +
                           std::to_string(options.maxIterations) + " rounds (last rotation update " +
                           std::to_string(result.finalRotationUpdate) + ", tolerance " +
                           std::to_string(options.rotationTolerance) + ").");
    }
    progress.step(std::min(1.0, static_cast<double>(result.iterations) / 10.0), "Procrustes alignment");
    double largestUpdate = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      largestUpdate = std::max(largestUpdate, alignTo(configurations[i], mean, result.transforms[i]));
    }
    mean = meanConfiguration(configurations);
    ++result.iterations;
    result.finalRotationUpdate = largestUpdate;
    result.sumOfSquaresPerIteration.push_back(procrustesSumOfSquares(configurations, mean));
    converged = largestUpdate <= options.rotationTolerance;
  }

  result.rmsResidual.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    result.rmsResidual[i] = std::sqrt(sumOfSquaredDistances(configurations[i], mean) / static_cast<double>(points));
  }
  result.mean = std::move(mean);
  result.aligned = std::move(configurations);
  progress.step(1.0, "Procrustes alignment");
  return result;
}

}  // namespace ms
