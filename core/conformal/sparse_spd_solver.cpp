#include "core/conformal/sparse_spd_solver.h"

#include <Eigen/CholmodSupport>
#include <algorithm>

#include "core/common/errors.h"

namespace ms {

struct SurfaceSpdSolver::Impl {
  Eigen::SparseMatrix<double> matrix;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> cholesky;
  bool factorized = false;
};

SurfaceSpdSolver::SurfaceSpdSolver(const ClosedSurfaceGraph& graph)
    : SurfaceSpdSolver(graph.vertexCount, graph.columnStart, graph.rowIndex) {}

SurfaceSpdSolver::SurfaceSpdSolver(int n, const std::vector<int>& columnStart, const std::vector<int>& rowIndex)
    : impl_(std::make_unique<Impl>()) {
  const int nonZeros = static_cast<int>(rowIndex.size());
  Eigen::SparseMatrix<double>& a = impl_->matrix;
  a.resize(n, n);
  a.resizeNonZeros(nonZeros);
  std::copy(columnStart.begin(), columnStart.end(), a.outerIndexPtr());
  std::copy(rowIndex.begin(), rowIndex.end(), a.innerIndexPtr());
  std::fill(a.valuePtr(), a.valuePtr() + nonZeros, 0.0);
  // A structurally valid SPD placeholder for the analysis (values do not matter to it).
  for (int v = 0; v < n; ++v) a.valuePtr()[columnStart[v]] = 1.0;
  cholmod_common& common = impl_->cholesky.cholmod();
  // AMD alone: on surface graphs it is close to METIS in fill and far cheaper to compute.
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_AMD;
  common.postorder = 1;
  common.print = 0;  // the core never prints; failures are reported through info()
  impl_->cholesky.setMode(Eigen::CholmodSupernodalLLt);
  impl_->cholesky.analyzePattern(a);
  if (impl_->cholesky.info() != Eigen::Success)
    throw NumericalError("CHOLMOD could not analyse the sparsity pattern of the surface graph.");
}

SurfaceSpdSolver::~SurfaceSpdSolver() = default;

bool SurfaceSpdSolver::factorize(const std::vector<double>& values) {
  Eigen::SparseMatrix<double>& a = impl_->matrix;
  std::copy(values.begin(), values.end(), a.valuePtr());
  impl_->cholesky.factorize(a);
  impl_->factorized = impl_->cholesky.info() == Eigen::Success;
  return impl_->factorized;
}

Eigen::MatrixXd SurfaceSpdSolver::solve(const Eigen::MatrixXd& rightHandSides) const {
  if (!impl_->factorized) throw NumericalError("A sparse solve was requested without a valid factorization.");
  Eigen::MatrixXd x = impl_->cholesky.solve(rightHandSides);
  return x;
}

}  // namespace ms
