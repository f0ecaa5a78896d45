#include "core/mesh/closest_point_on_triangle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {
namespace {

// Closest point to p on segment [a, b] as the parameter t in [0, 1].
double closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 <= 0.0) return 0.0;
  return std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
}

// Degenerate triangle (zero area): the best of its three edges.
Eigen::Vector3d closestOnDegenerateTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double tab = closestOnSegment(p, a, b), tbc = closestOnSegment(p, b, c), tca = closestOnSegment(p, c, a);
  const Eigen::Vector3d candidates[3] = {{1.0 - tab, tab, 0.0}, {0.0, 1.0 - tbc, tbc}, {tca, 0.0, 1.0 - tca}};
  int best = 0;
  double bestD2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const Vec3 q = candidates[i][0] * a + candidates[i][1] * b + candidates[i][2] * c;
    const double d2 = (q - p).squaredNorm();
    if (d2 < bestD2) {
      bestD2 = d2;
      best = i;
    }
  }
  return candidates[best];
}

}  // namespace

// Ericson (2005), "ClosestPtPointTriangle": Voronoi regions of vertices, edges, then the face.
Eigen::Vector3d closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {1.0 - v, v, 0.0};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {1.0 - w, 0.0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0, 1.0 - w, w};
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0) || !std::isfinite(sum)) return closestOnDegenerateTriangle(p, a, b, c);
  const double v = vb / sum, w = vc / sum;
  return {1.0 - v - w, v, w};
}

}  // namespace ms
