#pragma once
// The readable sentences of a topology report, and the number formatting they use.
#include <string>
#include <vector>

#include "core/topology/topology_check.h"

namespace ms {

// One sentence per defect, with its counts; empty exactly when the surface is one closed,
// manifold, consistently and outward oriented genus-0 component without defective faces.
std::vector<std::string> describeTopologyProblems(const TopologyReport& report);

// 9812 -> "9,812".
std::string formatCount(long count);
// "1 hole", "2 holes": the count with the singular or plural noun.
std::string countOf(long count, const std::string& singular, const std::string& plural);

}  // namespace ms
