#pragma once
// Folded triangles of a triangulation on the unit sphere: the one orientation test every module
// uses (conformal map, its untangling and quality, the LDDMM fold check, `map`'s exit status).
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

// The exact sign (+1, 0, -1) of det(a, b, c) = a . (b x c) for the stored doubles: +1 when the
// flat triangle (a, b, c) is counter-clockwise seen from outside the sphere. det(a, b, c) equals
// (b - a) x (c - a) . (a + b + c) / 3, so this is also the sign of the edge-based criterion, but
// neither formula is reliable in floating point once the triangle's volume nears the rounding of
// its corners (~1e-16): the plain evaluation is used when a forward error bound proves its sign,
// otherwise the determinant is summed exactly from error-free products (Shewchuk, "Adaptive
// precision floating-point arithmetic and fast robust geometric predicates", DCG 18, 1997).
// A non-finite corner gives 0.
int sphericalOrientation(const Vec3& a, const Vec3& b, const Vec3& c);

// Not counter-clockwise seen from outside: exact orientation <= 0 (a degenerate or non-finite
// triangle counts as folded).
inline bool isFoldedOnSphere(const Vec3& a, const Vec3& b, const Vec3& c) { return sphericalOrientation(a, b, c) <= 0; }

// On `threads` threads (0: the hardware's); the count does not depend on it.
int countSphericalFolds(const std::vector<Triangle>& triangles, const std::vector<Vec3>& sphere, int threads = 0);

// Twice the signed area of the flat triangle (a, b, c), positive when counter-clockwise seen from
// outside the sphere (normal along a + b + c), from the edge vectors b - a and c - a (accurate in
// size for tiny triangles; for the sign use sphericalOrientation).
double signedDoubleAreaOnSphere(const Vec3& a, const Vec3& b, const Vec3& c);

// Area of the spherical triangle (a, b, c) (unit vectors), from Van Oosterom & Strackee's
// tan(E / 2) = det(a, b, c) / (1 + a.b + b.c + c.a) with the determinant taken from the edge
// vectors, so the area of a tiny triangle keeps its digits (down to ~1e-30). Negative when folded.
double sphericalTriangleArea(const Vec3& a, const Vec3& b, const Vec3& c);

// Signed area ratios of the flat triangles before and after a deformation of the sphere.
struct SphereFoldReport {
  double minAreaRatio = 1.0;    // smallest after / before over triangles with a positive area before
  int foldedTriangles = 0;      // such triangles that are folded after (sphericalOrientation <= 0)
  int nonPositiveBefore = 0;    // triangles already degenerate or folded before (not counted above)
};
SphereFoldReport measureSphereFolds(const std::vector<Triangle>& triangles, const std::vector<Vec3>& before,
                                    const std::vector<Vec3>& after);

}  // namespace ms
