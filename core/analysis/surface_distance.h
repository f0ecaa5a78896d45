#pragma once
// How far a set of points lies from a target surface: exact closest-point distances (point to
// triangle, accelerated by a BVH) and their summary (mean, 95th percentile, maximum).
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct DistanceStatistics {
  int count = 0;
  double mean = 0.0;
  double percentile95 = 0.0;  // nearest rank: the ⌈0.95·N⌉-th smallest distance
  double max = 0.0;
};

class TriangleBvh;

// d_k = min over the target's triangles of |points_k − closest point|. When the points are a surface
// with the target's connectivity (same vertex count), vertex k's incident triangle seeds the search;
// this changes only the speed, never the distances.
std::vector<double> distancesToSurface(const std::vector<Vec3>& points, const std::vector<Vec3>& targetVertices,
                                       const std::vector<Triangle>& targetTriangles, const Progress& progress = {});

// The same against a tree built once (for several point sets against one target). hintTriangles is
// empty or holds one triangle index (or −1) per point.
std::vector<double> distancesToSurface(const std::vector<Vec3>& points, const TriangleBvh& target,
                                       const std::vector<int>& hintTriangles, const Progress& progress = {});

// For each vertex, the first triangle (in list order) that uses it; −1 for an unused vertex.
std::vector<int> firstIncidentTriangles(const std::vector<Triangle>& triangles, int vertexCount);

// Throws InvalidInputError for an empty list.
DistanceStatistics summarizeDistances(const std::vector<double>& distances);

}  // namespace ms
