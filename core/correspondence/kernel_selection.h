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
  SphereLddmmOptions lddmm;  // tolerances and step limits of the hold-out shootings (width ignored)
};

// The candidate widths for `consensus` (sorted, distinct).
std::vector<double> candidateKernelWidths(const std::vector<Vec3>& consensus, const KernelSelectionOptions& options);

// Which of `count` specimens the selection uses: min(count, maxSpecimens), evenly spaced (first and
// last included).
std::vector<int> kernelSelectionSpecimens(int count, int maxSpecimens);

// One specimen's hold-out errors at every width.
struct KernelHoldOutErrors {
  std::vector<double> sumSquaredError;  // per width: sum of squared geodesic errors (rad^2)
  std::vector<int> predictions;         // per width: held-out landmarks predicted
  std::vector<int> failedShootings;     // per width: shootings that failed (NumericalError)
  int shootings = 0;
};

// `sources` -> `targets` are one specimen's present landmarks (unit vectors). Fewer than two
// landmarks: no prediction (all zero).
KernelHoldOutErrors kernelHoldOutErrors(const std::vector<Vec3>& sources, const std::vector<Vec3>& targets,
                                        const std::vector<double>& widths, const KernelSelectionOptions& options,
                                        const Progress& progress = {});

struct KernelSelection {
  std::vector<double> widths;          // the candidates
  std::vector<double> rmsError;        // per width: pooled RMS hold-out error (rad)
  std::vector<int> failedShootings;    // per width
  double width = 0.0;                  // the chosen one
  int chosen = -1;                     // its index
  int specimens = 0;                   // specimens used
  int folds = 0;
  int predictions = 0;                 // held-out landmarks per width, summed over specimens
  int shootings = 0;
  double seconds = 0.0;                // filled by the caller that times it
};

// Pools the per-specimen errors (in the given order) and picks the width with the smallest RMS
// error among those without failed shootings (ties: the smaller width). NumericalError when every
// width failed or nothing could be predicted.
KernelSelection chooseKernelWidth(const std::vector<double>& widths, const std::vector<KernelHoldOutErrors>& errors,
                                  const KernelSelectionOptions& options);

}  // namespace ms
