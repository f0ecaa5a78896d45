#include "core/correspondence/sphere_lddmm.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/common/errors.h"
#include "core/correspondence/sphere_geometry.h"

namespace ms {
namespace {

using Points = std::vector<Vec3>;

std::string landmarkName(const std::vector<std::string>& names, size_t k) {
  if (k < names.size()) return "'" + names[k] + "'";
  return std::to_string(k);
}

Vec3 projectTangent(const Vec3& y, const Vec3& w) { return w - y * (y.dot(w) / y.dot(y)); }

// sum_l phi(|y - x_l|) a_l: the unprojected field. One function for landmarks and points alike, so
// a point on a landmark gets exactly the landmark's velocity.
Vec3 fieldSum(const WendlandKernel& kernel, const Vec3& y, const Points& x, const Points& a) {
  Vec3 s = Vec3::Zero();
  for (size_t l = 0; l < x.size(); ++l) {
    const double phi = kernel.value((y - x[l]).squaredNorm());
    if (phi != 0.0) s += phi * a[l];
  }
  return s;
}

Vec3 velocityAt(const WendlandKernel& kernel, const Vec3& y, const Points& x, const Points& a) {
  return projectTangent(y, fieldSum(kernel, y, x, a));
}

// Right-hand side of the Hamiltonian system; `a` receives the projected momenta of this state.
void hamiltonianRates(const WendlandKernel& kernel, const Points& x, const Points& p, Points& a, Points& dx, Points& dp) {
  const size_t n = x.size();
  a.resize(n);
  dx.resize(n);
  dp.resize(n);
  for (size_t k = 0; k < n; ++k) a[k] = projectTangent(x[k], p[k]);
  for (size_t k = 0; k < n; ++k) {
    const Vec3 s = fieldSum(kernel, x[k], x, a);
    dx[k] = projectTangent(x[k], s);
    Vec3 grad = Vec3::Zero();
    for (size_t l = 0; l < n; ++l) {
      if (l == k) continue;
      const Vec3 d = x[k] - x[l];
      const double g = kernel.gradientFactor(d.squaredNorm());
      if (g != 0.0) grad += (g * a[k].dot(a[l])) * d;
    }
    // d a_k / d x_k transposed applied to s (a_k = p - x (x.p) / (x.x)).
    const double xx = x[k].dot(x[k]);
    const double xp = x[k].dot(p[k]);
    const double xs = x[k].dot(s);
    grad += -(xp / xx) * s - (xs / xx) * p[k] + (2.0 * xp * xs / (xx * xx)) * x[k];
    dp[k] = -grad;
  }
}

Points axpy(const Points& x, double h, const Points& dx) {
  Points out(x.size());
  for (size_t k = 0; k < x.size(); ++k) out[k] = x[k] + h * dx[k];
  return out;
}

// One RK4 step of a point, re-projected on the sphere. A point the field does not reach (outside the
// kernel's support) keeps its exact bits.
Vec3 rk4Step(const Vec3& y, double h, const Vec3& k1, const Vec3& k2, const Vec3& k3, const Vec3& k4) {
  if (k1.isZero(0.0) && k2.isZero(0.0) && k3.isZero(0.0) && k4.isZero(0.0)) return y;
  return (y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)).normalized();
}

// Bound on |v| near any point: a point within the support of landmarks k and m has |x_k - x_m| <
// 2 width, so max_l sum_{k : |x_k - x_l| < 2 width} |a_k| bounds sum_k phi |a_k| everywhere.
double localMomentumBound(const WendlandKernel& kernel, const Points& x, const Points& a) {
  const double reach2 = 4.0 * kernel.width * kernel.width;
  double bound = 0.0;
  for (size_t l = 0; l < x.size(); ++l) {
    double sum = 0.0;
    for (size_t k = 0; k < x.size(); ++k)
      if ((x[k] - x[l]).squaredNorm() < reach2) sum += a[k].norm();
    bound = std::max(bound, sum);
  }
  return bound;
}

struct Integration {
  Points reached;
  double maxStepDeformation = 0.0;
};

// Integrates the landmark system from (x0, a0) for t in [0, 1]; records the stages into `flow` if given.
Integration integrate(const WendlandKernel& kernel, int steps, const Points& x0, const Points& a0, SphereLandmarkFlow* flow) {
  const size_t n = x0.size();
  const double h = 1.0 / steps;
  Points x = x0, p = a0;
  Points a1, a2, a3, a4, dx1, dx2, dx3, dx4, dp1, dp2, dp3, dp4;
  Integration result;
  if (flow) {
    flow->kernel = kernel;
    flow->steps = steps;
    flow->stagePositions.assign(4 * steps, {});
    flow->stageMomenta.assign(4 * steps, {});
  }
  for (int step = 0; step < steps; ++step) {
    hamiltonianRates(kernel, x, p, a1, dx1, dp1);
    const Points x2 = axpy(x, h / 2.0, dx1), p2 = axpy(p, h / 2.0, dp1);
    hamiltonianRates(kernel, x2, p2, a2, dx2, dp2);
    const Points x3 = axpy(x, h / 2.0, dx2), p3 = axpy(p, h / 2.0, dp2);
    hamiltonianRates(kernel, x3, p3, a3, dx3, dp3);
    const Points x4 = axpy(x, h, dx3), p4 = axpy(p, h, dp3);
    hamiltonianRates(kernel, x4, p4, a4, dx4, dp4);
    const Points* stagePositions[] = {&x, &x2, &x3, &x4};
    const Points* stageMomenta[] = {&a1, &a2, &a3, &a4};
    for (int s = 0; s < 4; ++s)
      result.maxStepDeformation =
          std::max(result.maxStepDeformation, h * localMomentumBound(kernel, *stagePositions[s], *stageMomenta[s]) / kernel.width);
    if (flow) {
      flow->stagePositions[4 * step] = x;
      flow->stagePositions[4 * step + 1] = x2;
      flow->stagePositions[4 * step + 2] = x3;
      flow->stagePositions[4 * step + 3] = x4;
      flow->stageMomenta[4 * step] = a1;
      flow->stageMomenta[4 * step + 1] = a2;
      flow->stageMomenta[4 * step + 2] = a3;
      flow->stageMomenta[4 * step + 3] = a4;
    }
    for (size_t k = 0; k < n; ++k) {
      x[k] = rk4Step(x[k], h, dx1[k], dx2[k], dx3[k], dx4[k]);
      p[k] += (h / 6.0) * (dp1[k] + 2.0 * dp2[k] + 2.0 * dp3[k] + dp4[k]);
    }
  }
  result.reached = x;
  return result;
}

struct Shooting {
  const Points& sources;
  const Points& targets;
  WendlandKernel kernel;
  std::vector<Vec3> e1, e2;    // tangent bases at the sources
  std::vector<Vec3> f1, f2;    // tangent bases at the targets

  Points momenta(const Eigen::VectorXd& u) const {
    Points a(sources.size());
    for (size_t k = 0; k < a.size(); ++k) a[k] = u[2 * k] * e1[k] + u[2 * k + 1] * e2[k];
    return a;
  }
  Eigen::VectorXd residual(const Points& reached) const {
    Eigen::VectorXd r(2 * reached.size());
    for (size_t k = 0; k < reached.size(); ++k) {
      const Vec3 l = sphere::logMap(targets[k], reached[k]);
      r[2 * k] = l.dot(f1[k]);
      r[2 * k + 1] = l.dot(f2[k]);
    }
    return r;
  }
  Eigen::VectorXd evaluate(int steps, const Eigen::VectorXd& u) const {
    return residual(integrate(kernel, steps, sources, momenta(u), nullptr).reached);
  }
};

double maxLandmarkError(const Eigen::VectorXd& r) {
  double m = 0.0;
  for (Eigen::Index k = 0; k < r.size() / 2; ++k) m = std::max(m, std::hypot(r[2 * k], r[2 * k + 1]));
  return m;
}

// Newton / Levenberg-Marquardt on the tangent coordinates. Returns the iterations used.
int solveShooting(const Shooting& shooting, int steps, Eigen::VectorXd& u, const SphereLddmmOptions& options,
                  const Progress& progress) {
  Eigen::VectorXd r = shooting.evaluate(steps, u);
  const Eigen::Index m = u.size();
  double lambda = 0.0;
  for (int iteration = 0; iteration < options.maxShootingIterations; ++iteration) {
    progress.step(std::min(1.0, iteration / 10.0), "LDDMM shooting");
    if (maxLandmarkError(r) <= options.shootingTolerance) return iteration;
    Eigen::MatrixXd jacobian(m, m);
    const double h = 1e-6 * std::max(1.0, u.cwiseAbs().maxCoeff());
    for (Eigen::Index j = 0; j < m; ++j) {
      Eigen::VectorXd plus = u, minus = u;
      plus[j] += h;
      minus[j] -= h;
      jacobian.col(j) = (shooting.evaluate(steps, plus) - shooting.evaluate(steps, minus)) / (2.0 * h);
    }
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      Eigen::VectorXd delta;
      if (lambda == 0.0) {
        delta = -jacobian.fullPivLu().solve(r);
      } else {
        Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
        normal.diagonal() += lambda * normal.diagonal().cwiseMax(1e-12);
        delta = -normal.ldlt().solve(jacobian.transpose() * r);
      }
      const Eigen::VectorXd candidate = u + delta;
      const Eigen::VectorXd rCandidate = shooting.evaluate(steps, candidate);
      if (delta.allFinite() && rCandidate.allFinite() && rCandidate.norm() < r.norm()) {
        u = candidate;
        r = rCandidate;
        improved = true;
        lambda = lambda == 0.0 ? 0.0 : lambda / 10.0;
        if (lambda < 1e-8) lambda = 0.0;
      } else {
        lambda = lambda == 0.0 ? 1e-4 : lambda * 10.0;
      }
    }
    if (!improved) return iteration + 1;  // at the rounding floor: the caller checks the tolerance
  }
  return options.maxShootingIterations;
}

// When two landmarks (as sources or as targets) are much closer than the kernel width, the smooth
// field cannot move them differently without huge momenta: the likely cause of a step-count
// failure. Names the closest pair and the kernel width that would resolve it; empty otherwise.
std::string closeLandmarksHint(const Points& sources, const Points& targets, const std::vector<std::string>& names,
                               double kernelWidth) {
  double closest = std::numeric_limits<double>::infinity();
  size_t a = 0, b = 0;
  for (size_t k = 0; k < sources.size(); ++k)
    for (size_t l = k + 1; l < sources.size(); ++l) {
      const double d = std::min((sources[k] - sources[l]).norm(), (targets[k] - targets[l]).norm());
      if (d < closest) closest = d, a = k, b = l;
    }
  if (!(4.0 * closest < kernelWidth)) return "";
  std::ostringstream hint;
  hint << std::setprecision(3) << " Landmarks " << landmarkName(names, a) << " and " << landmarkName(names, b)
       << " are only " << closest << " apart (chordal, on the unit sphere), far closer than the kernel width "
       << kernelWidth << ": a field that smooth cannot move them differently. A kernel_width of about "
       << 4.0 * closest << " (4 x their distance) resolves them; a width between that and " << kernelWidth
       << " gives a smoother map where it still does.";
  return hint.str();
}

}  // namespace

void requireDistinctLandmarks(const std::vector<Vec3>& points, const std::vector<std::string>& names,
                              const std::string& context) {
  for (size_t k = 0; k < points.size(); ++k)
    for (size_t l = k + 1; l < points.size(); ++l)
      if ((points[k] - points[l]).norm() < 1e-9)
        throw InvalidInputError("Landmarks " + landmarkName(names, k) + " and " + landmarkName(names, l) + " of " +
                                context + " are at the same place; a diffeomorphism cannot separate them.");
}

double defaultSphereKernelWidth(const std::vector<Vec3>& targets, double factor) {
  if (targets.size() < 2) return 1.0;
  std::vector<double> nearest(targets.size(), 2.0);
  for (size_t k = 0; k < targets.size(); ++k)
    for (size_t l = 0; l < targets.size(); ++l)
      if (l != k) nearest[k] = std::min(nearest[k], (targets[k] - targets[l]).norm());
  std::sort(nearest.begin(), nearest.end());
  const size_t n = nearest.size();
  const double median = n % 2 == 1 ? nearest[n / 2] : 0.5 * (nearest[n / 2 - 1] + nearest[n / 2]);
  return factor * median;
}

SphereLddmmResult shootSphereLandmarks(const std::vector<Vec3>& sources, const std::vector<Vec3>& targets,
                                       const SphereLddmmOptions& options, const Progress& progress) {
  if (sources.size() != targets.size())
    throw InvalidInputError("LDDMM on the sphere: " + std::to_string(sources.size()) + " source landmarks but " +
                            std::to_string(targets.size()) + " targets for " + options.context + ".");
  for (const Points* set : {&sources, &targets})
    for (size_t k = 0; k < set->size(); ++k)
      if (!(*set)[k].allFinite() || std::abs((*set)[k].norm() - 1.0) > 1e-9)
        throw InvalidInputError("LDDMM on the sphere: landmark " + landmarkName(options.landmarkNames, k) + " of " +
                                options.context + " is not a unit vector.");
  requireDistinctLandmarks(sources, options.landmarkNames, options.context);
  requireDistinctLandmarks(targets, options.landmarkNames, options.context + " (its targets)");

  SphereLddmmResult result;
  result.kernelWidth = options.kernelWidth ? *options.kernelWidth : defaultSphereKernelWidth(targets, options.kernelWidthFactor);
  if (!(result.kernelWidth > 0.0) || !std::isfinite(result.kernelWidth))
    throw InvalidInputError("LDDMM on the sphere: the kernel width must be positive, not " +
                            std::to_string(result.kernelWidth) + ".");
  const size_t n = sources.size();
  Shooting shooting{sources, targets, WendlandKernel{result.kernelWidth}, {}, {}, {}, {}};
  shooting.e1.resize(n), shooting.e2.resize(n), shooting.f1.resize(n), shooting.f2.resize(n);
  for (size_t k = 0; k < n; ++k) {
    sphere::tangentBasis(sources[k], shooting.e1[k], shooting.e2[k]);
    sphere::tangentBasis(targets[k], shooting.f1[k], shooting.f2[k]);
  }

  // Linearized start: sum_l phi_kl a_l = log_{x_k}(c_k) in the tangent coordinates at the sources.
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  Eigen::VectorXd rhs(2 * n);
  for (size_t k = 0; k < n; ++k) {
    const Vec3 l = sphere::logMap(sources[k], targets[k]);
    rhs[2 * k] = l.dot(shooting.e1[k]);
    rhs[2 * k + 1] = l.dot(shooting.e2[k]);
    for (size_t j = 0; j < n; ++j) {
      const double phi = shooting.kernel.value((sources[k] - sources[j]).squaredNorm());
      const Vec3 pj1 = projectTangent(sources[k], shooting.e1[j]), pj2 = projectTangent(sources[k], shooting.e2[j]);
      gram(2 * k, 2 * j) = phi * shooting.e1[k].dot(pj1);
      gram(2 * k, 2 * j + 1) = phi * shooting.e1[k].dot(pj2);
      gram(2 * k + 1, 2 * j) = phi * shooting.e2[k].dot(pj1);
      gram(2 * k + 1, 2 * j + 1) = phi * shooting.e2[k].dot(pj2);
    }
  }
  Eigen::VectorXd u = gram.fullPivLu().solve(rhs);
  if (!u.allFinite()) u.setZero();

  double largestMove = 0.0;
  for (size_t k = 0; k < n; ++k) largestMove = std::max(largestMove, sphere::geodesicDistance(sources[k], targets[k]));
  int steps = std::max(1, options.minSteps);
  {
    const double deformation = integrate(shooting.kernel, steps, sources, shooting.momenta(u), nullptr).maxStepDeformation;
    if (deformation > options.maxStepDeformation)
      steps = static_cast<int>(std::ceil(steps * deformation / options.maxStepDeformation));
  }
  int iterations = 0;
  for (int refinement = 0;; ++refinement) {
    if (steps > options.maxSteps)
      throw NumericalError("LDDMM on the sphere: " + options.context + " needs more than " +
                           std::to_string(options.maxSteps) + " time steps (the deformation is too large for kernel width " +
                           std::to_string(result.kernelWidth) + "; the largest landmark move is " +
                           std::to_string(largestMove) + " rad)." +
                           closeLandmarksHint(sources, targets, options.landmarkNames, result.kernelWidth));
    iterations += solveShooting(shooting, steps, u, options, progress.sub(0.0, 0.9));
    const Integration check = integrate(shooting.kernel, steps, sources, shooting.momenta(u), nullptr);
    if (check.maxStepDeformation <= options.maxStepDeformation * (1.0 + 1e-9) || refinement >= 4) break;
    steps = static_cast<int>(std::ceil(steps * check.maxStepDeformation / options.maxStepDeformation * 1.1));
  }

  result.initialMomenta = shooting.momenta(u);
  const Integration final = integrate(shooting.kernel, steps, sources, result.initialMomenta, &result.flow);
  result.reached = final.reached;
  result.steps = steps;
  result.maxStepDeformation = final.maxStepDeformation;
  result.shootingIterations = iterations;
  for (size_t k = 0; k < n; ++k) {
    result.landmarkResidual = std::max(result.landmarkResidual, sphere::geodesicDistance(final.reached[k], targets[k]));
    for (size_t l = 0; l < n; ++l)
      result.energy += 0.5 * shooting.kernel.value((sources[k] - sources[l]).squaredNorm()) *
                       result.initialMomenta[k].dot(result.initialMomenta[l]);
  }
  if (!(result.landmarkResidual <= options.requiredTolerance)) {
    std::ostringstream message;
    message << "LDDMM on the sphere: the shooting for " << options.context << " stopped with a landmark error of "
            << result.landmarkResidual << " rad (required " << options.requiredTolerance << " rad).";
    throw NumericalError(message.str());
  }
  progress.step(1.0, "LDDMM shooting");
  return result;
}

void flowOnSphere(const SphereLandmarkFlow& flow, std::vector<Vec3>& points, const Progress& progress) {
  const double h = 1.0 / flow.steps;
  const WendlandKernel& kernel = flow.kernel;
  constexpr size_t kChunk = 4096;
  for (size_t begin = 0; begin < points.size(); begin += kChunk) {
    progress.step(static_cast<double>(begin) / points.size(), "LDDMM flow");
    const size_t end = std::min(points.size(), begin + kChunk);
    for (size_t i = begin; i < end; ++i) {
      Vec3 y = points[i];
      for (int step = 0; step < flow.steps; ++step) {
        const auto* x = &flow.stagePositions[4 * step];
        const auto* a = &flow.stageMomenta[4 * step];
        const Vec3 k1 = velocityAt(kernel, y, x[0], a[0]);
        const Vec3 k2 = velocityAt(kernel, y + (h / 2.0) * k1, x[1], a[1]);
        const Vec3 k3 = velocityAt(kernel, y + (h / 2.0) * k2, x[2], a[2]);
        const Vec3 k4 = velocityAt(kernel, y + h * k3, x[3], a[3]);
        y = rk4Step(y, h, k1, k2, k3, k4);
      }
      points[i] = y;
    }
  }
  progress.step(1.0, "LDDMM flow");
}

SphereFoldReport measureSphereFolds(const std::vector<Triangle>& triangles, const std::vector<Vec3>& before,
                                    const std::vector<Vec3>& after) {
  SphereFoldReport report;
  report.minAreaRatio = std::numeric_limits<double>::infinity();
  for (const Triangle& t : triangles) {
    const double a0 = sphere::signedDoubleArea(before[t[0]], before[t[1]], before[t[2]]);
    if (!(a0 > 0.0)) {
      ++report.nonPositiveBefore;
      continue;
    }
    const double ratio = sphere::signedDoubleArea(after[t[0]], after[t[1]], after[t[2]]) / a0;
    report.minAreaRatio = std::min(report.minAreaRatio, ratio);
    if (!(ratio > 0.0)) ++report.foldedTriangles;
  }
  if (std::isinf(report.minAreaRatio)) report.minAreaRatio = 1.0;
  return report;
}

}  // namespace ms
