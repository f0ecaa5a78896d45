#include "core/correspondence/sphere_resampling.h"

#include <chrono>

#include "core/common/errors.h"
#include "core/mesh/surface_point.h"

namespace ms {

SphereResamplingResult resampleOnSphere(const TriangleMesh& surface, const std::vector<Vec3>& sphereVertices,
                                        const TriangleMesh& samplingSphere, const SpherePointLocatorOptions& options,
                                        const Progress& progress) {
  if (sphereVertices.size() != surface.vertices.size())
    throw InvalidInputError("Resampling: the spherical map has " + std::to_string(sphereVertices.size()) +
                            " vertices, the surface " + std::to_string(surface.vertices.size()) + ".");
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const SpherePointLocator locator(sphereVertices, surface.triangles, options);
  const auto indexed = Clock::now();

  SphereResamplingResult result;
  result.skippedTriangles = locator.skippedTriangles();
  result.remesh.triangles = samplingSphere.triangles;
  const size_t n = samplingSphere.vertices.size();
  result.remesh.vertices.resize(n);
  result.locations.resize(n);
  constexpr size_t kChunk = 8192;
  for (size_t begin = 0; begin < n; begin += kChunk) {
    progress.step(static_cast<double>(begin) / n, "resampling");
    const size_t end = std::min(n, begin + kChunk);
    for (size_t i = begin; i < end; ++i) {
      const SphereLocation location = locator.locate(samplingSphere.vertices[i]);
      result.remesh.vertices[i] = evaluateSurfacePoint(surface, SurfacePoint{location.triangle, location.barycentric});
      if (location.fallback) {
        ++result.fallbackPoints;
        result.maxFallbackDistance = std::max(result.maxFallbackDistance, location.distance);
      }
      result.locations[i] = location;
    }
  }
  result.indexSeconds = std::chrono::duration<double>(indexed - start).count();
  result.locateSeconds = std::chrono::duration<double>(Clock::now() - indexed).count();
  progress.step(1.0, "resampling");
  return result;
}

}  // namespace ms
