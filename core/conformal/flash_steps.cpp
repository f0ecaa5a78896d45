#include "core/conformal/flash_steps.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <numeric>

#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "core/conformal/linear_beltrami.h"
#include "core/conformal/surface_laplacian.h"

namespace ms {
namespace {

using Complex = std::complex<double>;

// Inverse stereographic projection from the north pole: z = 0 -> south pole, z -> inf -> north pole.
Vec3 liftFromNorthPole(const Complex& z) {
  const double r2 = std::norm(z);
  return Vec3(2.0 * z.real(), 2.0 * z.imag(), r2 - 1.0) / (1.0 + r2);
}

// Inverse of the stereographic projection from the south pole, w = (x, y) / (1 + z).
Vec3 liftFromSouthPole(double x, double y) {
  const double r2 = x * x + y * y;
  return Vec3(2.0 * x, 2.0 * y, 1.0 - r2) / (1.0 + r2);
}

int mostRegularTriangle(const TriangleMesh& surface) {
  int best = 0;
  double bestIrregularity = std::numeric_limits<double>::infinity();
  for (int t = 0; t < surface.triangleCount(); ++t) {
    const Triangle& tri = surface.triangles[t];
    const double e0 = (surface.vertices[tri[1]] - surface.vertices[tri[2]]).norm();
    const double e1 = (surface.vertices[tri[2]] - surface.vertices[tri[0]]).norm();
    const double e2 = (surface.vertices[tri[0]] - surface.vertices[tri[1]]).norm();
    const double perimeter = e0 + e1 + e2;
    const double irregularity = std::abs(e0 / perimeter - 1.0 / 3.0) + std::abs(e1 / perimeter - 1.0 / 3.0) +
                                std::abs(e2 / perimeter - 1.0 / 3.0);
    if (irregularity < bestIrregularity) {
      bestIrregularity = irregularity;
      best = t;
    }
  }
  return best;
}

double meanEdgeLength(const std::vector<Complex>& z, const Triangle& tri) {
  return (std::abs(z[tri[0]] - z[tri[1]]) + std::abs(z[tri[1]] - z[tri[2]]) + std::abs(z[tri[2]] - z[tri[0]])) / 3.0;
}

bool allFinite(const Eigen::MatrixXd& m) { return m.allFinite(); }

// Planar triangles (the big one excepted) whose orientation differs from the first one's.
int countPlanarFolds(const TriangleMesh& surface, int bigTriangle, const Eigen::MatrixXd& planar) {
  int positive = 0, negative = 0;
  for (int t = 0; t < surface.triangleCount(); ++t) {
    if (t == bigTriangle) continue;
    const Triangle& tri = surface.triangles[t];
    const Eigen::Vector2d p0 = planar.row(tri[0]).transpose();
    const Eigen::Vector2d u = planar.row(tri[1]).transpose() - p0, w = planar.row(tri[2]).transpose() - p0;
    const double cross = u.x() * w.y() - u.y() * w.x();
    if (cross > 0.0) ++positive; else ++negative;
  }
  return std::min(positive, negative);
}

// Floor of the edge weights, relative to their mean (see clampEdgeWeights).
constexpr double kWeightFloor = 1e-3;
// |mu| is kept below this so the Beltrami system stays elliptic on degenerate surface triangles.
constexpr double kMaxBeltramiNorm = 0.999;

}  // namespace

NorthPoleStepResult flashNorthPoleStep(const TriangleMesh& surface, const ClosedSurfaceGraph& graph,
                                       const std::function<SurfaceSpdSolver&()>& solver,
                                       const NorthPoleStepOptions& options) {
  NorthPoleStepResult result;
  const int n = surface.vertexCount();
  result.bigTriangle = mostRegularTriangle(surface);
  const Triangle& big = surface.triangles[result.bigTriangle];
  const std::vector<int> fixed(big.begin(), big.end());
  // The big triangle keeps its shape: p0 -> 0, p1 -> 1, p2 by its angle at p0.
  const Vec3 a = surface.vertices[big[1]] - surface.vertices[big[0]];
  const Vec3 b = surface.vertices[big[2]] - surface.vertices[big[0]];
  const double scale = b.norm() / a.norm();
  const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
  Eigen::MatrixXd fixedValues(3, 2);
  fixedValues << 0.0, 0.0, 1.0, 0.0, scale * std::cos(angle), scale * std::sin(angle);

  // Solves with the given weights on `system`; false when the matrix is not positive definite or
  // the map is not finite. `requireEmbedding`: also false when a planar triangle is folded.
  Eigen::MatrixXd planar;
  std::vector<double> values;
  const auto solveOn = [&](SurfaceSpdSolver& system, std::vector<double>& weights, Eigen::MatrixXd& map,
                           bool requireEmbedding) {
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
    applyDirichlet(graph, fixed, fixedValues, weights, rhs);
    if (!system.factorize(weights)) return false;
    map = system.solve(rhs);
    if (!allFinite(map)) return false;
    return !requireEmbedding || countPlanarFolds(surface, result.bigTriangle, map) == 0;
  };
  const auto solveWith = [&](bool requireEmbedding) { return solveOn(solver(), values, planar, requireEmbedding); };
  bool ok = false;
  if (cotangentLaplacianValues(surface, graph, values)) {
    // Negative cotangent weights (non-Delaunay edges) can fold the harmonic map; with every weight
    // positive it is an embedding (Floater 2003). The fallback for a folded map (with
    // clampWeightsWhenFolded) or for a cotangent system that cannot be solved.
    std::vector<double> clamped = values;
    int raised = 0;
    SurfaceSpdSolver& system = solver();
    if (options.clampWeightsWhenFolded && system.mayUseSecondThread())
      raised = clampEdgeWeights(graph, kWeightFloor, clamped);
    if (raised > 0) {
      // With a second core, the clamped system is factorized beside the cotangent one (on a copy
      // of the symbolic analysis), so a folded cotangent map costs no second factorization in
      // sequence. The map chosen, and its bits, are those of the sequential order.
      const std::unique_ptr<SurfaceSpdSolver> clampedSystem = system.cloneAnalysis();
      clampedSystem->setSolveThreads(1);
      Eigen::MatrixXd clampedPlanar;
      bool clampedOk = false;
      parallelFor(2, 2, [&](std::int64_t task) {
        if (task == 0)
          ok = solveOn(system, values, planar, true);
        else
          clampedOk = solveOn(*clampedSystem, clamped, clampedPlanar, true);
      }, 1);
      if (!ok && clampedOk) {
        system.swap(*clampedSystem);  // the refinement preconditions with the factor of the map used
        planar = std::move(clampedPlanar);
        result.clampedWeights = raised;
        ok = true;
      }
    } else {
      ok = solveWith(options.clampWeightsWhenFolded);
      if (!ok && (raised = clampEdgeWeights(graph, kWeightFloor, clamped)) > 0) {
        // (with nothing raised the same system would fail again)
        values = std::move(clamped);
        result.clampedWeights = raised;
        ok = solveWith(true);
      }
    }
  }
  if (!ok) {
    // Tutte's theorem: uniform weights with a fixed convex boundary embed a 3-connected planar
    // graph, whatever the geometry (degenerate triangles included).
    result.clampedWeights = 0;
    result.usedTutteFallback = true;
    uniformLaplacianValues(graph, values);
    if (!solveWith(false)) throw NumericalError("Neither the cotangent nor the uniform (Tutte) Laplacian could be solved.");
  }

  std::vector<Complex> z(n);
  Complex mean(0.0, 0.0);
  for (int v = 0; v < n; ++v) {
    z[v] = Complex(planar(v, 0), planar(v, 1));
    mean += z[v];
  }
  mean /= static_cast<double>(n);
  for (Complex& value : z) value -= mean;

  // FLASH's size balancing: the triangle nearest the origin (the south pole) and the big triangle
  // (around the north pole) should come out the same size on the sphere.
  int inner = -1;
  double innerSize = std::numeric_limits<double>::infinity();
  std::vector<double> radius(n);  // |z| once per vertex, not three hypot calls per triangle
  for (int v = 0; v < n; ++v) radius[v] = std::abs(z[v]);
  for (int t = 0; t < surface.triangleCount(); ++t) {
    if (t == result.bigTriangle) continue;
    const Triangle& tri = surface.triangles[t];
    const double size = radius[tri[0]] + radius[tri[1]] + radius[tri[2]];
    if (size < innerSize) {
      innerSize = size;
      inner = t;
    }
  }
  std::vector<Complex> southView(3);
  const Triangle& innerTri = surface.triangles[inner];
  for (int k = 0; k < 3; ++k) southView[k] = 1.0 / std::conj(z[innerTri[k]]);  // south-pole chart
  const double northSide = meanEdgeLength(z, big);
  const double southSide = meanEdgeLength(southView, {0, 1, 2});
  const double rescale = std::sqrt(northSide * southSide) / northSide;
  result.sphere.resize(n);
  for (int v = 0; v < n; ++v) result.sphere[v] = liftFromNorthPole(z[v] * rescale);
  return result;
}

SouthPoleStepResult flashSouthPoleStep(const TriangleMesh& surface, const ClosedSurfaceGraph& graph,
                                       double fixedFraction, std::vector<Vec3>& sphere) {
  const int n = surface.vertexCount();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto southFirst = [&](int u, int w) {
    return sphere[u].z() != sphere[w].z() ? sphere[u].z() < sphere[w].z() : u < w;
  };
  std::vector<PlanePoint> plane(n);
  for (int v = 0; v < n; ++v) plane[v] = PlanePoint(sphere[v].x(), sphere[v].y()) / (1.0 + sphere[v].z());
  std::vector<double> values;
  SouthPoleStepResult result;

  int count = std::clamp(static_cast<int>(std::lround(fixedFraction * n)), 3, n - 1);
  for (result.attempts = 1; result.attempts <= 3; ++result.attempts) {
    std::nth_element(order.begin(), order.begin() + (count - 1), order.end(), southFirst);
    // Only the free (northern) vertices are unknowns: the system is restricted to them, with the
    // fixed vertices' known values moved to the right-hand side.
    std::vector<int> freeIndex(n, -1);
    std::vector<char> isFixed(n, 0);
    for (int k = 0; k < count; ++k) isFixed[order[k]] = 1;
    // Only triangles with a free vertex enter the reduced system: mu and the stiffness are needed
    // on the cap alone.
    std::vector<int> capTriangles;
    for (int t = 0; t < surface.triangleCount(); ++t) {
      const Triangle& tri = surface.triangles[t];
      if (!isFixed[tri[0]] || !isFixed[tri[1]] || !isFixed[tri[2]]) capTriangles.push_back(t);
    }
    std::vector<std::complex<double>> mu = beltramiCoefficients(plane, surface, capTriangles);
    for (const int t : capTriangles) {
      std::complex<double>& m = mu[t];
      if (!(std::abs(m) <= kMaxBeltramiNorm)) m = std::isfinite(std::abs(m)) ? m * (kMaxBeltramiNorm / std::abs(m)) : 0.0;
    }
    linearBeltramiValues(plane, surface.triangles, mu, graph, capTriangles, values);
    std::vector<int> freeVertices;
    freeVertices.reserve(n - count);
    for (int v = 0; v < n; ++v)
      if (!isFixed[v]) {
        freeIndex[v] = static_cast<int>(freeVertices.size());
        freeVertices.push_back(v);
      }
    const int m = static_cast<int>(freeVertices.size());
    std::vector<int> columnStart(m + 1, 0), rowIndex;
    std::vector<double> reduced;
    rowIndex.reserve(values.size());
    reduced.reserve(values.size());
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
    for (int j = 0; j < n; ++j) {
      const int fj = freeIndex[j];
      if (fj >= 0) {
        columnStart[fj] = static_cast<int>(rowIndex.size());
        rowIndex.push_back(fj);
        reduced.push_back(values[graph.diagonalSlot(j)]);
      }
      for (int s = graph.columnStart[j] + 1; s < graph.columnStart[j + 1]; ++s) {
        const int i = graph.rowIndex[s];
        const int fi = freeIndex[i];
        if (fi >= 0 && fj >= 0) {
          rowIndex.push_back(fi);  // free ids keep the vertex order, so the entry stays lower
          reduced.push_back(values[s]);
        } else if (fi >= 0) {
          rhs.row(fi) -= values[s] * plane[j].transpose();
        } else if (fj >= 0) {
          rhs.row(fj) -= values[s] * plane[i].transpose();
        }
      }
    }
    columnStart[m] = static_cast<int>(rowIndex.size());
    SurfaceSpdSolver solver(m, columnStart, rowIndex);
    if (solver.factorize(reduced)) {
      const Eigen::MatrixXd mapped = solver.solve(rhs);
      if (allFinite(mapped)) {
        for (int k = 0; k < m; ++k) sphere[freeVertices[k]] = liftFromSouthPole(mapped(k, 0), mapped(k, 1));
        for (int v = 0; v < n; ++v)
          if (isFixed[v]) sphere[v] = liftFromSouthPole(plane[v].x(), plane[v].y());
        result.fixedVertices = count;
        return result;
      }
    }
    // FLASH's remedy for a failed solve: hold more vertices fixed.
    count = std::min(5 * count, n - 1);
  }
  throw NumericalError("The FLASH south-pole step (linear Beltrami solve) gave no finite map even with " +
                       std::to_string(count) + " fixed vertices.");
}

}  // namespace ms
