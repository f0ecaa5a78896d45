#pragma once
// Checks that a triangle list describes a closed, consistently oriented surface: every directed edge
// (a, b) occurs exactly once and its reverse (b, a) occurs exactly once. The analysis relies on it for
// enclosed volumes, outward normals and 1-ring areas.
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

// Throws InvalidInputError naming the first offending triangle or edge; `what` names the surface.
void requireClosedOrientedConnectivity(const std::vector<Triangle>& triangles, int vertexCount,
                                       const std::string& what);

}  // namespace ms
