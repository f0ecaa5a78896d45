#include "core/correspondence/sphere_lddmm.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/common/errors.h"
#include "core/correspondence/landmark_hamiltonian.h"
#include "core/correspondence/sphere_geometry.h"

namespace ms {
namespace {

// The step count `wanted` rounded up; one more than options.maxSteps when it is larger or not
// finite (a huge or infinite step deformation), which the shooting then refuses with its message
// instead of converting an out-of-range double to int.
int stepCountWithin(double wanted, const SphereLddmmOptions& options) {
  if (!(wanted <= static_cast<double>(options.maxSteps))) return options.maxSteps + 1;
  return std::max(1, static_cast<int>(std::ceil(wanted)));
}

using landmark_hamiltonian::integrate;
using landmark_hamiltonian::logMapVariation;
using landmark_hamiltonian::Points;
using landmark_hamiltonian::projectTangent;
using landmark_hamiltonian::rk4Step;
using landmark_hamiltonian::velocityAt;
using landmark_hamiltonian::Variations;

std::string landmarkName(const std::vector<std::string>& names, size_t k) {
  if (k < names.size()) return "'" + names[k] + "'";
  return std::to_string(k);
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
  // The residual and its exact Jacobian with respect to u: the tangent-linear map of the RK4
  // integration along the 2n coordinate directions, composed with the derivative of the residual.
  Eigen::VectorXd evaluate(int steps, const Eigen::VectorXd& u, Eigen::MatrixXd& jacobian) const {
    const size_t n = sources.size();
    std::vector<Variations> directions(n, Variations::Zero(3, 2 * n));
    for (size_t k = 0; k < n; ++k) {
      directions[k].col(2 * k) = e1[k];
      directions[k].col(2 * k + 1) = e2[k];
    }
    const landmark_hamiltonian::TangentIntegration flow =
        landmark_hamiltonian::integrateWithTangents(kernel, steps, sources, momenta(u), directions);
    jacobian.resize(2 * n, 2 * n);
    for (size_t k = 0; k < n; ++k) {
      const Variations dLog = logMapVariation(targets[k], flow.reached[k], flow.dReached[k]);
      jacobian.row(2 * k) = f1[k].transpose() * dLog;
      jacobian.row(2 * k + 1) = f2[k].transpose() * dLog;
    }
    return residual(flow.reached);
  }
};

double maxLandmarkError(const Eigen::VectorXd& r) {
  double m = 0.0;
  for (Eigen::Index k = 0; k < r.size() / 2; ++k) m = std::max(m, std::hypot(r[2 * k], r[2 * k + 1]));
  return m;
}

// The Jacobian the Newton steps use: exact where it was computed, and reused for the next steps
// (chord steps) while they still shrink the residual at least kChordContraction-fold, because one
// tangent-linear pass costs about as much as 2n residual evaluations. A step that does not shrink
// the residual gets a fresh Jacobian before any damping.
struct ShootingJacobian {
  static constexpr double kChordContraction = 0.5;
  Eigen::MatrixXd matrix;
  Eigen::FullPivLU<Eigen::MatrixXd> lu;
  bool current = false;  // computed at the present u and step count
  int evaluations = 0;

  // Recomputes the Jacobian at u; returns the residual there (bit for bit Shooting::evaluate's).
  Eigen::VectorXd refresh(const Shooting& shooting, int steps, const Eigen::VectorXd& u) {
    Eigen::VectorXd r = shooting.evaluate(steps, u, matrix);
    lu.compute(matrix);
    current = true;
    ++evaluations;
    return r;
  }
};

// Newton / Levenberg-Marquardt on the tangent coordinates. Returns the iterations used.
int solveShooting(const Shooting& shooting, int steps, Eigen::VectorXd& u, ShootingJacobian& jacobian,
                  const SphereLddmmOptions& options, const Progress& progress) {
  Eigen::VectorXd r = shooting.evaluate(steps, u);
  jacobian.current = false;
  bool stale = jacobian.matrix.size() == 0;
  double lambda = 0.0;
  for (int iteration = 0; iteration < options.maxShootingIterations; ++iteration) {
    progress.step(std::min(1.0, iteration / 10.0), "LDDMM shooting");
    if (maxLandmarkError(r) <= options.shootingTolerance) return iteration;
    if (stale) r = jacobian.refresh(shooting, steps, u);
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      Eigen::VectorXd delta;
      if (lambda == 0.0) {
        delta = -jacobian.lu.solve(r);
      } else {
        Eigen::MatrixXd normal = jacobian.matrix.transpose() * jacobian.matrix;
        normal.diagonal() += lambda * normal.diagonal().cwiseMax(1e-12);
        delta = -normal.ldlt().solve(jacobian.matrix.transpose() * r);
      }
      const Eigen::VectorXd candidate = u + delta;
      const Eigen::VectorXd rCandidate = shooting.evaluate(steps, candidate);
      if (delta.allFinite() && rCandidate.allFinite() && rCandidate.norm() < r.norm()) {
        stale = rCandidate.norm() > ShootingJacobian::kChordContraction * r.norm();
        u = candidate;
        r = rCandidate;
        improved = true;
        jacobian.current = false;
        lambda = lambda == 0.0 ? 0.0 : lambda / 10.0;
        if (lambda < 1e-8) lambda = 0.0;
      } else if (!jacobian.current) {
        r = jacobian.refresh(shooting, steps, u);  // a reused Jacobian failed: retry Newton with the exact one
        lambda = 0.0;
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
      steps = stepCountWithin(steps * deformation / options.maxStepDeformation, options);
  }
  int iterations = 0;
  ShootingJacobian jacobian;  // carried across step refinements as the first (reused) Jacobian
  for (int refinement = 0;; ++refinement) {
    if (steps > options.maxSteps)
      throw NumericalError("LDDMM on the sphere: " + options.context + " needs more than " +
                           std::to_string(options.maxSteps) + " time steps (the deformation is too large for kernel width " +
                           std::to_string(result.kernelWidth) + "; the largest landmark move is " +
                           std::to_string(largestMove) + " rad)." +
                           closeLandmarksHint(sources, targets, options.landmarkNames, result.kernelWidth));
    iterations += solveShooting(shooting, steps, u, jacobian, options, progress.sub(0.0, 0.9));
    const landmark_hamiltonian::Integration check = integrate(shooting.kernel, steps, sources, shooting.momenta(u), nullptr);
    if (check.maxStepDeformation <= options.maxStepDeformation * (1.0 + 1e-9) || refinement >= 4) break;
    steps = stepCountWithin(steps * check.maxStepDeformation / options.maxStepDeformation * 1.1, options);
  }

  result.initialMomenta = shooting.momenta(u);
  const landmark_hamiltonian::Integration final = integrate(shooting.kernel, steps, sources, result.initialMomenta, &result.flow);
  result.reached = final.reached;
  result.steps = steps;
  result.maxStepDeformation = final.maxStepDeformation;
  result.shootingIterations = iterations;
  result.jacobianEvaluations = jacobian.evaluations;
  size_t worst = 0;
  for (size_t k = 0; k < n; ++k) {
    const double error = sphere::geodesicDistance(final.reached[k], targets[k]);
    if (error > result.landmarkResidual) result.landmarkResidual = error, worst = k;
    for (size_t l = 0; l < n; ++l)
      result.energy += 0.5 * shooting.kernel.value((sources[k] - sources[l]).squaredNorm()) *
                       result.initialMomenta[k].dot(result.initialMomenta[l]);
  }
  if (!(result.landmarkResidual <= options.requiredTolerance)) {
    std::ostringstream message;
    message << "LDDMM on the sphere: the shooting for " << options.context << " stopped with a landmark error of "
            << result.landmarkResidual << " rad at landmark " << landmarkName(options.landmarkNames, worst) << " (required "
            << options.requiredTolerance << " rad)."
            << closeLandmarksHint(sources, targets, options.landmarkNames, result.kernelWidth);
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

}  // namespace ms
