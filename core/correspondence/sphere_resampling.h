#pragma once
// Consistent remeshing through a spherical parameterization (Specht, Lebrun & Zollikofer 2007,
// step 6): every vertex q of a sampling sphere (the icosphere) is located in the triangle of h(M)
// that contains it, and the remesh vertex is the same barycentric combination of that triangle's
// corners on the surface M. All remeshes made with one sampling sphere share its connectivity.
#include <vector>

#include "core/common/progress.h"
#include "core/correspondence/sphere_point_locator.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct SphereResamplingResult {
  TriangleMesh remesh;                   // sampling sphere's triangles, positions on the surface
  std::vector<SphereLocation> locations;  // per sampling vertex: triangle of M and barycentric
  int fallbackPoints = 0;                 // located by the nearest-triangle fallback
  double maxFallbackDistance = 0.0;       // rad
  int skippedTriangles = 0;               // triangles of h(M) not indexed (degenerate or folded)
  double indexSeconds = 0.0;
  double locateSeconds = 0.0;
};

// `sphereVertices` is h(M): one unit vector per vertex of `surface`, same triangles. Throws
// InvalidInputError when the sizes differ, NumericalError when a sampling point is in no triangle.
SphereResamplingResult resampleOnSphere(const TriangleMesh& surface, const std::vector<Vec3>& sphereVertices,
                                        const TriangleMesh& samplingSphere,
                                        const SpherePointLocatorOptions& options = {}, const Progress& progress = {});

}  // namespace ms
