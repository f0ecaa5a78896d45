#pragma once
// Linear morph between two surfaces with one connectivity: p(t) = (1 − t)·p_from + t·p_to per vertex.
// t = 0 gives `from`, t = 1 gives `to` exactly; t outside [0, 1] extrapolates.
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

// Throws InvalidInputError when the two vertex lists differ in length.
std::vector<Vec3> morphPositions(const std::vector<Vec3>& from, const std::vector<Vec3>& to, double t);

}  // namespace ms
