#include "core/correspondence/kernel_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/common/errors.h"
#include "core/correspondence/sphere_geometry.h"

namespace ms {

std::vector<double> candidateKernelWidths(const std::vector<Vec3>& consensus, const KernelSelectionOptions& options) {
  const double spacing = defaultSphereKernelWidth(consensus, 1.0);
  std::vector<double> widths;
  for (double factor : options.widthFactors) {
    const double w = factor * spacing;
    if (std::isfinite(w) && w > 0.0 && w <= options.maxWidth * (1.0 + 1e-12)) widths.push_back(w);
  }
  std::sort(widths.begin(), widths.end());
  widths.erase(std::unique(widths.begin(), widths.end()), widths.end());
  if (widths.empty()) widths.push_back(std::min(options.maxWidth, 2.0 * spacing));
  return widths;
}

std::vector<int> kernelSelectionSpecimens(int count, int maxSpecimens) {
  const int used = std::max(0, std::min(count, std::max(1, maxSpecimens)));
  std::vector<int> chosen;
  for (int k = 0; k < used; ++k)
    chosen.push_back(used == 1 ? 0 : static_cast<int>((static_cast<long long>(k) * (count - 1)) / (used - 1)));
  return chosen;
}

KernelHoldOutErrors kernelHoldOutErrors(const std::vector<Vec3>& sources, const std::vector<Vec3>& targets,
                                        double width, const KernelSelectionOptions& options) {
  KernelHoldOutErrors errors;
  const int n = static_cast<int>(sources.size());
  if (n < 2) return errors;
  const int folds = std::min(std::max(2, options.folds), n);
  SphereLddmmOptions lddmm = options.lddmm;
  lddmm.kernelWidth = width;
  lddmm.landmarkNames.clear();
  for (int fold = 0; fold < folds; ++fold) {
    std::vector<Vec3> trainSources, trainTargets, heldSources, heldTargets;
    for (int k = 0; k < n; ++k) {
      const bool held = k % folds == fold;
      (held ? heldSources : trainSources).push_back(sources[k]);
      (held ? heldTargets : trainTargets).push_back(targets[k]);
    }
    ++errors.shootings;
    try {
      const SphereLddmmResult shot = shootSphereLandmarks(trainSources, trainTargets, lddmm);
      flowOnSphere(shot.flow, heldSources);
    } catch (const NumericalError&) {
      ++errors.failedShootings;
      continue;
    }
    for (size_t h = 0; h < heldSources.size(); ++h) {
      const double e = sphere::geodesicDistance(heldSources[h], heldTargets[h]);
      errors.sumSquaredError += e * e;
      errors.sumFourthPower += e * e * e * e;
      ++errors.predictions;
    }
  }
  return errors;
}

KernelSelection selectKernelWidth(const std::vector<SpecimenLandmarkPairs>& specimens, const std::vector<Vec3>& consensus,
                                  const KernelSelectionOptions& options, const ParallelFor& parallelFor,
                                  const Progress& progress) {
  KernelSelection selection;
  selection.widths = candidateKernelWidths(consensus, options);
  selection.folds = options.folds;
  const size_t widths = selection.widths.size();
  selection.rmsError.assign(widths, std::numeric_limits<double>::quiet_NaN());
  selection.failedShootings.assign(widths, 0);
  const std::vector<int> used = kernelSelectionSpecimens(static_cast<int>(specimens.size()), options.maxSpecimens);
  selection.specimens = static_cast<int>(used.size());
  const ParallelFor run = parallelFor ? parallelFor : [](int count, const std::function<void(int)>& job) {
    for (int i = 0; i < count; ++i) job(i);
  };
  // Mean squared error per width and its standard error; the least failed shootings first.
  std::vector<double> mse(widths, std::numeric_limits<double>::infinity()), standardError(widths, 0.0);
  int best = -1, worse = 0;
  const auto better = [&](size_t w, int than) {
    if (than < 0) return true;
    if (selection.failedShootings[w] != selection.failedShootings[than])
      return selection.failedShootings[w] < selection.failedShootings[than];
    return mse[w] < mse[than];
  };
  for (size_t w = 0; w < widths && worse < std::max(1, options.stopAfterWorse); ++w) {
    progress.step(static_cast<double>(w) / widths, "kernel selection");
    std::vector<KernelHoldOutErrors> errors(used.size());
    run(static_cast<int>(used.size()), [&](int k) {
      const SpecimenLandmarkPairs& s = specimens[used[k]];
      errors[k] = kernelHoldOutErrors(s.sources, s.targets, selection.widths[w], options);
    });
    double sum = 0.0, fourth = 0.0;
    int count = 0;
    for (const KernelHoldOutErrors& e : errors) {  // specimen order: independent of the threads
      sum += e.sumSquaredError;
      fourth += e.sumFourthPower;
      count += e.predictions;
      selection.failedShootings[w] += e.failedShootings;
      selection.shootings += e.shootings;
    }
    selection.predictions = std::max(selection.predictions, count);
    if (count == 0) {
      ++worse;
      continue;
    }
    mse[w] = sum / count;
    standardError[w] = std::sqrt(std::max(0.0, fourth / count - mse[w] * mse[w]) / count);
    selection.rmsError[w] = std::sqrt(mse[w]);
    if (better(w, best)) {
      best = static_cast<int>(w);
      worse = 0;
    } else {
      ++worse;
    }
  }
  if (best < 0) {
    std::ostringstream message;
    message << "Kernel selection: no candidate width predicted a held-out landmark (" << selection.specimens
            << " specimens; every hold-out shooting failed). Set settings.kernel_width by hand.";
    throw NumericalError(message.str());
  }
  // The one-standard-error rule (Breiman, Friedman, Olshen & Stone 1984, Sec. 3.4.3): the widest
  // candidate, as good as the best within the best's standard error and with no more failures, is
  // the smoother map with a prediction error not distinguishable from the best.
  selection.chosen = selection.best = best;
  for (size_t w = best + 1; w < std::min(widths, static_cast<size_t>(best) + 1 + options.maxStepsWider); ++w)
    if (std::isfinite(mse[w]) && selection.failedShootings[w] <= selection.failedShootings[best] &&
        mse[w] <= mse[best] + standardError[best])
      selection.chosen = static_cast<int>(w);
  selection.width = selection.widths[selection.chosen];
  progress.step(1.0, "kernel selection");
  return selection;
}

}  // namespace ms
