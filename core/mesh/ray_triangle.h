#pragma once
// Exact ray/triangle intersection (Moeller & Trumbore 1997, "Fast, minimum storage ray-triangle
// intersection", J. Graphics Tools 2(1)), two-sided, edges and corners included. The primitive of
// TriangleBvh::firstHit and of any brute-force check of it.
#include <cmath>
#include <optional>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct RayTriangleHit {
  double t = 0.0;                    // ray parameter: origin + t * direction
  Eigen::Vector3d barycentric;       // weights of corners 0, 1, 2 (sum 1, each in [0, 1])
};

// The intersection with t >= 0, or nullopt (also for a degenerate triangle or a ray in its plane).
inline std::optional<RayTriangleHit> intersectRayTriangle(const Vec3& origin, const Vec3& direction, const Vec3& c0,
                                                          const Vec3& c1, const Vec3& c2) {
  const Vec3 e1 = c1 - c0;
  const Vec3 e2 = c2 - c0;
  const Vec3 p = direction.cross(e2);
  const double det = e1.dot(p);
  if (det == 0.0 || !std::isfinite(det)) return std::nullopt;
  const double inverse = 1.0 / det;
  const Vec3 s = origin - c0;
  const double u = s.dot(p) * inverse;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Vec3 q = s.cross(e1);
  const double v = direction.dot(q) * inverse;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = e2.dot(q) * inverse;
  if (!(t >= 0.0)) return std::nullopt;
  return RayTriangleHit{t, Eigen::Vector3d(1.0 - u - v, u, v)};
}

}  // namespace ms
