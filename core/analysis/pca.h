#pragma once
// Principal component analysis of aligned shapes (each shape = one vector of 3·V coordinates
// x1, y1, z1, x2, …), through the n × n Gram matrix of the centred data so that it scales to hundreds
// of specimens with hundreds of thousands of coordinates (Cootes et al. 1995, appendix: "when there
// are fewer samples than dimensions"). With X_c the n × p centred data:
//   G = X_c X_cᵀ = U M Uᵀ,   covariance eigenvalues λ_j = μ_j / (n − 1),
//   unit directions v_j = X_cᵀ u_j / √μ_j,   scores s_ij = √μ_j · u_ij (= x_c,i · v_j).
// Sign convention: each component is oriented so that the specimen with the largest |score| has a
// positive score (the lowest specimen index among exact ties).
#include <vector>

#include <Eigen/Core>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct PcaOptions {
  // Components whose eigenvalue is ≤ this × the total variance are dropped (null directions; at
  // most n − 1 components ever remain because centring removes one dimension).
  double relativeEigenvalueTolerance = 1e-12;
  int directionCount = 3;  // unit directions v_j computed for the first this-many components
  int threads = 1;         // share the Gram matrix's slabs and the directions' blocks; same bits on any number
};

struct PcaResult {
  std::vector<Vec3> mean;
  std::vector<double> eigenvalues;        // λ_j, descending, sample covariance (divisor n − 1)
  std::vector<double> percent;            // 100 λ_j / total variance
  std::vector<double> cumulativePercent;  // running sum of percent
  double totalVariance = 0.0;             // trace of the covariance = Σ of all eigenvalues
  Eigen::MatrixXd scores;                 // n × components
  std::vector<std::vector<Vec3>> directions;  // v_j for j < min(directionCount, components), unit length

  int componentCount() const { return static_cast<int>(eigenvalues.size()); }
};

// shapes: n ≥ 1 shapes with the same number of points. Deterministic (fixed block order).
PcaResult shapePca(const std::vector<std::vector<Vec3>>& shapes, const PcaOptions& options = {},
                   const Progress& progress = {});

// mean + k·√λ_j·v_j: component j's shape at k standard deviations. Needs j < directions.size().
std::vector<Vec3> principalComponentShape(const PcaResult& pca, int component, double standardDeviations);

}  // namespace ms
