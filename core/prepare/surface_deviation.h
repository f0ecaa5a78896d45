#pragma once
// How far one surface lies from another: the two-sided closest-point distance, sampled at the
// vertices and triangle centroids of both meshes and measured exactly to the other mesh's
// triangles (AABB tree).
// This is the vertex-sampled form of the symmetric Hausdorff distance (Cignon et al. 1998, Metro).
#include "core/common/distance_statistics.h"
#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct SurfaceDeviation {
  DistanceStatistics referenceToResult;  // reference vertices and centroids -> closest point on the result
  DistanceStatistics resultToReference;  // result vertices and centroids -> closest point on the reference
  DistanceStatistics twoSided;           // both sample sets pooled
  double referenceDiagonal = 0.0;         // bounding-box diagonal of the reference, the unit of the *Relative values
  double meanRelative() const { return referenceDiagonal > 0 ? twoSided.mean / referenceDiagonal : 0.0; }
  double percentile95Relative() const {
    return referenceDiagonal > 0 ? twoSided.percentile95 / referenceDiagonal : 0.0;
  }
  double maxRelative() const { return referenceDiagonal > 0 ? twoSided.max / referenceDiagonal : 0.0; }
};

// Throws InvalidInputError when either mesh has no triangles.
SurfaceDeviation measureSurfaceDeviation(const TriangleMesh& reference, const TriangleMesh& result,
                                         const Progress& progress = {});

}  // namespace ms
