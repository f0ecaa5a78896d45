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
                                        const std::vector<double>& widths, const KernelSelectionOptions& options,
                                        const Progress& progress) {
  KernelHoldOutErrors errors;
  errors.sumSquaredError.assign(widths.size(), 0.0);
  errors.predictions.assign(widths.size(), 0);
  errors.failedShootings.assign(widths.size(), 0);
  const int n = static_cast<int>(sources.size());
  if (n < 2) return errors;
  const int folds = std::min(std::max(2, options.folds), n);
  for (size_t w = 0; w < widths.size(); ++w) {
    SphereLddmmOptions lddmm = options.lddmm;
    lddmm.kernelWidth = widths[w];
    lddmm.landmarkNames.clear();
    for (int fold = 0; fold < folds; ++fold) {
      progress.step((w * folds + fold) / static_cast<double>(widths.size() * folds), "kernel selection");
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
        ++errors.failedShootings[w];
        continue;
      }
      for (size_t h = 0; h < heldSources.size(); ++h) {
        const double e = sphere::geodesicDistance(heldSources[h], heldTargets[h]);
        errors.sumSquaredError[w] += e * e;
        ++errors.predictions[w];
      }
    }
  }
  progress.step(1.0, "kernel selection");
  return errors;
}

KernelSelection chooseKernelWidth(const std::vector<double>& widths, const std::vector<KernelHoldOutErrors>& errors,
                                  const KernelSelectionOptions& options) {
  KernelSelection selection;
  selection.widths = widths;
  selection.folds = options.folds;
  selection.rmsError.assign(widths.size(), std::numeric_limits<double>::quiet_NaN());
  selection.failedShootings.assign(widths.size(), 0);
  std::vector<double> sum(widths.size(), 0.0);
  std::vector<int> count(widths.size(), 0);
  for (const KernelHoldOutErrors& e : errors) {
    if (e.predictions.empty() && e.shootings == 0) continue;
    ++selection.specimens;
    selection.shootings += e.shootings;
    for (size_t w = 0; w < widths.size(); ++w) {
      sum[w] += e.sumSquaredError[w];
      count[w] += e.predictions[w];
      selection.failedShootings[w] += e.failedShootings[w];
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (size_t w = 0; w < widths.size(); ++w) {
    if (count[w] > 0) selection.rmsError[w] = std::sqrt(sum[w] / count[w]);
    selection.predictions = std::max(selection.predictions, count[w]);
    if (selection.failedShootings[w] == 0 && count[w] > 0 && selection.rmsError[w] < best) {
      best = selection.rmsError[w];
      selection.chosen = static_cast<int>(w);
    }
  }
  if (selection.chosen < 0) {
    std::ostringstream message;
    message << "Kernel selection: no candidate width predicted the held-out landmarks (" << selection.specimens
            << " specimens; every width had failed shootings or nothing to predict). Set settings.kernel_width by hand.";
    throw NumericalError(message.str());
  }
  selection.width = widths[selection.chosen];
  return selection;
}

}  // namespace ms
