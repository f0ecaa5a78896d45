#include "core/analysis/point_triangle_distance.h"

#include <algorithm>

namespace ms {

Vec3 nearestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;  // vertex region a

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;  // vertex region b

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {  // edge region ab
    const double denominator = d1 - d3;
    return denominator > 0.0 ? Vec3(a + (d1 / denominator) * ab) : a;
  }

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;  // vertex region c

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {  // edge region ac
    const double denominator = d2 - d6;
    return denominator > 0.0 ? Vec3(a + (d2 / denominator) * ac) : a;
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {  // edge region bc
    const double denominator = (d4 - d3) + (d5 - d6);
    return denominator > 0.0 ? Vec3(b + ((d4 - d3) / denominator) * (c - b)) : b;
  }

  const double sum = va + vb + vc;  // face region: barycentric (u, v, w) ∝ (va, vb, vc)
  if (!(sum > 0.0)) {
    // Degenerate (zero-area) triangle that fell through: nearest of its three edges.
    auto segment = [&p](const Vec3& s, const Vec3& e) {
      const Vec3 d = e - s;
      const double length2 = d.squaredNorm();
      const double t = length2 > 0.0 ? std::clamp((p - s).dot(d) / length2, 0.0, 1.0) : 0.0;
      return Vec3(s + t * d);
    };
    Vec3 best = segment(a, b);
    for (const Vec3& candidate : {segment(b, c), segment(c, a)}) {
      if ((candidate - p).squaredNorm() < (best - p).squaredNorm()) best = candidate;
    }
    return best;
  }
  const double v = vb / sum;
  const double w = vc / sum;
  return a + ab * v + ac * w;
}

}  // namespace ms
