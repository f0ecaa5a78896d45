#pragma once
// Thin-plate spline in 3D with kernel U(r) = r (the biharmonic Green's function in R³) plus an affine
// part, interpolating landmarks exactly (Bookstein 1989, eq. 1-3, with U(r) = |r| for 3D):
//   f(x) = a + A x + Σ_i w_i |x − x_i|,
// solved from the bordered system  [K P; Pᵀ 0] [W; c] = [Y; 0],  K_ij = |x_i − x_j|, P_i = (1, x_i).
// The side conditions Pᵀ W = 0 make f exactly affine when the targets are an affine image.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct ThinPlateSplineOptions {
  // Two landmarks closer than this × the diagonal of the source landmarks' bounding box are
  // "coincident" and refused (the system would be singular).
  double coincidenceTolerance = 1e-9;
  // Refuse the fit when the interpolation error at a landmark exceeds this × the target diagonal.
  double interpolationTolerance = 1e-9;
};

struct ThinPlateSpline {
  std::vector<Vec3> sourceLandmarks;
  Eigen::MatrixX3d weights;                  // w_i, one row per landmark
  Eigen::Matrix<double, 4, 3> affine;        // rows: a (constant), then the rows of Aᵀ
  double maxLandmarkError = 0.0;             // max_i |f(x_i) − y_i| after the fit
  // −trace(Wᵀ K W) ≥ 0: −|r| is conditionally positive definite, so this is proportional to the
  // spline's bending energy (zero up to rounding for an affine map).
  double bendingEnergy = 0.0;

  Vec3 operator()(const Vec3& x) const;
};

// names (optional, same length as source) only make error messages readable.
// Throws InvalidInputError for fewer than 4 landmarks, coincident landmarks (naming them) or
// landmarks that are all coplanar (the affine part is then undetermined); NumericalError if the
// solved spline misses a landmark by more than the tolerance.
ThinPlateSpline fitThinPlateSpline(const std::vector<Vec3>& source, const std::vector<Vec3>& target,
                                   const std::vector<std::string>& names = {},
                                   const ThinPlateSplineOptions& options = {});

std::vector<Vec3> warpPoints(const ThinPlateSpline& spline, const std::vector<Vec3>& points,
                             const Progress& progress = {});

}  // namespace ms
