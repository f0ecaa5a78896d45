#pragma once
// The LDDMM kernel width chosen from the data by hold-out prediction on the sphere (K-fold
// cross-validation; Stone, "Cross-validatory choice and assessment of statistical predictions",
// J. R. Stat. Soc. B 36, 1974; for kernel interpolants, Rippa, Adv. Comput. Math. 11, 1999).
//
// For every candidate width and every specimen used, the specimen's present landmarks are split
// into K folds (the k-th present landmark is in fold k mod K). For each fold the geodesic is shot
// with the other landmarks only (shootSphereLandmarks), the held-out sources are flowed through
// it (flowOnSphere), and the geodesic distance from where they land to their consensus targets is
// the prediction error. The width with the smallest pooled root-mean-square error over every
// (specimen, held-out landmark) wins: the kernel that best predicts how the sphere moves between
// the landmarks, which is what the remeshes depend on. A width at which any shooting fails is not
// chosen. Deterministic: fixed folds, fixed specimen subset, sums in specimen order.
#include <functional>
#include <vector>

#include "core/common/progress.h"
#include "core/correspondence/sphere_lddmm.h"

namespace ms {

struct KernelSelectionOptions {
  // Candidate widths: these factors times the median nearest-neighbour chordal distance of the
  // consensus (the factor 2 is the former fixed rule), kept when <= maxWidth; geometric, ratio sqrt 2.
  std::vector<double> widthFactors = {1.0, 1.41421356237309505, 2.0, 2.82842712474619010, 4.0,
                                      5.65685424949238020, 8.0};
  double maxWidth = 4.0;  // chordal; 2 already spans the sphere
  int folds = 5;          // K (leave-one-out when a specimen has at most K landmarks)
  int maxSpecimens = 6;   // at most this many specimens, evenly spaced in the given order
  int stopAfterWorse = 2; // stop after this many consecutive candidates worse than the best
  int maxStepsWider = 1;  // the one-standard-error rule moves at most this many candidates wider
  SphereLddmmOptions lddmm;  // tolerances and step limits of the hold-out shootings (width ignored)
};

// The candidate widths for `consensus` (sorted, distinct).
std::vector<double> candidateKernelWidths(const std::vector<Vec3>& consensus, const KernelSelectionOptions& options);

// Which of `count` specimens the selection uses: min(count, maxSpecimens), evenly spaced (first and
// last included).
std::vector<int> kernelSelectionSpecimens(int count, int maxSpecimens);

// One specimen's hold-out errors at one width.
struct KernelHoldOutErrors {
  double sumSquaredError = 0.0;  // sum of squared geodesic errors (rad^2)
  double sumFourthPower = 0.0;   // sum of their squares (the spread of the squared errors)
  int predictions = 0;           // held-out landmarks predicted
  int failedShootings = 0;       // shootings that failed (NumericalError)
  int shootings = 0;
};

// `sources` -> `targets` are one specimen's present landmarks (unit vectors). Fewer than two
// landmarks: no prediction (all zero).
KernelHoldOutErrors kernelHoldOutErrors(const std::vector<Vec3>& sources, const std::vector<Vec3>& targets,
                                        double width, const KernelSelectionOptions& options);

struct KernelSelection {
  std::vector<double> widths;          // the candidates, ascending
  std::vector<double> rmsError;        // per width: pooled RMS hold-out error (rad); NaN: not evaluated
  std::vector<int> failedShootings;    // per width
  double width = 0.0;                  // the chosen one
  int chosen = -1;                     // its index
  int best = -1;                       // the index of the smallest error (chosen >= best)
  int specimens = 0;                   // specimens used
  int folds = 0;
  int predictions = 0;                 // held-out landmarks per evaluated width, summed over specimens
  int shootings = 0;
  double seconds = 0.0;
};

// Runs job(i) for i in [0, count), possibly on several threads (each job writes only its slot).
using ParallelFor = std::function<void(int count, const std::function<void(int index)>& job)>;

struct SpecimenLandmarkPairs {
  std::vector<Vec3> sources, targets;  // present landmarks: sphere images g_i(f_i(l_ij)) and c_j
};

// Evaluates the candidates in ascending order over the specimens of kernelSelectionSpecimens. The
// best is the one with the fewest failed hold-out shootings, then the smallest pooled mean squared
// error; the chosen one is the widest candidate, at most `maxStepsWider` candidates wider, with no
// more failures and a mean squared error within one standard error of the best's (the
// one-standard-error rule: the smoothest map whose prediction error cannot be told from the best). The pooled error is, in practice, unimodal in the
// width: once `stopAfterWorse` consecutive candidates are worse than the best so far, the wider ones
// are not evaluated (they cost the most: more landmarks in each kernel's support). NumericalError
// when every hold-out shooting failed.
KernelSelection selectKernelWidth(const std::vector<SpecimenLandmarkPairs>& specimens, const std::vector<Vec3>& consensus,
                                  const KernelSelectionOptions& options, const ParallelFor& parallelFor = {},
                                  const Progress& progress = {});

}  // namespace ms
