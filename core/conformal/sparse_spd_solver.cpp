#include "core/conformal/sparse_spd_solver.h"

#include <cholmod.h>

#include <algorithm>
#include <string>
#include <vector>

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
  if (!impl_->factor->is_super) throw NumericalError("CHOLMOD chose a simplicial factor; the solves need a supernodal one.");
}

SurfaceSpdSolver::~SurfaceSpdSolver() = default;

bool SurfaceSpdSolver::factorize(const std::vector<double>& values) {
  impl_->factorized = false;
  if (values.size() != impl_->matrix->nzmax)
    throw InvalidInputError("Sparse solver: " + std::to_string(values.size()) + " values for a pattern of " +
                            std::to_string(impl_->matrix->nzmax) + " entries.");
  std::copy(values.begin(), values.end(), static_cast<double*>(impl_->matrix->x));
  {
    const auto lock = prepareBlasCall();
    cholmod_factorize(impl_->matrix, impl_->factor, &impl_->common);
  }
  // CHOLMOD reports a matrix that is not positive definite through the status and `minor`.
  impl_->factorized = impl_->common.status == CHOLMOD_OK && impl_->factor->minor == impl_->factor->n;
  return impl_->factorized;
}

namespace {

// Four right-hand sides side by side, so one factor entry updates all of them in one vector step.
using FourValues = Eigen::Vector4d;
using FourColumns = std::vector<FourValues, Eigen::aligned_allocator<FourValues>>;  // one entry per row

// Forward and backward substitution with CHOLMOD's supernodal factor L (L L' = P A P'), written
// out instead of calling cholmod_solve: its per-supernode BLAS calls on blocks of a few columns
// cost more than the arithmetic (brain.ply, 3 right-hand sides: 9.5 ms there, 6.7 ms here).
// Column by column within each supernode, in a fixed order, so the bits do not depend on anything
// but the factor.
void supernodalSubstitution(const cholmod_factor& factor, FourColumns& y) {
  const int supernodes = static_cast<int>(factor.nsuper);
  const int* super = static_cast<const int*>(factor.super);
  const int* rowStart = static_cast<const int*>(factor.pi);
  const int* valueStart = static_cast<const int*>(factor.px);
  const int* rowIndex = static_cast<const int*>(factor.s);
  const double* values = static_cast<const double*>(factor.x);
  for (int s = 0; s < supernodes; ++s) {  // L y = b
    const int first = super[s], columns = super[s + 1] - first, rows = rowStart[s + 1] - rowStart[s];
    const int* row = rowIndex + rowStart[s];
    const double* block = values + valueStart[s];
    for (int j = 0; j < columns; ++j) {
      const double* column = block + static_cast<std::size_t>(j) * rows;
      FourValues& yj = y[first + j];
      yj /= column[j];
      for (int i = j + 1; i < rows; ++i) y[row[i]] -= column[i] * yj;
    }
  }
  for (int s = supernodes - 1; s >= 0; --s) {  // L' x = y
    const int first = super[s], columns = super[s + 1] - first, rows = rowStart[s + 1] - rowStart[s];
    const int* row = rowIndex + rowStart[s];
    const double* block = values + valueStart[s];
    for (int j = columns - 1; j >= 0; --j) {
      const double* column = block + static_cast<std::size_t>(j) * rows;
      FourValues sum = y[first + j];
      for (int i = j + 1; i < rows; ++i) sum -= column[i] * y[row[i]];
      y[first + j] = sum / column[j];
    }
  }
}

}  // namespace

Eigen::MatrixXd SurfaceSpdSolver::solve(const Eigen::MatrixXd& rightHandSides) const {
  if (!impl_->factorized) throw NumericalError("A sparse solve was requested without a valid factorization.");
  const cholmod_factor& factor = *impl_->factor;
  const Eigen::Index n = static_cast<Eigen::Index>(factor.n);
  if (rightHandSides.rows() != n)
    throw InvalidInputError("Sparse solver: a right-hand side of " + std::to_string(rightHandSides.rows()) +
                            " rows for a system of " + std::to_string(n) + ".");
  const int* permutation = static_cast<const int*>(factor.Perm);
  Eigen::MatrixXd x(n, rightHandSides.cols());
  FourColumns y(static_cast<std::size_t>(n));
  for (Eigen::Index first = 0; first < rightHandSides.cols(); first += 4) {
    const Eigen::Index width = std::min<Eigen::Index>(4, rightHandSides.cols() - first);
    for (Eigen::Index k = 0; k < n; ++k)
      for (int c = 0; c < 4; ++c) y[k][c] = c < width ? rightHandSides(permutation[k], first + c) : 0.0;
    supernodalSubstitution(factor, y);
    for (Eigen::Index k = 0; k < n; ++k)
      for (int c = 0; c < width; ++c) x(permutation[k], first + c) = y[k][c];
  }
  return x;
}

}  // namespace ms
