#pragma once
// Generalized Procrustes analysis on the sphere: rotations only (no translation, no scaling).
//
// Minimizes sum_ij |R_i l_ij - c_j|^2 over rotations R_i (det +1) and unit consensus points c_j by
// alternating (i) orthogonal Procrustes of every specimen onto the consensus (Kabsch, no centring,
// determinant forced to +1) and (ii) c_j = normalize(sum_i R_i l_ij), until no rotation changes by
// more than `tolerance`. Every step lowers the objective, so the iteration converges.
//
// Canonical orientation of the consensus (the objective is invariant under one global rotation):
// after convergence the whole result is rotated so that the consensus of landmark `a` is +z and
// that of landmark `b` lies in the xz half-plane with x > 0, where a is the first landmark and b the
// first later landmark whose consensus is neither parallel nor antipodal to c_a (|c_a x c_b| > 1e-6).
//
// Missing landmarks (std::nullopt) are excluded from that specimen's fit and from that landmark's
// consensus sum, and do not count in the residuals. Every specimen needs two present landmarks that
// are neither equal nor antipodal (otherwise its rotation is undetermined) and every landmark must be
// present in at least one specimen.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

// [specimen][landmark]: unit vectors on S^2, std::nullopt where the landmark is missing.
using SphericalLandmarkSets = std::vector<std::vector<std::optional<Vec3>>>;

struct SphericalProcrustesOptions {
  int maxIterations = 1000;
  double tolerance = 1e-13;  // radians: stop when no specimen's rotation changes by more than this
  // Optional names for error messages (one per landmark / specimen); indices are used otherwise.
  std::vector<std::string> landmarkNames;
  std::vector<std::string> specimenNames;
};

struct SphericalProcrustesResult {
  std::vector<Eigen::Matrix3d> rotations;  // g_i, one per specimen, det +1
  std::vector<Vec3> consensus;             // c_j, unit, canonically oriented
  SphericalLandmarkSets aligned;           // g_i(l_ij), nullopt where missing
  std::vector<double> specimenResidual;    // mean geodesic distance |g_i(l_ij), c_j| (rad)
  double residual = 0.0;                   // mean over every present (i, j)
  double maxResidual = 0.0;                // largest single geodesic distance
  int iterations = 0;
  int canonicalFirst = 0;   // landmark sent to +z
  int canonicalSecond = 1;  // landmark put in the xz half-plane, x > 0
};

// Throws InvalidInputError for unequal landmark counts, non-unit points, a specimen without two
// usable landmarks or a landmark missing everywhere; NumericalError when it does not converge.
SphericalProcrustesResult alignSphericalLandmarks(const SphericalLandmarkSets& landmarks,
                                                  const SphericalProcrustesOptions& options = {},
                                                  const Progress& progress = {});

// The rotation R (det +1) minimizing sum_k |R from_k - to_k|^2 (Kabsch without centring).
Eigen::Matrix3d bestRotation(const std::vector<Vec3>& from, const std::vector<Vec3>& to);

// The condition each specimen must meet: two present landmarks with |l_a x l_b| > 1e-6 (neither
// equal nor antipodal), else its rotation is undetermined.
bool hasTwoIndependentLandmarks(const std::vector<std::optional<Vec3>>& points);

}  // namespace ms
