#pragma once
// Zero-mass-centre normalization of a spherical map by a Möbius transformation (Gu & Yau,
// "Genus zero surface conformal mapping and its application to brain surface mapping", IEEE TMI
// 23(8), 2004: the map is unique up to rotation once sum_v A_v f(v) = 0).
//
// Newton's method on the three-parameter family of Möbius boosts of the unit ball
//   phi_c(x) = ((1 - |c|^2) x + 2 (1 + <c, x>) c) / (1 + 2 <c, x> + |c|^2),  |x| = 1, |c| < 1,
// whose derivative at c = 0 is d phi / dc = 2 (I - x x^T); each step linearizes at the current map
// (composing boosts), so the iteration is Newton's method on the centre.
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct MobiusCentringOptions {
  double tolerance = 1e-10;   // stop when |sum A_v f_v| / sum A_v <= tolerance
  int maxIterations = 100;
  double maxStepNorm = 0.5;   // |c| of one boost is capped (damped Newton far from the solution)
};

struct MobiusCentringResult {
  double initialCentreNorm = 0.0;
  double finalCentreNorm = 0.0;
  int iterations = 0;
  bool converged = false;
};

// Moves the unit vectors `sphereVertices` (in place) by a Möbius transformation of the sphere so
// that their `vertexAreas`-weighted mean is the origin. Throws InvalidInputError when the sizes
// differ or the weights are not positive, NumericalError when it does not converge (all vertices
// in one point, or fewer than two distinct points cannot be centred).
MobiusCentringResult centreOnSphere(std::vector<Vec3>& sphereVertices, const std::vector<double>& vertexAreas,
                                    const MobiusCentringOptions& options = {});

// The area-weighted centre sum_v A_v f_v / sum_v A_v.
Vec3 weightedCentre(const std::vector<Vec3>& sphereVertices, const std::vector<double>& vertexAreas);

}  // namespace ms
