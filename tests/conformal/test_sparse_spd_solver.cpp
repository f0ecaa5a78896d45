// SurfaceSpdSolver (CHOLMOD supernodal Cholesky) against the matrix itself.
#include <gtest/gtest.h>

#include "conformal_test_meshes.h"
#include "core/common/errors.h"
#include "core/conformal/blas_policy.h"
#include "core/conformal/closed_surface_graph.h"
#include "core/runtime_tuning/runtime_tuning.h"
#include "core/conformal/sparse_spd_solver.h"
#include "core/conformal/surface_laplacian.h"
#include "core/mesh/icosphere.h"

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
