#include "core/conformal/conformal_refinement.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace ms {
namespace {

using CornerWeights = std::vector<std::array<double, 3>>;  // cot(theta_k) / 2 per triangle corner

CornerWeights cotangentHalfWeights(const TriangleMesh& surface) {
  CornerWeights weights(surface.triangles.size());
  for (size_t t = 0; t < surface.triangles.size(); ++t) {
    const Triangle& tri = surface.triangles[t];
    const Vec3 e0 = surface.vertices[tri[2]] - surface.vertices[tri[1]];
    const Vec3 e1 = surface.vertices[tri[0]] - surface.vertices[tri[2]];
    const Vec3 e2 = surface.vertices[tri[1]] - surface.vertices[tri[0]];
    const double half = 0.5 / e0.cross(e1).norm();
    weights[t] = {-e1.dot(e2) * half, -e2.dot(e0) * half, -e0.dot(e1) * half};
  }
  return weights;
}

double conformalEnergy(const std::vector<Triangle>& triangles, const CornerWeights& w, const std::vector<Vec3>& f) {
  double energy = 0.0;
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Vec3& a = f[triangles[t][0]];
    const Vec3& b = f[triangles[t][1]];
    const Vec3& c = f[triangles[t][2]];
    const double dirichlet = 0.5 * (w[t][0] * (c - b).squaredNorm() + w[t][1] * (a - c).squaredNorm() +
                                    w[t][2] * (b - a).squaredNorm());
    energy += dirichlet - 0.5 * (b - a).cross(c - a).norm();
  }
  return energy;
}

// Gradient of E_C: the Laplacian term w (f_i - f_j) per edge and the area term -1/2 n x (f_k - f_j).
void conformalGradient(const std::vector<Triangle>& triangles, const CornerWeights& w, const std::vector<Vec3>& f,
                       Eigen::MatrixXd& gradient) {
  gradient.setZero(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    const Vec3 p[3] = {f[tri[0]], f[tri[1]], f[tri[2]]};
    const Vec3 normal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      const Vec3 edge = w[t][k] * (p[i] - p[j]);
      gradient.row(tri[i]) += edge.transpose();
      gradient.row(tri[j]) -= edge.transpose();
      gradient.row(tri[k]) -= 0.5 * normal.cross(p[j] - p[i]).transpose();
    }
  }
}

bool positivelyOriented(const std::vector<Triangle>& triangles, const std::vector<Vec3>& f, size_t t) {
  const Triangle& tri = triangles[t];
  return f[tri[0]].dot(f[tri[1]].cross(f[tri[2]])) > 0.0;
}

}  // namespace

double sphericalConformalEnergy(const TriangleMesh& surface, const std::vector<Vec3>& sphere) {
  return conformalEnergy(surface.triangles, cotangentHalfWeights(surface), sphere);
}

ConformalRefinementResult refineSphericalConformalMap(const TriangleMesh& surface,
                                                      const SurfaceSpdSolver& preconditioner,
                                                      const std::vector<int>& pinned, std::vector<Vec3>& sphere,
                                                      const ConformalRefinementOptions& options,
                                                      const Progress& progress) {
  const std::vector<Triangle>& triangles = surface.triangles;
  const CornerWeights weights = cotangentHalfWeights(surface);
  ConformalRefinementResult result;
  double energy = conformalEnergy(triangles, weights, sphere);
  result.initialEnergy = energy;
  std::vector<char> wasPositive(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) wasPositive[t] = positivelyOriented(triangles, sphere, t);

  const int n = static_cast<int>(sphere.size());
  Eigen::MatrixXd gradient;
  std::vector<Vec3> trial(sphere.size());
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    progress.step(static_cast<double>(iteration) / options.iterations, "refining the conformal map");
    conformalGradient(triangles, weights, sphere, gradient);
    for (int v = 0; v < n; ++v) {  // tangent part only: the constraint |f_v| = 1
      const Vec3 g = gradient.row(v).transpose();
      gradient.row(v) = (g - g.dot(sphere[v]) * sphere[v]).transpose();
    }
    for (int v : pinned) gradient.row(v).setZero();
    Eigen::MatrixXd direction = preconditioner.solve(-gradient);
    double slope = 0.0;
    for (int v = 0; v < n; ++v) {
      Vec3 d = direction.row(v).transpose();
      d -= d.dot(sphere[v]) * sphere[v];
      direction.row(v) = d.transpose();
      slope += d.dot(gradient.row(v).transpose());
    }
    for (int v : pinned) direction.row(v).setZero();
    ++result.iterations;
    if (!(slope < 0.0)) break;
    double step = 1.0, trialEnergy = energy;
    bool accepted = false;
    for (int halving = 0; halving <= options.maxHalvings && !accepted; ++halving, step *= 0.5) {
      for (int v = 0; v < n; ++v) trial[v] = (sphere[v] + step * direction.row(v).transpose()).normalized();
      trialEnergy = conformalEnergy(triangles, weights, trial);
      if (!(trialEnergy <= energy + 1e-4 * step * slope)) continue;
      accepted = true;
      for (size_t t = 0; t < triangles.size() && accepted; ++t)
        if (wasPositive[t] && !positivelyOriented(triangles, trial, t)) accepted = false;
    }
    if (!accepted) {
      ++result.rejectedSteps;
      break;
    }
    sphere.swap(trial);
    for (size_t t = 0; t < triangles.size(); ++t) wasPositive[t] = positivelyOriented(triangles, sphere, t);
    const double decrease = (energy - trialEnergy) / std::max(energy, 1e-300);
    energy = trialEnergy;
    if (decrease < options.relativeDecrease) break;
  }
  result.finalEnergy = energy;
  return result;
}

}  // namespace ms
