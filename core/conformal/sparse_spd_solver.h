#pragma once
// Sparse symmetric positive definite solves on the vertex graph of a closed surface: CHOLMOD's
// supernodal Cholesky, then our own triangular substitutions with its factor. A class because the symbolic analysis
// (fill-reducing ordering) is the expensive, reusable part: it is done once for the graph's
// pattern and every system on that pattern (harmonic map, Beltrami solve) only refactorizes.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "core/conformal/closed_surface_graph.h"

namespace ms {

class SurfaceSpdSolver {
public:
  // The pattern of `graph` (vertex graph plus diagonal).
  explicit SurfaceSpdSolver(const ClosedSurfaceGraph& graph);
  // Any lower-triangular CSC pattern whose column j starts with its diagonal entry.
  SurfaceSpdSolver(int size, const std::vector<int>& columnStart, const std::vector<int>& rowIndex);
  ~SurfaceSpdSolver();
  SurfaceSpdSolver(const SurfaceSpdSolver&) = delete;
  SurfaceSpdSolver& operator=(const SurfaceSpdSolver&) = delete;

  // values: lower-triangular entries aligned with the pattern's rowIndex. Returns false when the matrix is
  // not numerically positive definite (the factorization is then unusable).
  bool factorize(const std::vector<double>& values);
  // Solves with the last successful factorization; one column per right-hand side.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rightHandSides) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ms
