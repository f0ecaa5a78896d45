#include "core/correspondence/landmark_hamiltonian.h"

#include <algorithm>
#include <cmath>

namespace ms::landmark_hamiltonian {
namespace {

using Row = Eigen::Matrix<double, 1, Eigen::Dynamic>;

// Right-hand side of the Hamiltonian system; `a` receives the projected momenta of this state and
// `s` the unprojected field sums at the landmarks (both needed by the tangent-linear stage).
void hamiltonianRates(const WendlandKernel& kernel, const Points& x, const Points& p, Points& a, Points& s, Points& dx,
                      Points& dp) {
  const size_t n = x.size();
  a.resize(n);
  s.resize(n);
  dx.resize(n);
  dp.resize(n);
  for (size_t k = 0; k < n; ++k) a[k] = projectTangent(x[k], p[k]);
  for (size_t k = 0; k < n; ++k) {
    // fieldSum(kernel, x[k], x, a) and the pair gradient in one pass over the landmarks: the same
    // terms in the same order, so s[k] is bit for bit the field a point at x[k] sees.
    Vec3 sum = Vec3::Zero(), grad = Vec3::Zero();
    for (size_t l = 0; l < n; ++l) {
      const Vec3 d = x[k] - x[l];
      const double d2 = d.squaredNorm();
      const double phi = kernel.value(d2);
      if (phi == 0.0) continue;
      sum += phi * a[l];
      if (l == k) continue;
      const double g = kernel.gradientFactor(d2);
      if (g != 0.0) grad += (g * a[k].dot(a[l])) * d;
    }
    s[k] = sum;
    dx[k] = projectTangent(x[k], s[k]);
    // d a_k / d x_k transposed applied to s (a_k = p - x (x.p) / (x.x)).
    const double xx = x[k].dot(x[k]);
    const double xp = x[k].dot(p[k]);
    const double xs = x[k].dot(s[k]);
    grad += -(xp / xx) * s[k] - (xs / xx) * p[k] + (2.0 * xp * xs / (xx * xx)) * x[k];
    dp[k] = -grad;
  }
}

Points axpy(const Points& x, double h, const Points& dx) {
  Points out(x.size());
  for (size_t k = 0; k < x.size(); ++k) out[k] = x[k] + h * dx[k];
  return out;
}

// Bound on |v| near any point: a point within the support of landmarks k and m has |x_k - x_m| <
// 2 width, so max_l sum_{k : |x_k - x_l| < 2 width} |a_k| bounds sum_k phi |a_k| everywhere.
double localMomentumBound(const WendlandKernel& kernel, const Points& x, const Points& a) {
  const double reach2 = 4.0 * kernel.width * kernel.width;
  std::vector<double> length(a.size());
  for (size_t k = 0; k < a.size(); ++k) length[k] = a[k].norm();
  double bound = 0.0;
  for (size_t l = 0; l < x.size(); ++l) {
    double sum = 0.0;
    for (size_t k = 0; k < x.size(); ++k)
      if ((x[k] - x[l]).squaredNorm() < reach2) sum += length[k];
    bound = std::max(bound, sum);
  }
  return bound;
}

// out = v^T m: one row of D values.
void dotRows(const Vec3& v, const Variations& m, Row& out) {
  out = v.x() * m.row(0) + v.y() * m.row(1) + v.z() * m.row(2);
}
// m += v r^T.
void addOuter(Variations& m, const Vec3& v, const Row& r) {
  m.row(0) += v.x() * r;
  m.row(1) += v.y() * r;
  m.row(2) += v.z() * r;
}

// out += m v, for a 3 x 3 matrix m.
void addProduct(Variations& out, const Eigen::Matrix3d& m, const Variations& v) {
  for (int i = 0; i < 3; ++i) out.row(i) += m(i, 0) * v.row(0) + m(i, 1) * v.row(1) + m(i, 2) * v.row(2);
}

// The tangent-linear stage: the variation of (dx/dt, dp/dt) = hamiltonianRates(x, p) along the
// state variations (dX, dP), each landmark's 3 x D block. Every term is the derivative of the
// matching term of hamiltonianRates, with the kernel's derivatives from sphere_kernel.h.
class RateVariations {
 public:
  void operator()(const WendlandKernel& kernel, const Points& x, const Points& p, const Points& a, const Points& s,
                  const std::vector<Variations>& dX, const std::vector<Variations>& dP, std::vector<Variations>& dXdt,
                  std::vector<Variations>& dPdt) {
    const size_t n = x.size();
    dA_.resize(n);
    dXdt.resize(n);
    dPdt.resize(n);
    for (size_t k = 0; k < n; ++k) projectionVariation(x[k], p[k], dX[k], dP[k], dA_[k]);
    for (size_t k = 0; k < n; ++k) {
      // Terms in landmark k's own variations are summed into 3 x 3 matrices first (applied once
      // below); the pair loop carries only the neighbours' variations.
      Eigen::Matrix3d sumX = Eigen::Matrix3d::Zero();      // field sum, on dX_k
      Eigen::Matrix3d gradX = Eigen::Matrix3d::Zero();     // gradient pair terms, on dX_k
      Eigen::Matrix3d gradA = Eigen::Matrix3d::Zero();     // gradient pair terms, on dA_k
      dS_ = dA_[k];  // the l = k term of the field sum, phi(0) = 1
      dGrad_.setZero(3, dX[k].cols());
      for (size_t l = 0; l < n; ++l) {
        if (l == k) continue;
        const Vec3 d = x[k] - x[l];
        const double d2 = d.squaredNorm();
        const double phi = kernel.value(d2);
        if (phi == 0.0) continue;  // outside the support, where the gradient factors vanish too
        const double g = kernel.gradientFactor(d2), slope = kernel.gradientFactorSlope(d2);
        const double c = a[k].dot(a[l]);
        // field sum phi_kl a_l, with delta phi_kl = g_kl <d, dX_k - dX_l>
        sumX += (g * a[l]) * d.transpose();
        dotRows(d, dX[l], q_);
        dS_ += phi * dA_[l];
        addOuter(dS_, -g * a[l], q_);
        // gradient pair term g_kl <a_k, a_l> d_kl, with delta g_kl = slope_kl <d, dX_k - dX_l>
        gradX += (slope * c) * d * d.transpose();
        gradX.diagonal().array() += g * c;
        gradA += g * d * a[l].transpose();
        dotRows(a[k], dA_[l], row_);
        row_ = g * row_ - (slope * c) * q_;
        addOuter(dGrad_, d, row_);
        dGrad_ -= (g * c) * dX[l];
      }
      addProduct(dS_, sumX, dX[k]);
      addProduct(dGrad_, gradX, dX[k]);
      addProduct(dGrad_, gradA, dA_[k]);
      // (d a_k / d x_k)^T s_k = -(x.p)/(x.x) s - (x.s)/(x.x) p + 2 (x.p)(x.s)/(x.x)^2 x, varied in x, p, s.
      const Vec3 &xk = x[k], &pk = p[k], &sk = s[k];
      const double xx = xk.dot(xk), xp = xk.dot(pk), xs = xk.dot(sk);
      dotRows(pk, dX[k], ra_);
      dotRows(xk, dP[k], row_);
      ra_ += row_;  // variation of x.p
      dotRows(sk, dX[k], rb_);
      dotRows(xk, dS_, row_);
      rb_ += row_;  // variation of x.s
      dotRows(xk, dX[k], rg_);
      rg_ *= 2.0;   // variation of x.x
      row_ = -(ra_ / xx - (xp / (xx * xx)) * rg_);
      addOuter(dGrad_, sk, row_);
      row_ = -(rb_ / xx - (xs / (xx * xx)) * rg_);
      addOuter(dGrad_, pk, row_);
      row_ = (2.0 * xs / (xx * xx)) * ra_ + (2.0 * xp / (xx * xx)) * rb_ - (4.0 * xp * xs / (xx * xx * xx)) * rg_;
      addOuter(dGrad_, xk, row_);
      dGrad_ += -(xp / xx) * dS_ - (xs / xx) * dP[k] + (2.0 * xp * xs / (xx * xx)) * dX[k];
      dPdt[k] = -dGrad_;
      projectionVariation(xk, sk, dX[k], dS_, dXdt[k]);
    }
  }

 private:
  // Variation of projectTangent(y, w) = w - y (y.w) / (y.y) along (dy, dw).
  void projectionVariation(const Vec3& y, const Vec3& w, const Variations& dy, const Variations& dw, Variations& out) {
    const double yy = y.dot(y), yw = y.dot(w);
    dotRows(w / yy - (2.0 * yw / (yy * yy)) * y, dy, row_);
    dotRows(y / yy, dw, q_);
    row_ += q_;  // variation of (y.w) / (y.y)
    out = dw - (yw / yy) * dy;
    addOuter(out, -y, row_);
  }

  std::vector<Variations> dA_;
  Variations dS_, dGrad_;
  Row q_, row_, ra_, rb_, rg_;
};

// Variations of the four stage states and rates of one RK4 step.
struct TangentStages {
  std::vector<Variations> x[4], p[4], dxdt[4], dpdt[4];
  RateVariations rates;
  Variations increment;
};

// stage = base + h * rate, for every landmark.
void stageVariation(const std::vector<Variations>& base, double h, const std::vector<Variations>& rate,
                    std::vector<Variations>& out) {
  out.resize(base.size());
  for (size_t k = 0; k < base.size(); ++k) out[k] = base[k] + h * rate[k];
}

// The integration shared by integrate() and integrateWithTangents(): with `tangents` it also
// carries the variations (dX, dP) through every stage, next to the same forward arithmetic.
Integration integrateImpl(const WendlandKernel& kernel, int steps, const Points& x0, const Points& a0,
                          SphereLandmarkFlow* flow, std::vector<Variations>* dX, std::vector<Variations>* dP) {
  const size_t n = x0.size();
  const double h = 1.0 / steps;
  Points x = x0, p = a0;
  Points a1, a2, a3, a4, s1, s2, s3, s4, dx1, dx2, dx3, dx4, dp1, dp2, dp3, dp4;
  Integration result;
  TangentStages tangent;
  if (flow) {
    flow->kernel = kernel;
    flow->steps = steps;
    flow->stagePositions.assign(4 * steps, {});
    flow->stageMomenta.assign(4 * steps, {});
  }
  for (int step = 0; step < steps; ++step) {
    hamiltonianRates(kernel, x, p, a1, s1, dx1, dp1);
    const Points x2 = axpy(x, h / 2.0, dx1), p2 = axpy(p, h / 2.0, dp1);
    hamiltonianRates(kernel, x2, p2, a2, s2, dx2, dp2);
    const Points x3 = axpy(x, h / 2.0, dx2), p3 = axpy(p, h / 2.0, dp2);
    hamiltonianRates(kernel, x3, p3, a3, s3, dx3, dp3);
    const Points x4 = axpy(x, h, dx3), p4 = axpy(p, h, dp3);
    hamiltonianRates(kernel, x4, p4, a4, s4, dx4, dp4);
    const Points* stagePositions[] = {&x, &x2, &x3, &x4};
    const Points* stageMomenta[] = {&a1, &a2, &a3, &a4};
    for (int s = 0; s < 4; ++s)
      result.maxStepDeformation =
          std::max(result.maxStepDeformation, h * localMomentumBound(kernel, *stagePositions[s], *stageMomenta[s]) / kernel.width);
    if (flow) {
      for (int s = 0; s < 4; ++s) {
        flow->stagePositions[4 * step + s] = *stagePositions[s];
        flow->stageMomenta[4 * step + s] = *stageMomenta[s];
      }
    }
    if (dX) {
      // The same four stages, differentiated: stage j+1 starts at base + c_j h * rate_j.
      const Points* stageP[] = {&p, &p2, &p3, &p4};
      const Points* stageA[] = {&a1, &a2, &a3, &a4};
      const Points* stageS[] = {&s1, &s2, &s3, &s4};
      const double offset[] = {h / 2.0, h / 2.0, h};
      for (int s = 0; s < 4; ++s) {
        const std::vector<Variations>& vx = s == 0 ? *dX : tangent.x[s];
        const std::vector<Variations>& vp = s == 0 ? *dP : tangent.p[s];
        tangent.rates(kernel, *stagePositions[s], *stageP[s], *stageA[s], *stageS[s], vx, vp, tangent.dxdt[s],
                      tangent.dpdt[s]);
        if (s < 3) {
          stageVariation(*dX, offset[s], tangent.dxdt[s], tangent.x[s + 1]);
          stageVariation(*dP, offset[s], tangent.dpdt[s], tangent.p[s + 1]);
        }
      }
    }
    for (size_t k = 0; k < n; ++k) {
      if (dX) {
        // x <- normalize(y) with y the RK4 increment: the variation is (I - y^ y^T) dy / |y|. (Where
        // rk4Step keeps a point's bits, y = x is unit and this is the limit of the moving case.)
        const Vec3 y = rk4Increment(x[k], h, dx1[k], dx2[k], dx3[k], dx4[k]);
        Variations& dy = tangent.increment;
        dy = (*dX)[k] + (h / 6.0) * (tangent.dxdt[0][k] + 2.0 * tangent.dxdt[1][k] + 2.0 * tangent.dxdt[2][k] +
                                     tangent.dxdt[3][k]);
        const double length = y.norm();
        const Vec3 unit = y / length;
        Row along;
        dotRows(unit, dy, along);
        addOuter(dy, -unit, along);
        (*dX)[k] = dy / length;
        (*dP)[k] += (h / 6.0) * (tangent.dpdt[0][k] + 2.0 * tangent.dpdt[1][k] + 2.0 * tangent.dpdt[2][k] +
                                 tangent.dpdt[3][k]);
      }
      x[k] = rk4Step(x[k], h, dx1[k], dx2[k], dx3[k], dx4[k]);
      p[k] += (h / 6.0) * (dp1[k] + 2.0 * dp2[k] + 2.0 * dp3[k] + dp4[k]);
    }
  }
  result.reached = x;
  return result;
}

}  // namespace

Variations logMapVariation(const Vec3& c, const Vec3& y, const Variations& dy) {
  const Vec3 tangent = y - y.dot(c) * c;
  const double s = tangent.norm();
  const Vec3 cross = c.cross(y);
  const double a = cross.norm(), b = c.dot(y);
  Variations dTangent = dy;
  dTangent.noalias() -= c * (c.transpose() * dy);
  if (s == 0.0 || a == 0.0) return dTangent;  // at the target: log_c is the identity to first order
  const double theta = std::atan2(a, b);
  const Row ds = (tangent / s).transpose() * dTangent;
  const Row da = (cross.cross(c) / a).transpose() * dy;  // variation of |c x y|
  const Row db = c.transpose() * dy;
  const Row dTheta = (b * da - a * db) / (a * a + b * b);
  Variations out = dTangent * (theta / s);
  out.noalias() += tangent * (dTheta / s - (theta / (s * s)) * ds);
  return out;
}

Integration integrate(const WendlandKernel& kernel, int steps, const Points& x0, const Points& a0, SphereLandmarkFlow* flow) {
  return integrateImpl(kernel, steps, x0, a0, flow, nullptr, nullptr);
}

TangentIntegration integrateWithTangents(const WendlandKernel& kernel, int steps, const Points& x0, const Points& a0,
                                         const std::vector<Variations>& momentumDirections) {
  std::vector<Variations> dX, dP = momentumDirections;
  for (const Variations& v : momentumDirections) dX.push_back(Variations::Zero(3, v.cols()));
  TangentIntegration result;
  result.reached = integrateImpl(kernel, steps, x0, a0, nullptr, &dX, &dP).reached;
  result.dReached = std::move(dX);
  return result;
}

}  // namespace ms::landmark_hamiltonian
