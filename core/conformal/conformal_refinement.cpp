#include "core/conformal/conformal_refinement.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "core/common/parallel_for.h"

namespace ms {
namespace {

using CornerWeights = std::vector<std::array<double, 3>>;  // cot(theta_k) / 2 per triangle corner

CornerWeights cotangentHalfWeights(const TriangleMesh& surface, int threads) {
  CornerWeights weights(surface.triangles.size());
  parallelFor(surface.triangleCount(), threads, [&](std::int64_t t) {
    const Triangle& tri = surface.triangles[t];
    const Vec3 e0 = surface.vertices[tri[2]] - surface.vertices[tri[1]];
    const Vec3 e1 = surface.vertices[tri[0]] - surface.vertices[tri[2]];
    const Vec3 e2 = surface.vertices[tri[1]] - surface.vertices[tri[0]];
    const double half = 0.5 / e0.cross(e1).norm();
    weights[t] = {-e1.dot(e2) * half, -e2.dot(e0) * half, -e0.dot(e1) * half};
  });
  return weights;
}

double triangleEnergy(const Triangle& tri, const std::array<double, 3>& w, const std::vector<Vec3>& f) {
  const Vec3& a = f[tri[0]];
  const Vec3& b = f[tri[1]];
  const Vec3& c = f[tri[2]];
  const double dirichlet =
      0.5 * (w[0] * (c - b).squaredNorm() + w[1] * (a - c).squaredNorm() + w[2] * (b - a).squaredNorm());
  return dirichlet - 0.5 * (b - a).cross(c - a).norm();
}

double conformalEnergy(const std::vector<Triangle>& triangles, const CornerWeights& w, const std::vector<Vec3>& f,
                       int threads) {
  return parallelSum(static_cast<std::int64_t>(triangles.size()), threads,
                     [&](std::int64_t t) { return triangleEnergy(triangles[t], w[t], f); });
}

// Corners incident to each vertex, in (triangle, corner) order: gathering per-corner terms through
// it sums every vertex's gradient in a fixed order whatever the thread count.
struct VertexCorners {
  std::vector<int> start;   // vertexCount + 1
  std::vector<int> corner;  // 3 t + k
};

VertexCorners vertexCorners(const std::vector<Triangle>& triangles, int vertexCount) {
  VertexCorners result;
  result.start.assign(vertexCount + 1, 0);
  for (const Triangle& tri : triangles)
    for (int v : tri) ++result.start[v + 1];
  for (int v = 0; v < vertexCount; ++v) result.start[v + 1] += result.start[v];
  result.corner.resize(3 * triangles.size());
  std::vector<int> fill(result.start.begin(), result.start.end() - 1);
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) result.corner[fill[triangles[t][k]]++] = static_cast<int>(3 * t + k);
  return result;
}

// Gradient of E_C: the Laplacian term w (f_i - f_j) per edge and the area term -1/2 n x (f_k - f_j),
// first per triangle corner, then gathered per vertex.
void conformalGradient(const std::vector<Triangle>& triangles, const CornerWeights& w, const VertexCorners& corners,
                       const std::vector<Vec3>& f, std::vector<Vec3>& cornerTerms, Eigen::MatrixXd& gradient,
                       int threads) {
  cornerTerms.resize(3 * triangles.size());
  parallelFor(static_cast<std::int64_t>(triangles.size()), threads, [&](std::int64_t t) {
    const Triangle& tri = triangles[t];
    const Vec3 p[3] = {f[tri[0]], f[tri[1]], f[tri[2]]};
    const Vec3 normal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    Vec3 term[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      const Vec3 edge = w[t][k] * (p[i] - p[j]);
      term[i] += edge;
      term[j] -= edge;
      term[k] -= 0.5 * normal.cross(p[j] - p[i]);
    }
    for (int k = 0; k < 3; ++k) cornerTerms[3 * t + k] = term[k];
  });
  const int n = static_cast<int>(f.size());
  gradient.resize(n, 3);
  parallelFor(n, threads, [&](std::int64_t v) {
    Vec3 sum = Vec3::Zero();
    for (int s = corners.start[v]; s < corners.start[v + 1]; ++s) sum += cornerTerms[corners.corner[s]];
    gradient.row(v) = sum.transpose();
  });
}

bool positivelyOriented(const Triangle& tri, const std::vector<Vec3>& f) {
  return f[tri[0]].dot(f[tri[1]].cross(f[tri[2]])) > 0.0;
}

}  // namespace

double sphericalConformalEnergy(const TriangleMesh& surface, const std::vector<Vec3>& sphere) {
  const int threads = hardwareThreadCount();
  return conformalEnergy(surface.triangles, cotangentHalfWeights(surface, threads), sphere, threads);
}

ConformalRefinementResult refineSphericalConformalMap(const TriangleMesh& surface,
                                                      const SurfaceSpdSolver& preconditioner,
                                                      const std::vector<int>& pinned, std::vector<Vec3>& sphere,
                                                      const ConformalRefinementOptions& options,
                                                      const Progress& progress) {
  const int threads = options.threads > 0 ? options.threads : hardwareThreadCount();
  const std::vector<Triangle>& triangles = surface.triangles;
  const std::int64_t triangleCount = static_cast<std::int64_t>(triangles.size());
  const int n = static_cast<int>(sphere.size());
  const CornerWeights weights = cotangentHalfWeights(surface, threads);
  const VertexCorners corners = vertexCorners(triangles, n);
  ConformalRefinementResult result;
  double energy = conformalEnergy(triangles, weights, sphere, threads);
  result.initialEnergy = energy;
  std::vector<char> wasPositive(triangles.size());
  const auto recordOrientation = [&] {
    parallelFor(triangleCount, threads, [&](std::int64_t t) { wasPositive[t] = positivelyOriented(triangles[t], sphere); });
  };
  recordOrientation();

  Eigen::MatrixXd gradient;
  std::vector<Vec3> cornerTerms;
  std::vector<Vec3> trial(sphere.size());
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    progress.step(static_cast<double>(iteration) / options.iterations, "refining the conformal map");
    conformalGradient(triangles, weights, corners, sphere, cornerTerms, gradient, threads);
    parallelFor(n, threads, [&](std::int64_t v) {  // tangent part only: the constraint |f_v| = 1
      const Vec3 g = gradient.row(v).transpose();
      gradient.row(v) = (g - g.dot(sphere[v]) * sphere[v]).transpose();
    });
    for (int v : pinned) gradient.row(v).setZero();
    Eigen::MatrixXd direction = preconditioner.solve(-gradient);
    for (int v : pinned) direction.row(v).setZero();
    const double slope = parallelSum(n, threads, [&](std::int64_t v) {
      Vec3 d = direction.row(v).transpose();
      d -= d.dot(sphere[v]) * sphere[v];
      direction.row(v) = d.transpose();
      return d.dot(gradient.row(v).transpose());
    });
    ++result.iterations;
    if (!(slope < 0.0)) break;
    double step = 1.0, trialEnergy = energy;
    bool accepted = false;
    for (int halving = 0; halving <= options.maxHalvings && !accepted; ++halving, step *= 0.5) {
      parallelFor(n, threads, [&](std::int64_t v) {
        trial[v] = (sphere[v] + step * direction.row(v).transpose()).normalized();
      });
      trialEnergy = conformalEnergy(triangles, weights, trial, threads);
      if (!(trialEnergy <= energy + 1e-4 * step * slope)) continue;
      const double newFolds = parallelSum(triangleCount, threads, [&](std::int64_t t) {
        return wasPositive[t] && !positivelyOriented(triangles[t], trial) ? 1.0 : 0.0;
      });
      accepted = newFolds == 0.0;
    }
    if (!accepted) {
      ++result.rejectedSteps;
      break;
    }
    sphere.swap(trial);
    recordOrientation();
    const double decrease = (energy - trialEnergy) / std::max(energy, 1e-300);
    energy = trialEnergy;
    if (decrease < options.relativeDecrease) break;
  }
  result.finalEnergy = energy;
  return result;
}

}  // namespace ms
