#pragma once
// Exact closest point of a triangle to a point, by Voronoi regions of the triangle's vertices, edges
// and face (Ericson, Real-Time Collision Detection, 2005, sec. 5.1.5).
#include "core/mesh/triangle_mesh.h"

namespace ms {

// The point of triangle (a, b, c) nearest to p. Degenerate triangles are handled (the nearest
// point of the segment or vertex they collapse to). A vertex region returns that vertex exactly.
Vec3 nearestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace ms
