#include "core/analysis/surface_distance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/errors.h"
#include "core/mesh/triangle_bvh.h"

namespace ms {

std::vector<int> firstIncidentTriangles(const std::vector<Triangle>& triangles, int vertexCount) {
  std::vector<int> first(static_cast<std::size_t>(vertexCount), -1);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int corner : triangles[t]) {
      if (corner >= 0 && corner < vertexCount && first[corner] < 0) first[corner] = static_cast<int>(t);
    }
  }
  return first;
}

std::vector<double> distancesToSurface(const std::vector<Vec3>& points, const TriangleBvh& target,
                                       const std::vector<int>& hintTriangles, const Progress& progress) {
  if (!hintTriangles.empty() && hintTriangles.size() != points.size()) {
    throw InvalidInputError("Closest-point distances: " + std::to_string(hintTriangles.size()) + " hints for " +
                            std::to_string(points.size()) + " points.");
  }
  std::vector<double> distances(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k % 8192 == 0) progress.step(static_cast<double>(k) / static_cast<double>(points.size()), "Closest-point distances");
    distances[k] = std::sqrt(target.squaredDistance(points[k], hintTriangles.empty() ? -1 : hintTriangles[k]));
  }
  return distances;
}

std::vector<double> distancesToSurface(const std::vector<Vec3>& points, const std::vector<Vec3>& targetVertices,
                                       const std::vector<Triangle>& targetTriangles, const Progress& progress) {
  const TriangleBvh tree(targetVertices, targetTriangles);
  std::vector<int> hints;
  if (points.size() == targetVertices.size()) hints = firstIncidentTriangles(targetTriangles, static_cast<int>(targetVertices.size()));
  return distancesToSurface(points, tree, hints, progress);
}

}  // namespace ms
