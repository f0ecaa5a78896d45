#include "core/analysis/point_triangle_distance.h"

#include "core/mesh/closest_point_on_triangle.h"

namespace ms {

Vec3 nearestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Eigen::Vector3d w = closestPointOnTriangle(p, a, b, c);
  // Vertex regions give one weight 1 and two 0: the vertex itself comes back exactly.
  if (w[0] == 1.0) return a;
  if (w[1] == 1.0) return b;
  if (w[2] == 1.0) return c;
  return w[0] * a + w[1] * b + w[2] * c;
}

}  // namespace ms
