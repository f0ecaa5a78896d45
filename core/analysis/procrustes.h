#pragma once
// Generalized Procrustes analysis by rotation and translation only (sizes were already fixed to unit
// volume, so no scaling; proper rotations only, so no reflection). Gower 1975 / Rohlf & Slice 1990:
// align every configuration to the current mean, recompute the mean, repeat until the alignment no
// longer changes. The Procrustes sum of squares G = Σ_i Σ_k |x_ik − x̄_k|² is recorded each round.
#include <vector>

#include "core/analysis/rigid_alignment.h"
#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct ProcrustesOptions {
  // Converged when the largest rotation update of a round satisfies ‖R − I‖_F ≤ this.
  double rotationTolerance = 1e-10;
  int maxIterations = 100;  // rounds of "align all to the mean"; NumericalError when exceeded
  int threads = 1;          // specimens (and points of the mean) shared out; the same bits on any number
};

struct ProcrustesResult {
  std::vector<std::vector<Vec3>> aligned;  // aligned[i][k] = transforms[i].apply(input[i][k])
  std::vector<RigidTransform> transforms;  // from the input configuration to the aligned one
  std::vector<Vec3> mean;                  // mean of the aligned configurations (centroid at the origin)
  // Procrustes sum of squares G after the initial alignment to the first specimen (entry 0) and
  // after each round of aligning to the mean (entries 1..iterations).
  std::vector<double> sumOfSquaresPerIteration;
  std::vector<double> rmsResidual;  // per specimen: sqrt(mean_k |x_ik − x̄_k|²) at convergence
  int iterations = 0;
  double finalRotationUpdate = 0.0;  // ‖R − I‖_F of the last round's largest update
};

// All configurations must have the same number of points (> 0). They are taken by value so the
// caller can move them in; the aligned copies are moved into the result.
ProcrustesResult generalizedProcrustes(std::vector<std::vector<Vec3>> configurations,
                                       const ProcrustesOptions& options = {}, const Progress& progress = {});

// Mean of equally sized point sets, summed in index order (deterministic; the points are shared out
// over `threads`, each summed in configuration order, so the bits do not depend on it).
std::vector<Vec3> meanConfiguration(const std::vector<std::vector<Vec3>>& configurations, int threads = 1);

}  // namespace ms
