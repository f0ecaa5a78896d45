#include "core/pipeline/sphere_flow_within_reach.h"

#include <algorithm>
#include <cmath>

namespace ms::pipeline {
namespace {

using landmark_hamiltonian::projectTangent;
using landmark_hamiltonian::rk4Step;

// Slack for the rounding of the distances compared against the reach (they are O(1)).
constexpr double kReachMargin = 1e-9;

// fieldSum (landmark_hamiltonian.h) over the listed landmarks only, same order and arithmetic:
// equal bits when every other landmark's kernel value is 0. A landmark with d2 >= outside (width^2
// and a relative 1e-12 above) is skipped before the kernel's division: there d2 / width^2 rounds
// to >= 1, so WendlandKernel::value returns exactly 0 and fieldSum adds nothing either.
inline __attribute__((always_inline)) Vec3 velocityWithin(const WendlandKernel& kernel, double outside,
                                                          const Vec3& y, const std::vector<Vec3>& x,
                                                          const std::vector<Vec3>& a, const int* landmarks,
                                                          int count) {
  Vec3 s = Vec3::Zero();
  for (int m = 0; m < count; ++m) {
    const int l = landmarks[m];
    const double d2 = (y - x[l]).squaredNorm();
    if (d2 >= outside) continue;
    const double phi = kernel.value(d2);
    if (phi != 0.0) s += phi * a[l];
  }
  return projectTangent(y, s);
}

// D of the header: how far from its start any point at which a moving point's field is evaluated
// can be.
double displacementBound(const SphereLandmarkFlow& flow) {
  const double h = 1.0 / flow.steps;
  const double reach = 2.0 * flow.kernel.width;
  double total = 0.0, largestStep = 0.0;
  for (int step = 0; step < flow.steps; ++step) {
    double speed = 0.0;  // V_s
    for (int stage = 0; stage < 4; ++stage) {
      const std::vector<Vec3>& x = flow.stagePositions[4 * step + stage];
      const std::vector<Vec3>& a = flow.stageMomenta[4 * step + stage];
      for (size_t l = 0; l < x.size(); ++l) {
        double sum = 0.0;
        for (size_t k = 0; k < x.size(); ++k)
          if ((x[k] - x[l]).norm() < reach) sum += a[k].norm();
        speed = std::max(speed, sum);
      }
    }
    const double move = h * speed;
    // Radial re-projection of y + d (|y| = 1): chord <= asin|d| <= 1.0017 |d| for |d| <= 0.1, 2 |d| always.
    total += (move <= 0.1 ? 1.01 : 2.0) * move;
    largestStep = std::max(largestStep, move);
  }
  return total + largestStep;  // the RK4 stages are evaluated up to h V_s beyond the step's start
}

}  // namespace

SphereFlowReach flowOnSphereWithinReach(const SphereLandmarkFlow& flow, std::vector<Vec3>& points,
                                        const Progress& progress) {
  SphereFlowReach reach;
  if (flow.steps <= 0 || flow.stagePositions.empty()) return reach;
  const size_t landmarks = flow.stagePositions.front().size();
  reach.displacementBound = displacementBound(flow);
  // Each landmark's trajectory in a ball (centre, radius); a point reaches it when its start is
  // within width + radius + D of the centre.
  std::vector<Vec3> centre(landmarks, Vec3::Zero());
  std::vector<double> reachSquared(landmarks, 0.0);
  for (size_t l = 0; l < landmarks; ++l) {
    for (const auto& stage : flow.stagePositions) centre[l] += stage[l];
    if (centre[l].norm() > 1e-6) centre[l].normalize();
    double radius = 0.0;
    for (const auto& stage : flow.stagePositions) radius = std::max(radius, (stage[l] - centre[l]).norm());
    const double r = flow.kernel.width + radius + reach.displacementBound + kReachMargin;
    reachSquared[l] = r * r;
  }

  const double h = 1.0 / flow.steps;
  const WendlandKernel& kernel = flow.kernel;
  const double outside = kernel.width * kernel.width * (1.0 + 1e-12);
  std::vector<int> near;
  near.reserve(landmarks);
  constexpr size_t kChunk = 4096;
  for (size_t begin = 0; begin < points.size(); begin += kChunk) {
    progress.step(static_cast<double>(begin) / static_cast<double>(points.size()), "LDDMM flow");
    const size_t end = std::min(points.size(), begin + kChunk);
    for (size_t i = begin; i < end; ++i) {
      Vec3 y = points[i];
      near.clear();
      for (size_t l = 0; l < landmarks; ++l)
        if ((y - centre[l]).squaredNorm() < reachSquared[l]) near.push_back(static_cast<int>(l));
      if (near.empty()) {
        ++reach.fixedPoints;  // the field is 0 all along: flowOnSphere leaves the point's bits too
        continue;
      }
      reach.landmarkVisits += static_cast<long>(near.size());
      const int* list = near.data();
      const int count = static_cast<int>(near.size());
      for (int step = 0; step < flow.steps; ++step) {
        const auto* x = &flow.stagePositions[4 * step];
        const auto* a = &flow.stageMomenta[4 * step];
        const Vec3 k1 = velocityWithin(kernel, outside, y, x[0], a[0], list, count);
        const Vec3 k2 = velocityWithin(kernel, outside, y + (h / 2.0) * k1, x[1], a[1], list, count);
        const Vec3 k3 = velocityWithin(kernel, outside, y + (h / 2.0) * k2, x[2], a[2], list, count);
        const Vec3 k4 = velocityWithin(kernel, outside, y + h * k3, x[3], a[3], list, count);
        y = rk4Step(y, h, k1, k2, k3, k4);
      }
      points[i] = y;
    }
  }
  progress.step(1.0, "LDDMM flow");
  return reach;
}

}  // namespace ms::pipeline
