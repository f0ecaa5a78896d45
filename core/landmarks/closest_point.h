#pragma once
// The closest point of a mesh as a SurfacePoint (triangle + barycentric weights), for landmarks.
// The search itself is core/mesh/triangle_bvh.h.
#include "core/mesh/surface_point.h"
#include "core/mesh/triangle_bvh.h"

namespace ms {

struct ClosestPointResult {
  SurfacePoint surface;          // triangle + barycentric weights of the closest point
  Vec3 position = Vec3::Zero();  // evaluateSurfacePoint(mesh, surface), bit for bit
  double distance = 0.0;         // from the query point
};

// Ties go to the lowest triangle index (see TriangleBvh::closest).
inline ClosestPointResult closestSurfacePoint(const TriangleBvh& tree, const Vec3& query) {
  const TriangleHit hit = tree.closest(query);
  return {SurfacePoint{hit.triangle, hit.barycentric}, hit.point, hit.distance()};
}

}  // namespace ms
