#include "core/conformal/mobius_centring.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "core/common/errors.h"

namespace ms {
namespace {

// The boost phi_c of the unit ball restricted to the sphere (|x| = 1), see the header.
Vec3 boost(const Vec3& x, const Vec3& c, double c2) {
  const double cx = c.dot(x);
  const Vec3 y = ((1.0 - c2) * x + 2.0 * (1.0 + cx) * c) / (1.0 + 2.0 * cx + c2);
  return y / y.norm();  // removes rounding drift off the sphere
}

}  // namespace

Vec3 weightedCentre(const std::vector<Vec3>& sphereVertices, const std::vector<double>& vertexAreas) {
  Vec3 sum = Vec3::Zero();
  double total = 0.0;
  for (size_t v = 0; v < sphereVertices.size(); ++v) {
    sum += vertexAreas[v] * sphereVertices[v];
    total += vertexAreas[v];
  }
  return sum / total;
}

MobiusCentringResult centreOnSphere(std::vector<Vec3>& sphereVertices, const std::vector<double>& vertexAreas,
                                    const MobiusCentringOptions& options) {
  if (sphereVertices.size() != vertexAreas.size())
    throw InvalidInputError("Möbius centring needs one area per vertex: got " + std::to_string(vertexAreas.size()) +
                            " areas for " + std::to_string(sphereVertices.size()) + " vertices.");
  double total = 0.0;
  for (size_t v = 0; v < vertexAreas.size(); ++v) {
    if (!(vertexAreas[v] >= 0.0) || !std::isfinite(vertexAreas[v]))
      throw InvalidInputError("Möbius centring: vertex " + std::to_string(v) + " has area " +
                              std::to_string(vertexAreas[v]) + "; areas must be finite and not negative.");
    total += vertexAreas[v];
  }
  if (!(total > 0.0)) throw InvalidInputError("Möbius centring: the vertex areas sum to zero.");

  MobiusCentringResult result;
  Vec3 centre = weightedCentre(sphereVertices, vertexAreas);
  result.initialCentreNorm = centre.norm();
  double norm = result.initialCentreNorm;
  std::vector<Vec3> trial(sphereVertices.size());
  while (norm > options.tolerance && result.iterations < options.maxIterations) {
    // Newton: G(c) ~ G(0) + J c with J = (2 / total) sum_v A_v (I - x_v x_v^T).
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
    for (size_t v = 0; v < sphereVertices.size(); ++v)
      jacobian -= vertexAreas[v] * sphereVertices[v] * sphereVertices[v].transpose();
    jacobian = 2.0 * (jacobian / total + Eigen::Matrix3d::Identity());
    Eigen::LDLT<Eigen::Matrix3d> ldlt(jacobian);
    Vec3 step = -ldlt.solve(centre);
    if (!step.allFinite())
      throw NumericalError("Möbius centring: the Newton system is singular (the map has collapsed to a point).");
    if (step.norm() > options.maxStepNorm) step *= options.maxStepNorm / step.norm();
    // Backtrack until the centre shrinks; the centre is a gradient of a convex energy in c
    // (hyperbolic barycentre), so a short enough boost always helps.
    double trialNorm = norm;
    Vec3 trialCentre;
    for (int halving = 0; halving < 30; ++halving) {
      const double c2 = step.squaredNorm();
      for (size_t v = 0; v < sphereVertices.size(); ++v) trial[v] = boost(sphereVertices[v], step, c2);
      trialCentre = weightedCentre(trial, vertexAreas);
      trialNorm = trialCentre.norm();
      if (trialNorm < norm) break;
      step *= 0.5;
    }
    ++result.iterations;
    if (!(trialNorm < norm)) break;
    sphereVertices.swap(trial);
    centre = trialCentre;
    norm = trialNorm;
  }
  result.finalCentreNorm = norm;
  result.converged = norm <= options.tolerance;
  if (!result.converged)
    throw NumericalError("Möbius centring did not reach |centre| <= " + std::to_string(options.tolerance) +
                         " (stopped at " + std::to_string(norm) + " after " + std::to_string(result.iterations) +
                         " iterations).");
  return result;
}

}  // namespace ms
