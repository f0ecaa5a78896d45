#pragma once
// Stiffness matrices on the pattern of a ClosedSurfaceGraph, and Dirichlet conditions that keep
// that pattern (so one symbolic factorization serves every system).
#include <Eigen/Core>
#include <vector>

#include "core/conformal/closed_surface_graph.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

// Cotangent Laplacian L (positive semidefinite: L_ij = -(cot a_ij + cot b_ij) / 2, L_ii = -sum_j
// L_ij), Pinkall & Polthier 1993. Returns false if a weight is not finite (degenerate triangle).
bool cotangentLaplacianValues(const TriangleMesh& mesh, const ClosedSurfaceGraph& graph, std::vector<double>& values);

// Graph (Tutte) Laplacian: weight 1 per edge. Always positive semidefinite; its Dirichlet solve
// gives a Tutte embedding (Tutte 1963), the fallback for meshes where cotangent weights fail.
void uniformLaplacianValues(const ClosedSurfaceGraph& graph, std::vector<double>& values);

// Raises every edge weight w_ij = -L_ij below `floorRelative` times the mean edge weight to that
// floor and recomputes the diagonal (row sums stay zero). With all weights positive, the Dirichlet
// solve with a convex fixed boundary is an embedding (Floater, "One-to-one piecewise linear
// mappings over triangulations", Math. Comp. 72, 2003), so the harmonic step cannot fold; negative
// cotangent weights (non-Delaunay edges) are what folds FLASH on poor triangulations. Returns the
// number of edges raised.
int clampEdgeWeights(const ClosedSurfaceGraph& graph, double floorRelative, std::vector<double>& values);

// Replaces the rows and columns of the `fixed` vertices by the identity (explicit zeros kept in the
// pattern) and moves their known values `fixedValues` (one row per fixed vertex) to the right-hand
// side `rhs` (n x columns, zero-initialized by the caller for free rows).
void applyDirichlet(const ClosedSurfaceGraph& graph, const std::vector<int>& fixed, const Eigen::MatrixXd& fixedValues,
                    std::vector<double>& values, Eigen::MatrixXd& rhs);

}  // namespace ms
