#pragma once
// Group-wise refinement of the correspondence between the landmarks: the remesh vertices
// (semilandmarks) slide on each specimen's sphere, the landmarks fixed and the map kept bijective,
// to lower the Procrustes distance of each remesh to the sample's mean. This is the sliding of
// semilandmarks along the surface that minimizes Procrustes distance (Bookstein, Med. Image Anal.
// 1, 1997; Gunz, Mitteroecker & Bookstein, "Semilandmarks in three dimensions", 2005), done
// through a smooth diffeomorphism of the sphere instead of per point, so the remesh stays a
// consistent, fold-free parameterization.
//
// One iteration (the caller loops; docs/correspondence.md "Group-wise refinement"), per specimen:
//  1. the target of its remesh vertices (groupwiseTargets): the average over the other specimens of
//     the landmark thin-plate spline from them to it, applied to their remesh vertices;
//  2. (refineSpecimenStep) the residual to the target is explained by a tangent field on the
//     sphere through the surface's differential at each sample (one Gauss-Newton step of the
//     sliding, the tangent-plane projection of the sliding semilandmark step): the field is
//         v(y) = m(y) sum_k phi(|y - z_k|) P_y b_k,   m(y) = prod_j (1 - phi_rho(|y - c_j|)),
//     with Wendland kernels at the vertices z_k of a coarse icosphere, and m vanishing exactly at
//     every landmark c_j (so v(c_j) = 0 bit for bit, and v = O(|y - c_j|^2) near it); the
//     coefficients b solve a ridge-regularized least-squares problem on a subset of the samples;
//  3. the specimen's sphere h(M) flows through -v (RK4, stationary field), which moves every
//     sampling point q to where the flow of v takes it: h' = psi^-1 o h; a step that folds a
//     triangle (sphere_folds.h) or does not lower the distance to the target is halved (and
//     refused after `maxHalvings`).
// refinementMean gives the Procrustes mean and distances the report shows beside it.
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
  double basisWidthFactor = 2.5;   // kernel support / centre spacing
  double landmarkMaskFactor = 2.0; // mask radius rho / centre spacing
  int fitLevel = 5;                // the samples the field is fitted on: this icosphere level's vertices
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

struct RefinementStep {
  bool accepted = false;
  std::vector<Vec3> sphere;          // h'(M) (the input's when refused)
  SphereResamplingResult resampled;  // of h'(M) (empty when refused)
  SlidingField field;                // the accepted field (scaled), v; h' = flow of -v
  double distanceBefore = 0.0, distanceAfter = 0.0;  // to the given mean
  int halvings = 0;
  int flowSteps = 0;
  SphereFoldReport folds;            // of the step: h(M) -> h'(M)
};

// Where the group wants the remesh vertices of specimen `index` (its own frame): the average over
// every other specimen l of the thin-plate spline on their common landmarks from l to `index`
// (Bookstein 1989), applied to l's remesh vertices. Needs 4 common landmarks (else l is left out).
std::vector<Vec3> groupwiseTargets(const std::vector<const std::vector<Vec3>*>& remeshes,
                                   const std::vector<const std::vector<std::optional<Vec3>>*>& landmarks, int index);

// RMS distance between corresponding points.
double rmsDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

// One step of a specimen towards `wanted` (steps 2-3 above). `sphere` is h(M) of `surface`,
// `remesh` its current remesh on `samplingSphere`; `basis` from makeSlidingField.
RefinementStep refineSpecimenStep(const TriangleMesh& surface, const std::vector<Vec3>& sphere,
                                  const std::vector<Vec3>& remesh, const std::vector<Vec3>& wanted,
                                  const TriangleMesh& samplingSphere, const SlidingField& basis,
                                  const GroupwiseRefinementOptions& options, const Progress& progress = {});

}  // namespace ms
