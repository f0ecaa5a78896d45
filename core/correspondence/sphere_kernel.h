#pragma once
// The reproducing kernel of the sphere LDDMM: Wendland's compactly supported C^4 function
// phi_{3,2}(r) = (1 - r)_+^6 (35 r^2 + 18 r + 3) / 3 of the chordal distance r = |x - y| / width
// (Wendland, Adv. Comput. Math. 4, 1995, Table 1). It is positive definite on R^3 and hence on
// S^2 by restriction; projected onto the tangent planes, K(x, y) = phi(|x - y|) P_x P_y is the
// matrix kernel of a space of tangent vector fields (Glaunès, Vaillant & Miller 2004, Sec. 3).
// Compact support keeps the velocity evaluation cheap: points farther than `width` from every
// landmark do not move.
#include <cmath>

namespace ms {

struct WendlandKernel {
  double width = 1.0;  // support radius, chordal (|x - y| <= 2 on the unit sphere)

  // phi(|d|/width) for the squared chordal distance d2 = |x - y|^2; phi(0) = 1.
  double value(double d2) const {
    const double r2 = d2 / (width * width);  // as radius(): outside the support at r >= 1
    return r2 >= 1.0 ? 0.0 : insideValue(r2);
  }
  // phi at r^2 = d2 / width^2 < 1, the arithmetic of value(); Real is double or a type of
  // several doubles with elementwise operators and sqrt (the vertices' flow, one per lane).
  template <class Real>
  static Real insideValue(Real r2) {
    using std::sqrt;
    const Real r = sqrt(r2);
    const Real s = 1.0 - r;
    const Real s2 = s * s;
    return s2 * s2 * s2 * (35.0 * r2 + 18.0 * r + 3.0) / 3.0;
  }
  // (d phi/d r) / r / width^2, so that grad_x phi(|x - y|/width) = gradientFactor * (x - y).
  double gradientFactor(double d2) const {
    const Radius q = radius(d2);
    if (!q.inside) return 0.0;
    const double s2 = q.s * q.s;
    return -56.0 / 3.0 * s2 * s2 * q.s * (5.0 * q.r + 1.0) / (width * width);
  }
  // (d gradientFactor / d|d|) / |d| = 560 (1 - r)^4 / width^4, so that the variation of
  // gradientFactor(|d|^2) is gradientFactorSlope * <d, delta d> (the shooting's exact Jacobian).
  double gradientFactorSlope(double d2) const {
    const Radius q = radius(d2);
    if (!q.inside) return 0.0;
    const double s2 = q.s * q.s;
    const double w2 = width * width;
    return 560.0 * s2 * s2 / (w2 * w2);
  }

 private:
  // r = |d| / width, its square, and s = 1 - r; `inside` when r < 1 (the support).
  struct Radius {
    bool inside = false;
    double r2 = 0.0, r = 0.0, s = 0.0;
  };
  Radius radius(double d2) const {
    Radius q;
    q.r2 = d2 / (width * width);
    if (q.r2 >= 1.0) return q;
    q.inside = true;
    q.r = std::sqrt(q.r2);
    q.s = 1.0 - q.r;
    return q;
  }
};

}  // namespace ms
