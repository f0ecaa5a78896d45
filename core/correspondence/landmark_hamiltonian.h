#pragma once
// The landmark Hamiltonian system of the sphere LDDMM (Glaunès, Vaillant & Miller 2004, Sec. 4;
// the equations are in sphere_lddmm.h), its RK4 integration, and the tangent-linear map of that
// discrete integration: the exact derivative of the reached landmarks with respect to the initial
// momenta, obtained by differentiating every RK4 stage (the variational equations integrated with
// the same scheme), so that it is the derivative of the discrete map the shooting solves, not of
// the continuous flow.
#include <Eigen/Core>
#include <vector>

#include "core/correspondence/sphere_kernel.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

// The recorded time-dependent field: landmark positions and projected momenta at every RK4 stage.
struct SphereLandmarkFlow {
  WendlandKernel kernel;
  int steps = 0;
  // [4 * step + stage][landmark], stage 0..3 in RK4 order; t = (step + {0, .5, .5, 1}) / steps.
  std::vector<std::vector<Vec3>> stagePositions;
  std::vector<std::vector<Vec3>> stageMomenta;
};

namespace landmark_hamiltonian {

using Points = std::vector<Vec3>;
// D variations of one landmark's position or momentum, one per column; row-major so that the
// per-landmark arithmetic runs along the D columns.
using Variations = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

inline Vec3 projectTangent(const Vec3& y, const Vec3& w) { return w - y * (y.dot(w) / y.dot(y)); }

// sum_l phi(|y - x_l|) a_l: the unprojected field. One function for landmarks and points alike, so
// a point on a landmark gets exactly the landmark's velocity.
inline Vec3 fieldSum(const WendlandKernel& kernel, const Vec3& y, const Points& x, const Points& a) {
  Vec3 s = Vec3::Zero();
  for (size_t l = 0; l < x.size(); ++l) {
    const double phi = kernel.value((y - x[l]).squaredNorm());
    if (phi != 0.0) s += phi * a[l];
  }
  return s;
}

inline Vec3 velocityAt(const WendlandKernel& kernel, const Vec3& y, const Points& x, const Points& a) {
  return projectTangent(y, fieldSum(kernel, y, x, a));
}

// The RK4 update of a point before its re-projection on the sphere.
inline Vec3 rk4Increment(const Vec3& y, double h, const Vec3& k1, const Vec3& k2, const Vec3& k3, const Vec3& k4) {
  return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// One RK4 step of a point, re-projected on the sphere. A point the field does not reach (outside the
// kernel's support) keeps its exact bits.
inline Vec3 rk4Step(const Vec3& y, double h, const Vec3& k1, const Vec3& k2, const Vec3& k3, const Vec3& k4) {
  if (k1.isZero(0.0) && k2.isZero(0.0) && k3.isZero(0.0) && k4.isZero(0.0)) return y;
  return rk4Increment(y, h, k1, k2, k3, k4).normalized();
}

struct Integration {
  Points reached;
  double maxStepDeformation = 0.0;  // the largest h * B(t) / width over the stages (sphere_lddmm.h)
};

// Integrates the landmark system from positions x0 and momenta a0 over t in [0, 1] with `steps` RK4
// steps; records the stages into `flow` if given.
Integration integrate(const WendlandKernel& kernel, int steps, const Points& x0, const Points& a0,
                      SphereLandmarkFlow* flow = nullptr);

struct TangentIntegration {
  Points reached;                   // bit for bit integrate(...).reached
  std::vector<Variations> dReached;  // d x_k(1) / d(direction j), column j
};

// The same integration together with its tangent-linear map: the initial momenta are varied along
// D directions (momentumDirections[k] is 3 x D: how p_k(0) changes along each direction; the
// sources are fixed), and dReached is the exact derivative of the discrete map along each of them.
TangentIntegration integrateWithTangents(const WendlandKernel& kernel, int steps, const Points& x0, const Points& a0,
                                         const std::vector<Variations>& momentumDirections);

// Variation of sphere::logMap(c, y) along dy (3 x D): the derivative of the shooting's residual
// log_{c_k}(x_k(1)).
Variations logMapVariation(const Vec3& c, const Vec3& y, const Variations& dy);

}  // namespace landmark_hamiltonian
}  // namespace ms
