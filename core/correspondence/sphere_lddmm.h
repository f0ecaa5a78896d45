#pragma once
// Landmark-matching diffeomorphisms of the sphere by large deformations (LDDMM), after Glaunès,
// Vaillant & Miller, "Landmark matching via large deformation diffeomorphisms on the sphere",
// J. Math. Imaging Vis. 20, 2004.
//
// Velocity fields are v_t(y) = sum_k phi(|y - x_k(t)|) P_y a_k(t) with P_y = I - y y^T / |y|^2 and
// the Wendland kernel phi (sphere_kernel.h). The landmark trajectories x_k and momenta p_k follow
// the Hamiltonian geodesic equations (ibid. Sec. 4, written in R^3 with degree-0 projections so the
// flow stays on T*S^2):
//   H(x, p)  = 1/2 sum_kl phi(|x_k - x_l|) <a_k, a_l>,   a_k = P_{x_k} p_k,
//   dx_k/dt  = dH/dp_k = v_t(x_k),    dp_k/dt = -dH/dx_k,
// integrated over t in [0, 1] with classical RK4 (points re-normalized after every step). The
// initial tangent momenta are found by shooting: Newton / Levenberg-Marquardt on the 2n tangent
// coordinates with the exact Jacobian of the discrete map (the tangent-linear map of the RK4
// integration, landmark_hamiltonian.h; reused for chord steps while they converge fast), starting
// from the linearized solution sum_l phi_kl a_l = log_{x_k}(c_k), until every landmark reaches its
// target within `shootingTolerance`. Every other point then flows through the same time-dependent field with the
// same RK4 steps (stage by stage), so a point placed on a landmark follows it bit for bit.
//
// Step count: at least `minSteps`, raised until h * B(t) / width <= maxStepDeformation on every
// step, with B = max_l sum_{k : |x_k - x_l| < 2 width} |a_k| bounding the speed anywhere (a bound on
// |Dv| h, which keeps every RK4 step a small perturbation of the identity).
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/correspondence/landmark_hamiltonian.h"
#include "core/correspondence/sphere_kernel.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct SphereLddmmOptions {
  // Chordal support radius of the kernel. Default: kernelWidthFactor * the median, over the target
  // landmarks, of the chordal distance to the nearest other target (1.0 for a single landmark).
  std::optional<double> kernelWidth;
  double kernelWidthFactor = 2.0;
  double shootingTolerance = 1e-12;  // rad: the shooting stops when every landmark is this close
  double requiredTolerance = 1e-9;   // rad: NumericalError when the shooting cannot reach this
  int maxShootingIterations = 60;
  int minSteps = 16;
  double maxStepDeformation = 0.025;  // per RK4 step, h * B(t) / width (see above)
  int maxSteps = 4096;
  // For messages: landmark names (one per landmark) and what the landmarks belong to.
  std::vector<std::string> landmarkNames;
  std::string context = "the landmark set";
};

struct SphereLddmmResult {
  SphereLandmarkFlow flow;
  std::vector<Vec3> initialMomenta;  // a_k(0), tangent at the sources
  std::vector<Vec3> reached;         // x_k(1)
  double energy = 0.0;               // H(0) = 1/2 int_0^1 |v_t|_V^2 dt
  double landmarkResidual = 0.0;     // max_k geodesic |x_k(1), c_k| (rad)
  double kernelWidth = 0.0;
  int shootingIterations = 0;
  int jacobianEvaluations = 0;       // exact (tangent-linear) Jacobians the shooting computed
  int steps = 0;
  double maxStepDeformation = 0.0;   // the largest h * B(t) / width over the steps
};

// Throws InvalidInputError when two landmarks are at the same place (chordal distance < 1e-9),
// naming both.
void requireDistinctLandmarks(const std::vector<Vec3>& points, const std::vector<std::string>& names,
                              const std::string& context);

// The default kernel width for `targets` (see SphereLddmmOptions::kernelWidth).
double defaultSphereKernelWidth(const std::vector<Vec3>& targets, double factor = 2.0);

// Shoots the geodesic that carries unit `sources` onto unit `targets`. Throws InvalidInputError for
// unequal sizes, non-unit or coinciding landmarks; NumericalError when the tolerance is not reached.
SphereLddmmResult shootSphereLandmarks(const std::vector<Vec3>& sources, const std::vector<Vec3>& targets,
                                       const SphereLddmmOptions& options = {}, const Progress& progress = {});

// Moves unit `points` (in place) through the recorded field from t = 0 to 1.
void flowOnSphere(const SphereLandmarkFlow& flow, std::vector<Vec3>& points, const Progress& progress = {});

}  // namespace ms
