#pragma once
// Small geometric helpers on the unit sphere S^2 shared by the correspondence algorithms.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/mesh/triangle_mesh.h"

namespace ms::sphere {

// Great-circle distance in radians; atan2 keeps full precision for tiny and near-antipodal angles.
inline double geodesicDistance(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// Orthonormal tangent basis (e1, e2) at unit x, with e1 x e2 = x. Deterministic: e1 is built from
// the coordinate axis least aligned with x.
inline void tangentBasis(const Vec3& x, Vec3& e1, Vec3& e2) {
  const Vec3 a = x.cwiseAbs();
  Vec3 axis = Vec3::UnitX();
  if (a.y() <= a.x() && a.y() <= a.z()) axis = Vec3::UnitY();
  else if (a.z() <= a.x() && a.z() <= a.y()) axis = Vec3::UnitZ();
  e1 = (axis - axis.dot(x) * x).normalized();
  e2 = x.cross(e1);
}

// Logarithm map: the tangent vector at unit x pointing along the great circle to unit y, with
// length the geodesic distance. Zero when y == x; undefined (zero) for y == -x.
inline Vec3 logMap(const Vec3& x, const Vec3& y) {
  const Vec3 tangent = y - y.dot(x) * x;
  const double s = tangent.norm();
  if (s == 0.0) return Vec3::Zero();
  return tangent * (geodesicDistance(x, y) / s);
}

// Exponential map: the point reached from unit x along tangent vector v after unit time.
inline Vec3 expMap(const Vec3& x, const Vec3& v) {
  const double t = v.norm();
  if (t == 0.0) return x;
  return (std::cos(t) * x + std::sin(t) * (v / t)).normalized();
}

}  // namespace ms::sphere
