#include "core/pipeline/sphere_flow_within_reach.h"

#include <algorithm>
#include <array>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ms::pipeline {
namespace {

using landmark_hamiltonian::projectTangent;
using landmark_hamiltonian::rk4Step;

// Slack for the rounding of the distances compared against the reach (they are O(1)).
constexpr double kReachMargin = 1e-9;

// Two doubles with elementwise arithmetic: a vector type of GCC and Clang, one SIMD register where
// the machine has them (SSE2 on every x86-64), two scalars elsewhere. IEEE operations either way.
using DoublePairVector = double __attribute__((vector_size(16)));
using MaskPairVector = long long __attribute__((vector_size(16)));
struct DoublePair {
  DoublePairVector v;
};
inline DoublePair operator+(DoublePair a, DoublePair b) { return {a.v + b.v}; }
inline DoublePair operator+(DoublePair a, double b) { return {a.v + b}; }
inline DoublePair operator-(DoublePair a, DoublePair b) { return {a.v - b.v}; }
inline DoublePair operator-(double a, DoublePair b) { return {a - b.v}; }
inline DoublePair operator*(DoublePair a, DoublePair b) { return {a.v * b.v}; }
inline DoublePair operator*(double a, DoublePair b) { return {a * b.v}; }
inline DoublePair operator/(DoublePair a, DoublePair b) { return {a.v / b.v}; }
inline DoublePair operator/(DoublePair a, double b) { return {a.v / b}; }
inline DoublePair sqrt(DoublePair a) {  // correctly rounded, as std::sqrt
#if defined(__SSE2__)
  return {_mm_sqrt_pd(a.v)};
#else
  return {DoublePairVector{std::sqrt(a.v[0]), std::sqrt(a.v[1])}};
#endif
}

// a where the mask is set, else +0.0 (whose bits are all 0).
inline DoublePair keptWhere(MaskPairVector mask, DoublePair a) {
  return {(DoublePairVector)((MaskPairVector)a.v & mask)};
}

// Points flowed together, stage by stage: eight, as four pairs.
constexpr int kPairs = 4;
constexpr int kLanes = 2 * kPairs;
using LanePoints = std::array<Vec3, kLanes>;

// The field at kLanes points: fieldSum (landmark_hamiltonian.h) over the listed landmarks, in
// their index order with the same arithmetic, then projectTangent; equal bits when every other
// landmark's kernel value is 0. Outside the support (d2 / width^2 >= 1) WendlandKernel::value is
// exactly 0 and fieldSum adds nothing; here the lane adds an exact 0 instead, which leaves the sum's
// bits (it starts at +0 and so never becomes -0). Without branches the lanes' divisions and square
// roots overlap, one vector instruction for each pair: one point's RK4 stages alone are a chain of
// dependent divisions and square roots that leaves the processor waiting.
void blockVelocities(const WendlandKernel& kernel, const LanePoints& y, const std::vector<Vec3>& x,
                     const std::vector<Vec3>& a, const int* landmarks, int count, LanePoints& velocity) {
  DoublePair px[kPairs], py[kPairs], pz[kPairs], sx[kPairs], sy[kPairs], sz[kPairs];
  for (int p = 0; p < kPairs; ++p) {
    px[p] = {DoublePairVector{y[2 * p].x(), y[2 * p + 1].x()}};
    py[p] = {DoublePairVector{y[2 * p].y(), y[2 * p + 1].y()}};
    pz[p] = {DoublePairVector{y[2 * p].z(), y[2 * p + 1].z()}};
    sx[p] = sy[p] = sz[p] = {DoublePairVector{0.0, 0.0}};
  }
  const double width2 = kernel.width * kernel.width;
  for (int m = 0; m < count; ++m) {
    const Vec3& xl = x[landmarks[m]];
    const Vec3& al = a[landmarks[m]];
    for (int p = 0; p < kPairs; ++p) {
      const DoublePair dx = {px[p].v - xl.x()}, dy = {py[p].v - xl.y()}, dz = {pz[p].v - xl.z()};
      const DoublePair r2 = {(dx * dx + dy * dy + dz * dz).v / width2};  // (y - x_l).squaredNorm() / width^2
      const MaskPairVector inside = ~(r2.v >= 1.0);  // the kernel's own test (a NaN is "inside")
      const DoublePair phi = WendlandKernel::insideValue(keptWhere(inside, r2));
      const DoublePair kept = keptWhere(inside, phi);
      sx[p] = sx[p] + al.x() * kept;
      sy[p] = sy[p] + al.y() * kept;
      sz[p] = sz[p] + al.z() * kept;
    }
  }
  for (int j = 0; j < kLanes; ++j) {
    const int p = j / 2, lane = j % 2;
    velocity[j] = projectTangent(y[j], Vec3(sx[p].v[lane], sy[p].v[lane], sz[p].v[lane]));
  }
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

  // The points that move are flowed kLanes at a time (blockVelocities); a block sums the union of
  // its points' landmark lists, which adds exact zeros for the landmarks a point cannot reach.
  struct Block {
    std::array<size_t, kLanes> index{};
    int filled = 0;
    std::vector<char> listed;  // per landmark: in some point's list
  } block;
  block.listed.assign(landmarks, 0);
  std::vector<int> blockLandmarks;
  blockLandmarks.reserve(landmarks);
  const double h = 1.0 / flow.steps;
  const WendlandKernel& kernel = flow.kernel;
  const auto flowBlock = [&] {
    if (block.filled == 0) return;
    blockLandmarks.clear();
    for (size_t l = 0; l < landmarks; ++l)
      if (block.listed[l]) blockLandmarks.push_back(static_cast<int>(l));
    std::fill(block.listed.begin(), block.listed.end(), 0);
    // Unused lanes repeat the first point and are dropped at the end.
    LanePoints y;
    for (int j = 0; j < kLanes; ++j) y[j] = points[block.index[j < block.filled ? j : 0]];
    LanePoints k1, k2, k3, k4, at;
    const int* list = blockLandmarks.data();
    const int count = static_cast<int>(blockLandmarks.size());
    for (int step = 0; step < flow.steps; ++step) {
      const auto* x = &flow.stagePositions[4 * step];
      const auto* a = &flow.stageMomenta[4 * step];
      blockVelocities(kernel, y, x[0], a[0], list, count, k1);
      for (int j = 0; j < kLanes; ++j) at[j] = y[j] + (h / 2.0) * k1[j];
      blockVelocities(kernel, at, x[1], a[1], list, count, k2);
      for (int j = 0; j < kLanes; ++j) at[j] = y[j] + (h / 2.0) * k2[j];
      blockVelocities(kernel, at, x[2], a[2], list, count, k3);
      for (int j = 0; j < kLanes; ++j) at[j] = y[j] + h * k3[j];
      blockVelocities(kernel, at, x[3], a[3], list, count, k4);
      for (int j = 0; j < kLanes; ++j) y[j] = rk4Step(y[j], h, k1[j], k2[j], k3[j], k4[j]);
    }
    for (int j = 0; j < block.filled; ++j) points[block.index[j]] = y[j];
    block.filled = 0;
  };

  constexpr size_t kChunk = 4096;
  for (size_t begin = 0; begin < points.size(); begin += kChunk) {
    progress.step(static_cast<double>(begin) / static_cast<double>(points.size()), "LDDMM flow");
    const size_t end = std::min(points.size(), begin + kChunk);
    for (size_t i = begin; i < end; ++i) {
      long near = 0;
      for (size_t l = 0; l < landmarks; ++l) {
        if ((points[i] - centre[l]).squaredNorm() < reachSquared[l]) {
          block.listed[l] = 1;
          ++near;
        }
      }
      if (near == 0) {
        ++reach.fixedPoints;  // the field is 0 all along: flowOnSphere leaves the point's bits too
        continue;
      }
      reach.landmarkVisits += near;
      block.index[block.filled++] = i;
      if (block.filled == kLanes) flowBlock();
    }
  }
  flowBlock();
  progress.step(1.0, "LDDMM flow");
  return reach;
}

}  // namespace ms::pipeline
