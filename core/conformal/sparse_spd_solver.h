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
  // Threads for the substitutions and the north-pole step's side-by-side factorization (default 1;
  // 0 = the hardware's). With two or more, independent subtrees of the elimination tree are
  // substituted side by side; the result is bit-identical to the sequential one (every entry gets
  // the same operations in the same order).
  void setSolveThreads(int threads);
  // Whether a solve may use a second thread.
  bool mayUseSecondThread() const;
  int solveThreads() const;
  // Share of the factor's entries that the two-thread schedule substitutes in parallel (0 when the
  // elimination tree offers no balanced split and the substitutions always run sequentially).
  double parallelSubstitutionShare() const;

  // A second solver with this one's pattern and symbolic analysis (no new ordering), e.g. to
  // factorize another matrix on the same pattern on another thread.
  std::unique_ptr<SurfaceSpdSolver> cloneAnalysis() const;
  // Exchanges the factorizations of two solvers of the same pattern (each keeps its thread settings).
  void swap(SurfaceSpdSolver& other) noexcept;

private:
  SurfaceSpdSolver() = default;
  void planSubstitutions();

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ms
