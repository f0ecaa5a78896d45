#include "core/conformal/sparse_spd_solver.h"

#include <cholmod.h>

#include <algorithm>
#include <string>

#include "core/common/errors.h"
#include "core/conformal/blas_policy.h"

namespace ms {

struct SurfaceSpdSolver::Impl {
  cholmod_common common;
  cholmod_sparse* matrix = nullptr;  // lower CSC, the caller's pattern
  cholmod_factor* factor = nullptr;
  bool factorized = false;

  Impl() {
    cholmod_start(&common);
    common.print = 0;  // the core never prints; failures are reported through the status
  }
  ~Impl() {
    cholmod_free_factor(&factor, &common);
    cholmod_free_sparse(&matrix, &common);
    cholmod_finish(&common);
  }
};

SurfaceSpdSolver::SurfaceSpdSolver(const ClosedSurfaceGraph& graph)
    : SurfaceSpdSolver(graph.vertexCount, graph.columnStart, graph.rowIndex) {}

SurfaceSpdSolver::SurfaceSpdSolver(int n, const std::vector<int>& columnStart, const std::vector<int>& rowIndex)
    : impl_(std::make_unique<Impl>()) {
  sparseSolverBlasDescription();  // applies the BLAS policy before the first call
  if (n <= 0 || static_cast<int>(columnStart.size()) != n + 1 ||
      columnStart.back() != static_cast<int>(rowIndex.size()))
    throw InvalidInputError("Sparse solver: a pattern of " + std::to_string(rowIndex.size()) + " entries with " +
                            std::to_string(columnStart.size()) + " column starts does not describe " +
                            std::to_string(n) + " columns.");
  cholmod_common& common = impl_->common;
  impl_->matrix = cholmod_allocate_sparse(n, n, rowIndex.size(), 1, 1, -1, CHOLMOD_REAL, &common);
  if (impl_->matrix == nullptr) throw NumericalError("CHOLMOD could not allocate the sparse system.");
  std::copy(columnStart.begin(), columnStart.end(), static_cast<int*>(impl_->matrix->p));
  std::copy(rowIndex.begin(), rowIndex.end(), static_cast<int*>(impl_->matrix->i));
  double* x = static_cast<double*>(impl_->matrix->x);
  std::fill(x, x + rowIndex.size(), 0.0);
  // A structurally valid SPD placeholder for the analysis (values do not matter to it).
  for (int v = 0; v < n; ++v) x[columnStart[v]] = 1.0;
  // AMD alone: on surface graphs it is close to METIS in fill and far cheaper to compute.
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_AMD;
  common.postorder = 1;
  common.supernodal = CHOLMOD_SUPERNODAL;
  impl_->factor = cholmod_analyze(impl_->matrix, &common);
  if (impl_->factor == nullptr || common.status != CHOLMOD_OK)
    throw NumericalError("CHOLMOD could not analyse the sparsity pattern of the surface graph.");
}

SurfaceSpdSolver::~SurfaceSpdSolver() = default;

bool SurfaceSpdSolver::factorize(const std::vector<double>& values) {
  impl_->factorized = false;
  if (values.size() != impl_->matrix->nzmax)
    throw InvalidInputError("Sparse solver: " + std::to_string(values.size()) + " values for a pattern of " +
                            std::to_string(impl_->matrix->nzmax) + " entries.");
  std::copy(values.begin(), values.end(), static_cast<double*>(impl_->matrix->x));
  {
    const auto lock = lockBlasIfNeeded();
    cholmod_factorize(impl_->matrix, impl_->factor, &impl_->common);
  }
  // CHOLMOD reports a matrix that is not positive definite through the status and `minor`.
  impl_->factorized = impl_->common.status == CHOLMOD_OK && impl_->factor->minor == impl_->factor->n;
  return impl_->factorized;
}

Eigen::MatrixXd SurfaceSpdSolver::solve(const Eigen::MatrixXd& rightHandSides) const {
  if (!impl_->factorized) throw NumericalError("A sparse solve was requested without a valid factorization.");
  const Eigen::Index n = static_cast<Eigen::Index>(impl_->factor->n);
  if (rightHandSides.rows() != n)
    throw InvalidInputError("Sparse solver: a right-hand side of " + std::to_string(rightHandSides.rows()) +
                            " rows for a system of " + std::to_string(n) + ".");
  cholmod_dense rhs;
  rhs.nrow = static_cast<size_t>(n);
  rhs.ncol = static_cast<size_t>(rightHandSides.cols());
  rhs.nzmax = rhs.nrow * rhs.ncol;
  rhs.d = rhs.nrow;
  rhs.x = const_cast<double*>(rightHandSides.data());  // read only: CHOLMOD returns a new matrix
  rhs.z = nullptr;
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* solution = nullptr;
  {
    const auto lock = lockBlasIfNeeded();
    solution = cholmod_solve(CHOLMOD_A, impl_->factor, &rhs, &impl_->common);
  }
  if (solution == nullptr) throw NumericalError("CHOLMOD could not solve the factorized system.");
  Eigen::MatrixXd x = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(solution->x), n, rightHandSides.cols());
  cholmod_free_dense(&solution, &impl_->common);
  return x;
}

}  // namespace ms
