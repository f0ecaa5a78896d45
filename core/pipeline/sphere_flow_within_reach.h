#pragma once
// The flow of a specimen's vertices through the recorded LDDMM field (step 5, h_i = d_i o g_i o
// f_i), bit for bit flowOnSphere (core/correspondence/sphere_lddmm.h) but cheaper: the field at a
// point is a sum over the landmarks whose compactly supported kernel reaches it
// (sphere_kernel.h), and flowOnSphere skips the others only after measuring their distance at
// every RK4 stage of every step. Here each point first finds the landmarks it can ever reach:
//   landmark l's trajectory lies in the ball B(c_l, rho_l) (c_l its normalized mean position);
//   every point at which the point's field is evaluated lies within D of its start y_0, with
//   D = sum over steps of (1 + e) h V_s + max_s h V_s, with V_s = max over the step's stages and
//   landmarks l of sum_{k : |x_k - x_l| < 2 width} |a_k| bounding the speed |v| anywhere (a point
//   that moves is within width of some x_l, and every landmark acting on it within 2 width of x_l;
//   phi <= 1 and the tangent projection shortens; the bound of sphere_lddmm.h), e bounding the
//   radial re-projection (|normalize(y + d) - y| <= (1 + e)|d| for unit y);
//   so |y_0 - c_l| >= width + rho_l + D means phi = 0 for landmark l at every evaluation.
// The other landmarks are summed in their index order with the same arithmetic as flowOnSphere's
// fieldSum (one outside the support at an evaluation adds an exact 0, where fieldSum adds
// nothing), and a point that reaches none keeps its bits (as rk4Step does): the result is the same
// bits (test SphereFlowWithinReach.*). Eight points at a time go through the RK4 stages together,
// two per SIMD instruction, which is about 2.5 times faster than one after the other.
#include <vector>

#include "core/common/progress.h"
#include "core/correspondence/landmark_hamiltonian.h"

namespace ms::pipeline {

struct SphereFlowReach {
  double displacementBound = 0.0;  // D above
  long landmarkVisits = 0;         // sum over points of the landmarks each one evaluates
  long fixedPoints = 0;            // points no landmark reaches (left untouched)
};

// Moves unit `points` in place from t = 0 to 1 through `flow`, as flowOnSphere(flow, points).
SphereFlowReach flowOnSphereWithinReach(const SphereLandmarkFlow& flow, std::vector<Vec3>& points,
                                        const Progress& progress = {});

}  // namespace ms::pipeline
