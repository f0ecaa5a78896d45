#pragma once
// The closest point of a triangle as a position (core/mesh/closest_point_on_triangle.h gives its
// barycentric weights; this is the form the distance computations of the analysis want).
#include "core/mesh/triangle_mesh.h"

namespace ms {

// The point of triangle (a, b, c) nearest to p. Degenerate triangles are handled (the nearest
// point of the segment or vertex they collapse to). A vertex region returns that vertex exactly.
Vec3 nearestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace ms
