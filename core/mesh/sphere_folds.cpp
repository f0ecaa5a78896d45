#include "core/mesh/sphere_folds.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

double signedDoubleAreaOnSphere(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const Vec3 outward = a + b + c;
  const double len = outward.norm();
  return len > 0.0 ? n.dot(outward) / len : n.norm();
}

int countSphericalFolds(const std::vector<Triangle>& triangles, const std::vector<Vec3>& sphere) {
  int folds = 0;
  for (const Triangle& t : triangles)
    if (isFoldedOnSphere(sphere[t[0]], sphere[t[1]], sphere[t[2]])) ++folds;
  return folds;
}

SphereFoldReport measureSphereFolds(const std::vector<Triangle>& triangles, const std::vector<Vec3>& before,
                                    const std::vector<Vec3>& after) {
  SphereFoldReport report;
  report.minAreaRatio = std::numeric_limits<double>::infinity();
  for (const Triangle& t : triangles) {
    const double a0 = signedDoubleAreaOnSphere(before[t[0]], before[t[1]], before[t[2]]);
    if (!(a0 > 0.0)) {
      ++report.nonPositiveBefore;
      continue;
    }
    const double ratio = signedDoubleAreaOnSphere(after[t[0]], after[t[1]], after[t[2]]) / a0;
    report.minAreaRatio = std::min(report.minAreaRatio, ratio);
    if (!(ratio > 0.0)) ++report.foldedTriangles;
  }
  if (std::isinf(report.minAreaRatio)) report.minAreaRatio = 1.0;
  return report;
}

}  // namespace ms
