#pragma once
// The summary of a list of distances every module reports: mean, 95th percentile (nearest rank),
// maximum.
#include <vector>

namespace ms {

struct DistanceStatistics {
  int count = 0;
  double mean = 0.0;
  double percentile95 = 0.0;  // nearest rank: the ⌈0.95·N⌉-th smallest distance
  double max = 0.0;
};

// Throws InvalidInputError for an empty list.
DistanceStatistics summarizeDistances(const std::vector<double>& distances);

}  // namespace ms
