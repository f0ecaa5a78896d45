// SurfaceSpdSolver (CHOLMOD supernodal Cholesky) against the matrix itself.
#include <gtest/gtest.h>

#include "conformal_test_meshes.h"
#include "core/common/errors.h"
#include "core/conformal/blas_policy.h"
#include "core/conformal/closed_surface_graph.h"
#include "core/conformal/flash_steps.h"
#include "core/runtime_tuning/runtime_tuning.h"
#include "core/conformal/sparse_spd_solver.h"
#include "core/conformal/surface_laplacian.h"
#include "core/mesh/icosphere.h"

#include <cstring>

namespace ms {
namespace {

// The north-step matrix: cotangent Laplacian of a bumpy sphere with three Dirichlet rows.
std::vector<double> northStepMatrix(const TriangleMesh& mesh, const ClosedSurfaceGraph& graph) {
  std::vector<double> values;
  EXPECT_TRUE(cotangentLaplacianValues(mesh, graph, values));
  Eigen::MatrixXd fixedValues = Eigen::MatrixXd::Zero(3, 2), rhs = Eigen::MatrixXd::Zero(graph.vertexCount, 2);
  applyDirichlet(graph, {mesh.triangles[0][0], mesh.triangles[0][1], mesh.triangles[0][2]}, fixedValues, values, rhs);
  return values;
}

// A x from the lower-triangular pattern, independently of any factorization.
Eigen::MatrixXd multiply(const ClosedSurfaceGraph& graph, const std::vector<double>& values, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(x.rows(), x.cols());
  for (int j = 0; j < graph.vertexCount; ++j)
    for (int s = graph.columnStart[j]; s < graph.columnStart[j + 1]; ++s) {
      const int i = graph.rowIndex[s];
      y.row(i) += values[s] * x.row(j);
      if (i != j) y.row(j) += values[s] * x.row(i);
    }
  return y;
}

TEST(SurfaceSpdSolver, SolutionHasATinyResidual) {
  const TriangleMesh mesh = test::bumpySphere(5, 0.2);  // 10,242 vertices
  const ClosedSurfaceGraph graph = buildClosedSurfaceGraph(mesh);
  const std::vector<double> values = northStepMatrix(mesh, graph);
  SurfaceSpdSolver solver(graph);
  ASSERT_TRUE(solver.factorize(values));
  for (int columns : {1, 2, 3, 4, 5, 9}) {  // the substitution works in groups of four
    Eigen::MatrixXd b(graph.vertexCount, columns);
    for (int v = 0; v < graph.vertexCount; ++v)
      for (int j = 0; j < columns; ++j) b(v, j) = mesh.vertices[v][j % 3] + 0.5 * j;
    const Eigen::MatrixXd x = solver.solve(b);
    EXPECT_LT((multiply(graph, values, x) - b).norm(), 1e-10 * b.norm()) << columns << " right-hand sides";
  }
  // Refactorizing with new values reuses the analysis.
  std::vector<double> scaled = values;
  for (double& value : scaled) value *= 4.0;
  ASSERT_TRUE(solver.factorize(scaled));
  const Eigen::MatrixXd b = Eigen::MatrixXd::Ones(graph.vertexCount, 2);
  EXPECT_LT((multiply(graph, scaled, solver.solve(b)) - b).norm(), 1e-10 * b.norm());
}

bool sameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(SurfaceSpdSolver, SubstitutionIsBitIdenticalOnTwoThreads) {
  const TriangleMesh mesh = test::bumpySphere(5, 0.2);
  const ClosedSurfaceGraph graph = buildClosedSurfaceGraph(mesh);
  const std::vector<double> values = northStepMatrix(mesh, graph);
  SurfaceSpdSolver solver(graph);
  ASSERT_TRUE(solver.factorize(values));
  // The schedule really shares the work (else both runs would be the sequential sweep).
  EXPECT_GT(solver.parallelSubstitutionShare(), 0.5);
  for (int columns : {3, 6}) {
    Eigen::MatrixXd b(graph.vertexCount, columns);
    for (int v = 0; v < graph.vertexCount; ++v)
      for (int j = 0; j < columns; ++j) b(v, j) = std::sin(3.0 * mesh.vertices[v][j % 3] + j);
    solver.setSolveThreads(1);
    const Eigen::MatrixXd sequential = solver.solve(b);
    solver.setSolveThreads(2);
    ASSERT_TRUE(solver.mayUseSecondThread());
    const Eigen::MatrixXd parallel = solver.solve(b);
    EXPECT_TRUE(sameBits(sequential, parallel)) << columns << " right-hand sides";
    EXPECT_LT((multiply(graph, values, parallel) - b).norm(), 1e-10 * b.norm());
  }
}

TEST(SurfaceSpdSolver, ClonedAnalysisFactorizesAndSwapsLikeTheOriginal) {
  const TriangleMesh mesh = test::bumpySphere(4, 0.2);
  const ClosedSurfaceGraph graph = buildClosedSurfaceGraph(mesh);
  const std::vector<double> values = northStepMatrix(mesh, graph);
  std::vector<double> scaled = values;
  for (double& value : scaled) value *= 3.0;
  SurfaceSpdSolver solver(graph);
  ASSERT_TRUE(solver.factorize(values));
  const std::unique_ptr<SurfaceSpdSolver> clone = solver.cloneAnalysis();
  ASSERT_TRUE(clone->factorize(values));
  const Eigen::MatrixXd b = Eigen::MatrixXd::Ones(graph.vertexCount, 2);
  EXPECT_TRUE(sameBits(solver.solve(b), clone->solve(b)));
  ASSERT_TRUE(clone->factorize(scaled));
  solver.swap(*clone);
  EXPECT_LT((multiply(graph, scaled, solver.solve(b)) - b).norm(), 1e-10 * b.norm());
  EXPECT_LT((multiply(graph, values, clone->solve(b)) - b).norm(), 1e-10 * b.norm());
}

// The north-pole step factorizes the clamped fallback system beside the cotangent one when the
// solver may use two threads; the map, the weights used and the factor left for the refinement
// must be those of the one-thread order, bit for bit.
TEST(FlashNorthPoleStep, SameResultWhenTheFallbackIsFactorizedBeside) {
  for (const double amplitude : {0.5, 0.9}) {  // 0.9: the cotangent map folds, the clamped one is used
    const TriangleMesh mesh = test::bumpySphere(5, amplitude);
    const ClosedSurfaceGraph graph = buildClosedSurfaceGraph(mesh);
    SurfaceSpdSolver one(graph), two(graph);
    one.setSolveThreads(1);
    two.setSolveThreads(2);
    const NorthPoleStepResult a = flashNorthPoleStep(mesh, graph, [&]() -> SurfaceSpdSolver& { return one; });
    const NorthPoleStepResult b = flashNorthPoleStep(mesh, graph, [&]() -> SurfaceSpdSolver& { return two; });
    EXPECT_EQ(a.clampedWeights, b.clampedWeights);
    if (amplitude > 0.8) {
      EXPECT_GT(b.clampedWeights, 0);
    }
    ASSERT_EQ(a.sphere.size(), b.sphere.size());
    EXPECT_EQ(std::memcmp(a.sphere.data(), b.sphere.data(), a.sphere.size() * sizeof(Vec3)), 0) << amplitude;
    const Eigen::MatrixXd rhs = Eigen::MatrixXd::Ones(graph.vertexCount, 3);
    EXPECT_TRUE(sameBits(one.solve(rhs), two.solve(rhs))) << "the factor kept for the refinement, " << amplitude;
    EXPECT_EQ(two.solveThreads(), 2);
  }
}

TEST(VertexGraphPattern, IsTheCheckedGraphsPattern) {
  for (const TriangleMesh& mesh : {test::bumpySphere(4, 0.2), makeIcosphere(3)}) {
    const VertexGraphPattern pattern = vertexGraphPattern(mesh);
    const ClosedSurfaceGraph graph = buildClosedSurfaceGraph(mesh);
    EXPECT_EQ(pattern.vertexCount, graph.vertexCount);
    EXPECT_EQ(pattern.columnStart, graph.columnStart);
    EXPECT_EQ(pattern.rowIndex, graph.rowIndex);
  }
}

TEST(VertexGraphPattern, RefusesACornerThatNamesNoVertex) {
  TriangleMesh mesh = makeIcosphere(1);
  mesh.triangles[5][1] = mesh.vertexCount();
  EXPECT_THROW(vertexGraphPattern(mesh), InvalidInputError);
}

TEST(InlineOpenMpRegions, AreTheOnesCholmodCallsInThisProgram) {
  // The test executable links the runtime tuning, like morphosphere-cli: CHOLMOD's regions run
  // inline, OpenBLAS one thread per call, and the map's report says so.
  EXPECT_TRUE(openMpRegionsRunInline());
  EXPECT_NE(sparseSolverBlasDescription().find("OpenMP regions inline"), std::string::npos)
      << sparseSolverBlasDescription();
  if (sparseSolverBlasDescription().find("OpenBLAS") != std::string::npos) {
    EXPECT_NE(sparseSolverBlasDescription().find("1 thread per call"), std::string::npos) << sparseSolverBlasDescription();
  }
}

TEST(SurfaceSpdSolver, ReportsAMatrixThatIsNotPositiveDefinite) {
  const TriangleMesh mesh = test::bumpySphere(3, 0.2);
  const ClosedSurfaceGraph graph = buildClosedSurfaceGraph(mesh);
  std::vector<double> values = northStepMatrix(mesh, graph);
  for (double& value : values) value = -value;
  SurfaceSpdSolver solver(graph);
  EXPECT_FALSE(solver.factorize(values));
  EXPECT_THROW(solver.solve(Eigen::MatrixXd::Ones(graph.vertexCount, 1)), NumericalError);
}

TEST(SurfaceSpdSolver, RefusesMismatchedSizes) {
  const TriangleMesh mesh = test::bumpySphere(2, 0.2);
  const ClosedSurfaceGraph graph = buildClosedSurfaceGraph(mesh);
  SurfaceSpdSolver solver(graph);
  EXPECT_THROW(solver.factorize(std::vector<double>(3, 1.0)), InvalidInputError);
  ASSERT_TRUE(solver.factorize(northStepMatrix(mesh, graph)));
  EXPECT_THROW(solver.solve(Eigen::MatrixXd::Ones(graph.vertexCount + 1, 1)), InvalidInputError);
}

}  // namespace
}  // namespace ms
