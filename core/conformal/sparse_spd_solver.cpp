#include "core/conformal/sparse_spd_solver.h"

#include <cholmod.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "core/conformal/blas_policy.h"

namespace ms {

struct SubstitutionSchedule;

struct SurfaceSpdSolver::Impl {
  cholmod_common common;
  cholmod_sparse* matrix = nullptr;  // lower CSC, the caller's pattern
  cholmod_factor* factor = nullptr;
  bool factorized = false;
  int solveThreads = 1;
  std::shared_ptr<const SubstitutionSchedule> schedule;  // null: the substitutions run sequentially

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
  planSubstitutions();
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
// A supernode's first rows are its own columns (contiguous in y); the rows below them are gathered
// into `below` once per supernode, updated there and scattered back, instead of one indirect
// access per factor entry. Every y entry receives the same operations in the same order, column
// by column and supernode by supernode, in the sequential and in the two-thread schedule below, so
// the bits depend on the factor alone.
struct SupernodeView {
  int first, columns, rows;
  const int* row;
  const double* block;
  SupernodeView(const cholmod_factor& factor, int s) {
    const int* super = static_cast<const int*>(factor.super);
    const int* rowStart = static_cast<const int*>(factor.pi);
    first = super[s];
    columns = super[s + 1] - first;
    rows = rowStart[s + 1] - rowStart[s];
    row = static_cast<const int*>(factor.s) + rowStart[s];
    // No values before the first factorization (the schedule is planned from the pattern alone).
    block = factor.x != nullptr ? static_cast<const double*>(factor.x) + static_cast<const int*>(factor.px)[s] : nullptr;
  }
  const double* column(int j) const { return block + static_cast<std::size_t>(j) * rows; }
};

// L y = b on supernode s: its own triangle, then the rows [begin, end) of its row list below it
// (begin >= columns). With updateOwn false only those rows are updated (the own columns are final).
void forwardSupernode(const SupernodeView& sn, FourColumns& y, FourValues* below, int begin, int end,
                      bool updateOwn) {
  FourValues* own = y.data() + sn.first;
  for (int i = begin; i < end; ++i) below[i - begin] = y[sn.row[i]];
  for (int j = 0; j < sn.columns; ++j) {
    const double* column = sn.column(j);
    FourValues& yj = own[j];
    if (updateOwn) {
      yj /= column[j];
      for (int i = j + 1; i < sn.columns; ++i) own[i] -= column[i] * yj;
    }
    const double* lower = column + begin;
    for (int i = 0; i < end - begin; ++i) below[i] -= lower[i] * yj;
  }
  for (int i = begin; i < end; ++i) y[sn.row[i]] = below[i - begin];
}

// L' x = y on supernode s (every row above its columns is final).
void backwardSupernode(const SupernodeView& sn, FourColumns& y, FourValues* below) {
  FourValues* own = y.data() + sn.first;
  for (int i = sn.columns; i < sn.rows; ++i) below[i - sn.columns] = y[sn.row[i]];
  for (int j = sn.columns - 1; j >= 0; --j) {
    const double* column = sn.column(j);
    FourValues sum = own[j];
    for (int i = j + 1; i < sn.columns; ++i) sum -= column[i] * own[i];
    const double* lower = column + sn.columns;
    for (int i = 0; i < sn.rows - sn.columns; ++i) sum -= lower[i] * below[i];
    own[j] = sum / column[j];
  }
}

}  // namespace

// Two-thread schedule of the substitutions on the supernodal elimination tree: disjoint subtrees
// (each a range of supernodes, CHOLMOD postorders them) go to two threads, the supernodes above
// them ("top") stay on one. A subtree's rows are touched only by its own supernodes, so the
// threads never share a row; a subtree supernode's updates of top rows are deferred to the
// sequential pass, which applies them in supernode order as the plain sequential sweep does.
struct SubstitutionSchedule {
  std::vector<signed char> owner;  // per supernode: -1 top, 0 or 1 the thread of its subtree
  std::vector<int> insideRows;     // per subtree supernode: its rows in its own subtree (a prefix)
  std::array<std::vector<int>, 2> supernodes;  // each thread's supernodes, ascending
  std::vector<int> top;                        // ascending
  double parallelShare = 0.0;                  // of the factor's entries, in the subtrees

  static std::optional<SubstitutionSchedule> plan(const cholmod_factor& factor) {
    const int count = static_cast<int>(factor.nsuper);
    const int* super = static_cast<const int*>(factor.super);
    std::vector<int> supernodeOf(factor.n);
    for (int s = 0; s < count; ++s)
      for (int c = super[s]; c < super[s + 1]; ++c) supernodeOf[c] = s;
    std::vector<int> parent(count, -1), firstInSubtree(count);
    std::vector<double> subtreeWork(count, 0.0);
    std::vector<std::vector<int>> children(count);
    std::vector<int> candidates;
    double total = 0.0;
    for (int s = 0; s < count; ++s) {
      const SupernodeView sn(factor, s);
      for (int i = sn.columns + 1; i < sn.rows; ++i)
        if (sn.row[i] <= sn.row[i - 1]) return std::nullopt;  // the deferral needs sorted rows
      subtreeWork[s] += static_cast<double>(sn.columns) * sn.rows;
      total += static_cast<double>(sn.columns) * sn.rows;
      if (sn.rows > sn.columns) {
        parent[s] = supernodeOf[sn.row[sn.columns]];
        if (parent[s] <= s) return std::nullopt;  // not postordered
        subtreeWork[parent[s]] += subtreeWork[s];
        children[parent[s]].push_back(s);
      } else {
        candidates.push_back(s);
      }
    }
    for (int s = 0; s < count; ++s) firstInSubtree[s] = children[s].empty() ? s : firstInSubtree[children[s].front()];
    // Split the heaviest subtree while it outweighs all the others together.
    SubstitutionSchedule schedule;
    schedule.owner.assign(count, -1);
    double topWork = 0.0;
    for (;;) {
      double sum = 0.0;
      int heaviest = -1;
      for (int c : candidates) {
        sum += subtreeWork[c];
        if (heaviest < 0 || subtreeWork[c] > subtreeWork[heaviest]) heaviest = c;
      }
      if (heaviest < 0 || subtreeWork[heaviest] <= 0.5 * sum) break;
      candidates.erase(std::find(candidates.begin(), candidates.end(), heaviest));
      candidates.insert(candidates.end(), children[heaviest].begin(), children[heaviest].end());
      topWork += subtreeWork[heaviest] - std::accumulate(children[heaviest].begin(), children[heaviest].end(), 0.0,
                                                         [&](double a, int c) { return a + subtreeWork[c]; });
      if (topWork > 0.3 * total) return std::nullopt;  // too little left to share
    }
    // Largest subtrees first, each to the less loaded thread.
    std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
      return subtreeWork[a] != subtreeWork[b] ? subtreeWork[a] > subtreeWork[b] : a < b;
    });
    std::array<double, 2> load{0.0, 0.0};
    for (int c : candidates) {
      const int thread = load[1] < load[0] ? 1 : 0;
      load[thread] += subtreeWork[c];
      const int end = super[c + 1];  // the subtree's columns are [super[firstInSubtree[c]], end)
      for (int s = firstInSubtree[c]; s <= c; ++s) schedule.owner[s] = static_cast<signed char>(thread);
      schedule.insideRows.resize(count, 0);
      for (int s = firstInSubtree[c]; s <= c; ++s) {
        const SupernodeView sn(factor, s);
        schedule.insideRows[s] = static_cast<int>(std::lower_bound(sn.row + sn.columns, sn.row + sn.rows, end) - sn.row);
      }
    }
    if (std::min(load[0], load[1]) < 0.2 * total) return std::nullopt;  // not worth a thread
    schedule.parallelShare = (load[0] + load[1]) / total;
    for (int s = 0; s < count; ++s)
      (schedule.owner[s] < 0 ? schedule.top : schedule.supernodes[schedule.owner[s]]).push_back(s);
    return schedule;
  }
};

namespace {

void sequentialSubstitution(const cholmod_factor& factor, FourColumns& y, FourColumns& below) {
  const int count = static_cast<int>(factor.nsuper);
  for (int s = 0; s < count; ++s) {
    const SupernodeView sn(factor, s);
    forwardSupernode(sn, y, below.data(), sn.columns, sn.rows, true);
  }
  for (int s = count - 1; s >= 0; --s) backwardSupernode(SupernodeView(factor, s), y, below.data());
}

void scheduledSubstitution(const cholmod_factor& factor, const SubstitutionSchedule& schedule, FourColumns& y,
                           std::array<FourColumns, 2>& below) {
  const int count = static_cast<int>(factor.nsuper);
  parallelFor(2, 2, [&](std::int64_t thread) {  // subtrees, their own rows only
    for (int s : schedule.supernodes[thread]) {
      const SupernodeView sn(factor, s);
      forwardSupernode(sn, y, below[thread].data(), sn.columns, schedule.insideRows[s], true);
    }
  }, 1);
  for (int s = 0; s < count; ++s) {  // in supernode order: top supernodes, deferred updates of top rows
    const SupernodeView sn(factor, s);
    if (schedule.owner[s] < 0)
      forwardSupernode(sn, y, below[0].data(), sn.columns, sn.rows, true);
    else if (schedule.insideRows[s] < sn.rows)
      forwardSupernode(sn, y, below[0].data(), schedule.insideRows[s], sn.rows, false);
  }
  for (auto s = schedule.top.rbegin(); s != schedule.top.rend(); ++s)
    backwardSupernode(SupernodeView(factor, *s), y, below[0].data());
  parallelFor(2, 2, [&](std::int64_t thread) {
    const std::vector<int>& mine = schedule.supernodes[thread];
    for (auto s = mine.rbegin(); s != mine.rend(); ++s)
      backwardSupernode(SupernodeView(factor, *s), y, below[thread].data());
  }, 1);
}

}  // namespace

void SurfaceSpdSolver::planSubstitutions() {
  if (std::optional<SubstitutionSchedule> planned = SubstitutionSchedule::plan(*impl_->factor))
    impl_->schedule = std::make_shared<const SubstitutionSchedule>(std::move(*planned));
}

void SurfaceSpdSolver::setSolveThreads(int threads) {
  impl_->solveThreads = threads > 0 ? threads : hardwareThreadCount();
}

bool SurfaceSpdSolver::mayUseSecondThread() const { return impl_->solveThreads >= 2; }

int SurfaceSpdSolver::solveThreads() const { return impl_->solveThreads; }

double SurfaceSpdSolver::parallelSubstitutionShare() const {
  return impl_->schedule != nullptr ? impl_->schedule->parallelShare : 0.0;
}

std::unique_ptr<SurfaceSpdSolver> SurfaceSpdSolver::cloneAnalysis() const {
  std::unique_ptr<SurfaceSpdSolver> clone(new SurfaceSpdSolver());
  clone->impl_ = std::make_unique<Impl>();
  Impl& copy = *clone->impl_;
  copy.common.nmethods = impl_->common.nmethods;
  copy.common.method[0].ordering = impl_->common.method[0].ordering;
  copy.common.postorder = impl_->common.postorder;
  copy.common.supernodal = impl_->common.supernodal;
  copy.matrix = cholmod_copy_sparse(impl_->matrix, &copy.common);
  copy.factor = cholmod_copy_factor(impl_->factor, &copy.common);
  if (copy.matrix == nullptr || copy.factor == nullptr || copy.common.status != CHOLMOD_OK)
    throw NumericalError("CHOLMOD could not copy the symbolic analysis of the surface graph.");
  copy.factorized = impl_->factorized;
  copy.solveThreads = impl_->solveThreads;
  copy.schedule = impl_->schedule;
  return clone;
}

void SurfaceSpdSolver::swap(SurfaceSpdSolver& other) noexcept {
  std::swap(impl_, other.impl_);
  std::swap(impl_->solveThreads, other.impl_->solveThreads);  // the thread setting stays with each solver
}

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
  std::array<FourColumns, 2> below;  // rows below a supernode's columns, one buffer per thread
  const bool twoThreads = impl_->schedule != nullptr && mayUseSecondThread();
  for (int t = 0; t < (twoThreads ? 2 : 1); ++t) below[t].resize(factor.maxesize);
  for (Eigen::Index first = 0; first < rightHandSides.cols(); first += 4) {
    const Eigen::Index width = std::min<Eigen::Index>(4, rightHandSides.cols() - first);
    for (Eigen::Index k = 0; k < n; ++k)
      for (int c = 0; c < 4; ++c) y[k][c] = c < width ? rightHandSides(permutation[k], first + c) : 0.0;
    if (twoThreads)
      scheduledSubstitution(factor, *impl_->schedule, y, below);
    else
      sequentialSubstitution(factor, y, below[0]);
    for (Eigen::Index k = 0; k < n; ++k)
      for (int c = 0; c < width; ++c) x(permutation[k], first + c) = y[k][c];
  }
  return x;
}

}  // namespace ms
