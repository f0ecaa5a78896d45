#pragma once
// Folded triangles of a triangulation on the unit sphere: the one orientation test every module
// uses (conformal map, its untangling and quality, the LDDMM fold check).
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

// Twice the signed area of the flat triangle (a, b, c), positive when counter-clockwise seen from
// outside the sphere (normal along a + b + c). The edge vectors b - a and c - a of a tiny triangle
// are exact differences of nearby points, so the sign stays right down to triangles of 1e-12 and
// below, where det(a, b, c) computed from the full-size corners loses it.
double signedDoubleAreaOnSphere(const Vec3& a, const Vec3& b, const Vec3& c);

// Not counter-clockwise seen from outside (signed area <= 0, or not a number).
inline bool isFoldedOnSphere(const Vec3& a, const Vec3& b, const Vec3& c) {
  return !(signedDoubleAreaOnSphere(a, b, c) > 0.0);
}

int countSphericalFolds(const std::vector<Triangle>& triangles, const std::vector<Vec3>& sphere);

// Signed area ratios of the flat triangles before and after a deformation of the sphere.
struct SphereFoldReport {
  double minAreaRatio = 1.0;    // smallest after / before over triangles with a positive area before
  int foldedTriangles = 0;      // such triangles whose signed area is <= 0 after
  int nonPositiveBefore = 0;    // triangles already degenerate or folded before (not counted above)
};
SphereFoldReport measureSphereFolds(const std::vector<Triangle>& triangles, const std::vector<Vec3>& before,
                                    const std::vector<Vec3>& after);

}  // namespace ms
