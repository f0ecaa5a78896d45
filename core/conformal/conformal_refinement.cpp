#include "core/conformal/conformal_refinement.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <functional>
#include <queue>

#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "core/mesh/sphere_folds.h"

namespace ms {
namespace {

using CornerWeights = std::vector<std::array<double, 3>>;  // cot(theta_k) / 2 per triangle corner
int resolvedThreads(int threads) { return threads > 0 ? threads : hardwareThreadCount(); }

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

// Tangent gradient of E_C at every vertex: per incident corner, the Laplacian terms w (f_v - f_u)
// of its two edges and the area term -1/2 n x (f_next - f_prev), summed in the fixed corner order
// (any thread count gives the same bits), then projected onto the sphere's tangent plane. Each
// corner recomputes its triangle's normal instead of reading a per-corner table: on a 50k-vertex
// mesh that table is larger than the L2 cache, and the gather through it cost twice the arithmetic.
void tangentConformalGradient(const std::vector<Triangle>& triangles, const ConformalRefinementSurface& prepared,
                              const std::vector<Vec3>& f, Eigen::MatrixXd& gradient, int threads) {
  const CornerWeights& w = prepared.cornerWeights;
  const int n = static_cast<int>(f.size());
  gradient.resize(n, 3);
  parallelFor(n, threads, [&](std::int64_t v) {
    Vec3 sum = Vec3::Zero();
    for (int s = prepared.stars.start[v]; s < prepared.stars.start[v + 1]; ++s) {
      const int t = prepared.stars.triangle(s), c = prepared.stars.corner(s);
      const int a = (c + 1) % 3, b = (c + 2) % 3;  // the corner's next and previous vertex
      const Triangle& tri = triangles[t];
      const Vec3& pc = f[tri[c]];
      const Vec3& pa = f[tri[a]];
      const Vec3& pb = f[tri[b]];
      const Vec3 normal = (f[tri[1]] - f[tri[0]]).cross(f[tri[2]] - f[tri[0]]).normalized();
      // Edge (c, a) is opposite corner b, edge (c, b) opposite corner a.
      sum += w[t][b] * (pc - pa) + w[t][a] * (pc - pb) - 0.5 * normal.cross(pb - pa);
    }
    const Vec3& x = f[v];
    gradient.row(v) = (sum - sum.dot(x) * x).transpose();
  });
}

bool positivelyOriented(const Triangle& tri, const std::vector<Vec3>& f) {
  return !isFoldedOnSphere(f[tri[0]], f[tri[1]], f[tri[2]]);
}

}  // namespace

double sphericalConformalEnergy(const TriangleMesh& surface, const std::vector<Vec3>& sphere) {
  const int threads = hardwareThreadCount();
  return conformalEnergy(surface.triangles, cotangentHalfWeights(surface, threads), sphere, threads);
}

ConformalRefinementSurface prepareConformalRefinement(const TriangleMesh& surface, int threads) {
  ConformalRefinementSurface prepared;
  prepared.cornerWeights = cotangentHalfWeights(surface, resolvedThreads(threads));
  // Gathering per-corner terms through the stars sums every vertex's gradient in a fixed order,
  // whatever the thread count.
  prepared.stars = vertexStars(surface.triangles, surface.vertexCount());
  return prepared;
}

ConformalRefinementResult refineSphericalConformalMap(const TriangleMesh& surface,
                                                      const ConformalRefinementSurface& prepared,
                                                      const SurfaceSpdSolver& preconditioner,
                                                      const std::vector<int>& pinned, std::vector<Vec3>& sphere,
                                                      const ConformalRefinementOptions& options,
                                                      const Progress& progress) {
  const int threads = resolvedThreads(options.threads);
  const std::vector<Triangle>& triangles = surface.triangles;
  const std::int64_t triangleCount = static_cast<std::int64_t>(triangles.size());
  const int n = static_cast<int>(sphere.size());
  if (prepared.cornerWeights.size() != triangles.size() || static_cast<int>(prepared.stars.start.size()) != n + 1)
    throw InvalidInputError("Conformal refinement: the prepared surface data is for another mesh.");
  const CornerWeights& weights = prepared.cornerWeights;
  ConformalRefinementResult result;
  double energy = conformalEnergy(triangles, weights, sphere, threads);
  result.initialEnergy = energy;
  std::vector<char> wasPositive(triangles.size());
  const auto recordOrientation = [&] {
    parallelFor(triangleCount, threads, [&](std::int64_t t) { wasPositive[t] = positivelyOriented(triangles[t], sphere); });
  };
  recordOrientation();

  // Triangles positive before and turned in `trial`, in index order, found on all threads.
  const auto turnedTriangles = [&](const std::vector<Vec3>& trialMap) {
    const std::int64_t chunks = (triangleCount + kMeshChunkSize - 1) / kMeshChunkSize;
    std::vector<std::vector<std::int64_t>> found(static_cast<size_t>(chunks));
    parallelForChunks(triangleCount, threads, [&](std::int64_t begin, std::int64_t end, std::int64_t chunk) {
      for (std::int64_t t = begin; t < end; ++t)
        if (wasPositive[t] && !positivelyOriented(triangles[t], trialMap)) found[chunk].push_back(t);
    });
    std::vector<std::int64_t> all;
    for (const std::vector<std::int64_t>& part : found) all.insert(all.end(), part.begin(), part.end());
    return all;
  };
  Eigen::MatrixXd gradient;
  std::vector<Vec3> trial(sphere.size());
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    progress.step(static_cast<double>(iteration) / options.iterations, "refining the conformal map");
    tangentConformalGradient(triangles, prepared, sphere, gradient, threads);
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
    // Fold-safe step: vertices of triangles that the trial would turn over keep their place
    // (rounds until no positive triangle turns), so one tight spot does not stall every vertex.
    // A step that would fold too many is shortened instead (the held-back set grows from fold to fold).
    std::vector<char> frozen(n, 0);
    double frozenSlope = 0.0;
    double step = 1.0, trialEnergy = energy;
    bool accepted = false;
    const int maxFrozen = std::max(1, static_cast<int>(options.maxFrozenFraction * n));
    for (int halving = 0; halving <= options.maxHalvings && !accepted; ++halving, step *= 0.5) {
      std::fill(frozen.begin(), frozen.end(), 0);
      frozenSlope = 0.0;
      int frozenCount = 0;
      parallelFor(n, threads, [&](std::int64_t v) {
        trial[v] = frozen[v] ? sphere[v] : Vec3((sphere[v] + step * direction.row(v).transpose()).normalized());
      });
      // Each round is one scan in triangle order that freezes the corners of every turned
      // triangle at once, so a later triangle is checked with the corners frozen before it. The
      // turned triangles are found on all threads first; then only they, and the later triangles
      // around a corner frozen on the way, are checked in order (a min-heap): the same frozen set,
      // in the same order, as the sequential scan. After the first round only the triangles around
      // a corner frozen in the round before can have turned (the others kept every corner since
      // they were last found positive).
      bool foldFree = false;
      std::vector<int> frozenInRound;
      for (int round = 0; round < options.freezeRounds && !foldFree && frozenCount <= maxFrozen; ++round) {
        foldFree = true;
        std::vector<std::int64_t> candidates;
        if (round == 0) {
          candidates = turnedTriangles(trial);
        } else {
          for (int v : frozenInRound)
            for (int c = prepared.stars.start[v]; c < prepared.stars.start[v + 1]; ++c)
              candidates.push_back(prepared.stars.triangle(c));
        }
        frozenInRound.clear();
        std::priority_queue<std::int64_t, std::vector<std::int64_t>, std::greater<std::int64_t>> pending(
            std::greater<std::int64_t>(), std::move(candidates));
        std::int64_t last = -1;
        while (!pending.empty()) {
          const std::int64_t t = pending.top();
          pending.pop();
          if (t == last) continue;
          last = t;
          if (!wasPositive[t] || positivelyOriented(triangles[t], trial)) continue;
          foldFree = false;
          for (int v : triangles[t]) {
            if (frozen[v]) continue;
            frozen[v] = 1;
            trial[v] = sphere[v];
            frozenSlope += direction.row(v).dot(gradient.row(v));
            ++frozenCount;
            frozenInRound.push_back(v);
            for (int c = prepared.stars.start[v]; c < prepared.stars.start[v + 1]; ++c)
              if (prepared.stars.triangle(c) > t) pending.push(prepared.stars.triangle(c));
          }
        }
      }
      if (!foldFree || frozenCount > maxFrozen || !(slope - frozenSlope < 0.0)) continue;
      trialEnergy = conformalEnergy(triangles, weights, trial, threads);
      accepted = trialEnergy <= energy + 1e-4 * step * (slope - frozenSlope);
      if (accepted) result.frozenVertices += frozenCount;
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
