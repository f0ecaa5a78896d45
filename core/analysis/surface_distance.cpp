#include "core/analysis/surface_distance.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>

#include "core/common/errors.h"
#include "core/common/parallel_for.h"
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
                                       const std::vector<int>& hintTriangles, const Progress& progress, int threads) {
  if (!hintTriangles.empty() && hintTriangles.size() != points.size()) {
    throw InvalidInputError("Closest-point distances: " + std::to_string(hintTriangles.size()) + " hints for " +
                            std::to_string(points.size()) + " points.");
  }
  // Each point's distance is its own: the same values on any number of threads.
  std::vector<double> distances(points.size());
  std::mutex progressMutex;
  std::int64_t done = 0;
  parallelForChunks(
      static_cast<std::int64_t>(points.size()), threads,
      [&](std::int64_t begin, std::int64_t end, std::int64_t) {
        progress.throwIfCancelled();
        for (std::int64_t k = begin; k < end; ++k)
          distances[k] = std::sqrt(target.squaredDistance(points[k], hintTriangles.empty() ? -1 : hintTriangles[k]));
        const std::lock_guard<std::mutex> lock(progressMutex);
        done += end - begin;
        progress.report(static_cast<double>(done) / static_cast<double>(points.size()), "Closest-point distances");
      },
      8192);
  return distances;
}

std::vector<double> distancesToSurface(const std::vector<Vec3>& points, const std::vector<Vec3>& targetVertices,
                                       const std::vector<Triangle>& targetTriangles, const Progress& progress,
                                       int threads) {
  const TriangleBvh tree(targetVertices, targetTriangles);
  std::vector<int> hints;
  if (points.size() == targetVertices.size()) hints = firstIncidentTriangles(targetTriangles, static_cast<int>(targetVertices.size()));
  return distancesToSurface(points, tree, hints, progress, threads);
}

}  // namespace ms
