#pragma once
// Group-wise refinement of the correspondence between the landmarks: the remesh vertices
// (semilandmarks) slide on each specimen's surface, the landmarks fixed and the map kept bijective,
// to lower the thin-plate bending energy of the deformation from the sample's Procrustes mean to
// the specimen. These are sliding semilandmarks (Bookstein, Med. Image Anal. 1, 1997; Gunz,
// Mitteroecker & Bookstein, "Semilandmarks in three dimensions", 2005), moved through a smooth
// diffeomorphism of the sphere instead of point by point, so the remesh stays a consistent,
// fold-free parameterization.
//
// One iteration (the caller loops; docs/correspondence.md "Group-wise refinement"):
//  1. the Procrustes mean of the remeshes, its landmarks, and the bending form of a smoothing
//     thin-plate spline on them (bendingEnergyAgainst): E(Y) = tr(Y^T B Y) over the specimen's
//     landmarks and semilandmarks Y, zero for every affine image of the mean;
//  2. per specimen (refineSpecimenStep): a tangent field on the sphere
//         v(y) = m(y) sum_k phi(|y - z_k|) P_y b_k,   m(y) = prod_j (1 - phi_rho(|y - c_j|)),
//     with Wendland kernels at the vertices z_k of a coarse icosphere and m vanishing exactly at
//     every landmark c_j (so v(c_j) = 0 bit for bit); the semilandmarks move by the surface's
//     differential times v, and b minimizes the linearized energy plus a small ridge (one
//     Gauss-Newton step of the sliding);
//  3. the specimen's sphere h(M) flows through -v (RK4, stationary field), which moves every
//     sampling point q to where the flow of v takes it: h' = psi^-1 o h; a step that folds a
//     triangle (sphere_folds.h) or does not lower the energy is halved (and refused after
//     `maxHalvings`).
#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "core/common/progress.h"
#include "core/correspondence/sphere_kernel.h"
#include "core/correspondence/sphere_resampling.h"
#include "core/mesh/sphere_folds.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct GroupwiseRefinementOptions {
  int iterations = 3;
  int basisLevel = 3;              // icosphere level of the field's centres z_k (642 at level 3)
  double basisWidthFactor = 3.5;   // kernel support / centre spacing
  double landmarkMaskFactor = 0.7; // mask radius rho / centre spacing
  int slidingLevel = 4;            // the semilandmarks of the energy: this icosphere level's vertices (capped
                                   // by the sampling level; the form is dense, (n + landmarks)^2)
  double smoothing = 0.5;          // the spline's smoothing weight / RMS radius of the mean (absorbs the
                                   // faceting of the surfaces, which the interpolating spline would bend to)
  double ridge = 1e-3;             // Tikhonov weight relative to the mean diagonal of the normal matrix
  double maxStepFactor = 0.5;      // largest move of one step / centre spacing
  int maxHalvings = 3;
  int procrustesIterations = 5;    // of the mean
};

// The sample mean of the remeshes and each remesh's similarity onto it: aligned = scale *
// rotation * (x - centre). The mean keeps the average RMS radius of the remeshes, so distances are
// in the specimens' units.
struct RefinementMean {
  std::vector<Vec3> mean;
  std::vector<Eigen::Matrix3d> rotations;
  std::vector<double> scales;
  std::vector<Vec3> centres;
  std::vector<double> distances;  // per remesh: RMS distance of its aligned vertices to the mean
};
RefinementMean refinementMean(const std::vector<const std::vector<Vec3>*>& remeshes, int procrustesIterations);


// RMS distance of `remesh` to `mean` after its optimal similarity (centre, rotation, scale).
double distanceToMean(const std::vector<Vec3>& remesh, const std::vector<Vec3>& mean);

// The smooth tangent field of step 2 (fixed centres and kernel; coefficients per step).
struct SlidingField {
  WendlandKernel kernel;           // of the centres
  WendlandKernel mask;             // phi_rho of the landmark mask
  std::vector<Vec3> centres;       // z_k
  std::vector<Vec3> coefficients;  // b_k, tangent at z_k
  std::vector<Vec3> fixedPoints;   // c_j
  Vec3 at(const Vec3& y) const;    // v(y) for unit y (zero at every fixed point, exactly)
};

// The field basis for `fixedPoints` (coefficients zero).
SlidingField makeSlidingField(const std::vector<Vec3>& fixedPoints, const GroupwiseRefinementOptions& options);

// Moves unit `points` by the flow of `scale * field` for unit time (RK4, `steps` steps).
void flowSlidingField(const SlidingField& field, double scale, int steps, std::vector<Vec3>& points);

// The bending energy of configurations against a reference (Bookstein 1989, with the smoothing term
// of Wahba 1990, "Spline models for observational data", ch. 2): for the thin-plate spline in 3D,
// kernel -|x - y|, with L = [G + lambda D, P; P^T, 0] on the reference (D = 1 at the sliding
// points, 0 at the fixed ones), B is the upper-left block of L^-1 and E(Y) = tr(Y^T B Y). B P = 0,
// so E is invariant under affine maps of Y, and E >= 0.
struct BendingEnergy {
  Eigen::MatrixXd form;  // B, (fixed + sliding)^2, fixed points first
  int fixedCount = 0;
  // E of the configuration: `fixed` points, then the first form.rows() - fixedCount of `sliding`.
  double operator()(const std::vector<Vec3>& fixed, const std::vector<Vec3>& sliding) const;
};
BendingEnergy bendingEnergyAgainst(const std::vector<Vec3>& fixedReference, const std::vector<Vec3>& slidingReference,
                                   double smoothing, int threads = 0, const Progress& progress = {});

// The landmark indices that every specimen has (the energy's fixed points).
std::vector<size_t> commonLandmarks(const std::vector<const std::vector<std::optional<Vec3>>*>& landmarks);

// The energy against `mean`: its semilandmarks are the first `count` vertices of the mean, its
// fixed points the average of the specimens' `common` landmarks, each carried by its specimen's
// similarity onto the mean; smoothing = smoothingFactor * the RMS radius of those semilandmarks.
BendingEnergy bendingEnergyAgainstMean(const RefinementMean& mean,
                                       const std::vector<const std::vector<std::optional<Vec3>>*>& landmarks,
                                       const std::vector<size_t>& common, int count, double smoothingFactor,
                                       int threads = 0, const Progress& progress = {});

struct RefinementStep {
  bool accepted = false;
  std::vector<Vec3> sphere;          // h'(M) (the input's when refused)
  SphereResamplingResult resampled;  // of h'(M) (empty when refused)
  SlidingField field;                // the accepted field (scaled), v; h' = flow of -v
  double energyBefore = 0.0, energyAfter = 0.0;  // bending energy against the mean
  int halvings = 0;
  int flowSteps = 0;
  SphereFoldReport folds;            // of the step: h(M) -> h'(M)
};

// One step of a specimen (steps 2-3 above). `sphere` is h(M) of `surface`, `remesh` its current
// remesh on `samplingSphere` (whose first vertices are the energy's semilandmarks), `landmarks`
// the specimen's landmarks of the energy's fixed points (3D), `basis` from makeSlidingField.
RefinementStep refineSpecimenStep(const TriangleMesh& surface, const std::vector<Vec3>& sphere,
                                  const std::vector<Vec3>& remesh, const std::vector<Vec3>& landmarks,
                                  const BendingEnergy& energy, const TriangleMesh& samplingSphere,
                                  const SlidingField& basis, const GroupwiseRefinementOptions& options,
                                  const Progress& progress = {});

}  // namespace ms
