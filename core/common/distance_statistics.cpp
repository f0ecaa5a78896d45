#include "core/common/distance_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/common/errors.h"

namespace ms {

DistanceStatistics summarizeDistances(const std::vector<double>& distances) {
  if (distances.empty()) throw InvalidInputError("Distance statistics need at least one distance.");
  DistanceStatistics stats;
  stats.count = static_cast<int>(distances.size());
  double sum = 0.0;
  for (double d : distances) sum += d;
  stats.mean = sum / static_cast<double>(distances.size());
  std::vector<double> sorted = distances;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(sorted.size())));
  stats.percentile95 = sorted[std::max<std::size_t>(rank, 1) - 1];
  stats.max = sorted.back();
  return stats;
}

}  // namespace ms
