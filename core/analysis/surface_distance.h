#pragma once
// How far a set of points lies from a target surface: exact closest-point distances (point to
// triangle, accelerated by a BVH) and their summary (mean, 95th percentile, maximum).
#include <vector>

#include "core/common/distance_statistics.h"  // summarizeDistances
#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

class TriangleBvh;

// d_k = min over the target's triangles of |points_k − closest point|. When the points are a surface
// with the target's connectivity (same vertex count), vertex k's incident triangle seeds the search;
// this changes only the speed, never the distances. `threads` share the points (same values on any
// number).
std::vector<double> distancesToSurface(const std::vector<Vec3>& points, const std::vector<Vec3>& targetVertices,
                                       const std::vector<Triangle>& targetTriangles, const Progress& progress = {},
                                       int threads = 1);

// The same against a tree built once (for several point sets against one target). hintTriangles is
// empty or holds one triangle index (or −1) per point.
std::vector<double> distancesToSurface(const std::vector<Vec3>& points, const TriangleBvh& target,
                                       const std::vector<int>& hintTriangles, const Progress& progress = {},
                                       int threads = 1);

// For each vertex, the first triangle (in list order) that uses it; −1 for an unused vertex.
std::vector<int> firstIncidentTriangles(const std::vector<Triangle>& triangles, int vertexCount);

}  // namespace ms
