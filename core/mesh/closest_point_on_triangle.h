#pragma once
// Exact closest point of a triangle to a point (Ericson, Real-Time Collision Detection, 2005,
// section 5.1.5: Voronoi regions of the vertices, edges, then the face). The one primitive behind
// every closest-point search of the core.
#include "core/mesh/triangle_mesh.h"

namespace ms {

// The closest point to `query` on triangle (a, b, c), as barycentric weights of a, b, c (summing to
// 1). A vertex region gives exactly (1,0,0), (0,1,0) or (0,0,1); a degenerate (zero-area) triangle
// gives the closest point of its edges.
Eigen::Vector3d closestPointOnTriangle(const Vec3& query, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace ms
