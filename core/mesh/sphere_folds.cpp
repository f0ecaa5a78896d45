#include "core/mesh/sphere_folds.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/common/parallel_for.h"

namespace ms {
namespace {

// Error-free transformations: s + e = a + b (Knuth's two-sum) and p + e = a * b (with a fused
// multiply-add), exactly.
inline void twoSum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bVirtual = s - a;
  e = (a - (s - bVirtual)) + (b - bVirtual);
}
inline void twoProduct(double a, double b, double& p, double& e) {
  p = a * b;
  e = std::fma(a, b, -p);
}

// A nonoverlapping expansion: the exact sum of its components, smallest magnitude first
// (Shewchuk 1997, Grow-Expansion with zero elimination).
struct Expansion {
  std::array<double, 32> component{};
  int size = 0;
  void add(double x) {
    int kept = 0;
    for (int i = 0; i < size; ++i) {
      double sum, error;
      twoSum(x, component[i], sum, error);
      x = sum;
      if (error != 0.0) component[kept++] = error;
    }
    if (x != 0.0) component[kept++] = x;
    size = kept;
  }
  int sign() const { return size == 0 ? 0 : (component[size - 1] > 0.0 ? 1 : -1); }
};

// sign * x * y * z added exactly (four components).
void addTripleProduct(Expansion& sum, double sign, double x, double y, double z) {
  double p, e;
  twoProduct(sign * x, y, p, e);
  double p1, e1, p2, e2;
  twoProduct(p, z, p1, e1);
  twoProduct(e, z, p2, e2);
  sum.add(e2);
  sum.add(p2);
  sum.add(e1);
  sum.add(p1);
}

int exactDeterminantSign(const Vec3& a, const Vec3& b, const Vec3& c) {
  Expansion det;
  addTripleProduct(det, 1.0, a.x(), b.y(), c.z());
  addTripleProduct(det, -1.0, a.x(), b.z(), c.y());
  addTripleProduct(det, 1.0, a.y(), b.z(), c.x());
  addTripleProduct(det, -1.0, a.y(), b.x(), c.z());
  addTripleProduct(det, 1.0, a.z(), b.x(), c.y());
  addTripleProduct(det, -1.0, a.z(), b.y(), c.x());
  return det.sign();
}

}  // namespace

int sphericalOrientation(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double byz = b.y() * c.z(), bzy = b.z() * c.y();
  const double bzx = b.z() * c.x(), bxz = b.x() * c.z();
  const double bxy = b.x() * c.y(), byx = b.y() * c.x();
  const double det = a.x() * (byz - bzy) + a.y() * (bzx - bxz) + a.z() * (bxy - byx);
  if (!std::isfinite(det)) return 0;
  // Forward error of that evaluation: below 5 u (u = 2^-53) times the permanent (a product, a
  // difference, a product, two sums); 8 u leaves a margin.
  const double permanent = std::abs(a.x()) * (std::abs(byz) + std::abs(bzy)) +
                           std::abs(a.y()) * (std::abs(bzx) + std::abs(bxz)) +
                           std::abs(a.z()) * (std::abs(bxy) + std::abs(byx));
  constexpr double kBound = 8.0 * std::numeric_limits<double>::epsilon() / 2.0;
  if (det > kBound * permanent) return 1;
  if (det < -kBound * permanent) return -1;
  return exactDeterminantSign(a, b, c);
}

double signedDoubleAreaOnSphere(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const Vec3 outward = a + b + c;
  const double len = outward.norm();
  return len > 0.0 ? n.dot(outward) / len : n.norm();
}

double sphericalTriangleArea(const Vec3& a, const Vec3& b, const Vec3& c) {
  // det(a, b, c) = (b - a) x (c - a) . a: the cross product of the short edges keeps its digits.
  const double det = (b - a).cross(c - a).dot(a);
  return 2.0 * std::atan2(det, 1.0 + a.dot(b) + b.dot(c) + c.dot(a));
}

int countSphericalFolds(const std::vector<Triangle>& triangles, const std::vector<Vec3>& sphere, int threads) {
  return parallelReduce(
      static_cast<std::int64_t>(triangles.size()), threads > 0 ? threads : hardwareThreadCount(), 0,
      [&](std::int64_t begin, std::int64_t end) {
        int folds = 0;
        for (std::int64_t i = begin; i < end; ++i) {
          const Triangle& t = triangles[i];
          if (isFoldedOnSphere(sphere[t[0]], sphere[t[1]], sphere[t[2]])) ++folds;
        }
        return folds;
      },
      [](int a, int b) { return a + b; });
}

SphereFoldReport measureSphereFolds(const std::vector<Triangle>& triangles, const std::vector<Vec3>& before,
                                    const std::vector<Vec3>& after) {
  SphereFoldReport report;
  report.minAreaRatio = std::numeric_limits<double>::infinity();
  for (const Triangle& t : triangles) {
    if (isFoldedOnSphere(before[t[0]], before[t[1]], before[t[2]])) {
      ++report.nonPositiveBefore;
      continue;
    }
    const double a0 = signedDoubleAreaOnSphere(before[t[0]], before[t[1]], before[t[2]]);
    const double ratio = signedDoubleAreaOnSphere(after[t[0]], after[t[1]], after[t[2]]) / a0;
    report.minAreaRatio = std::min(report.minAreaRatio, ratio);
    if (isFoldedOnSphere(after[t[0]], after[t[1]], after[t[2]])) ++report.foldedTriangles;
  }
  if (std::isinf(report.minAreaRatio)) report.minAreaRatio = 1.0;
  return report;
}

}  // namespace ms
