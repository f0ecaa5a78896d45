// The pipeline's flow of the vertices (sphere_flow_within_reach.h) is flowOnSphere bit for bit,
// and it does skip what the kernel cannot reach.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/correspondence/sphere_lddmm.h"
#include "core/mesh/icosphere.h"
#include "core/pipeline/sphere_flow_within_reach.h"

namespace ms {
namespace {

std::vector<Vec3> randomUnitVectors(int count, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  std::vector<Vec3> points;
  for (int k = 0; k < count; ++k) points.push_back(Vec3(normal(random), normal(random), normal(random)).normalized());
  return points;
}

// Targets: each source moved by `angle` (rad) about a random axis.
std::vector<Vec3> movedBy(const std::vector<Vec3>& sources, double angle, unsigned seed) {
  const std::vector<Vec3> axes = randomUnitVectors(static_cast<int>(sources.size()), seed);
  std::vector<Vec3> targets;
  for (size_t k = 0; k < sources.size(); ++k) {
    const Vec3 t = axes[k].cross(sources[k]).normalized();
    targets.push_back((std::cos(angle) * sources[k] + std::sin(angle) * t).normalized());
  }
  return targets;
}

void expectSameBitsAsFlowOnSphere(const std::vector<Vec3>& sources, double angle, double kernelWidth,
                                  pipeline::SphereFlowReach* reach) {
  SphereLddmmOptions options;
  options.kernelWidth = kernelWidth;
  const SphereLddmmResult shot = shootSphereLandmarks(sources, movedBy(sources, angle, 99u), options);
  std::vector<Vec3> points = makeIcosphere(4).vertices;
  points.insert(points.end(), sources.begin(), sources.end());  // the landmarks themselves follow exactly
  std::vector<Vec3> expected = points;
  flowOnSphere(shot.flow, expected);
  *reach = pipeline::flowOnSphereWithinReach(shot.flow, points);
  ASSERT_EQ(points.size(), expected.size());
  size_t differing = 0;
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i].x() != expected[i].x() || points[i].y() != expected[i].y() || points[i].z() != expected[i].z())
      ++differing;
  EXPECT_EQ(differing, 0u) << sources.size() << " landmarks, " << angle << " rad, width " << kernelWidth;
}

TEST(SphereFlowWithinReach, EqualsFlowOnSphereBitForBitAndSkipsWhatTheKernelCannotReach) {
  // 20 landmarks with a narrow kernel: most points see a few landmarks, some none.
  pipeline::SphereFlowReach reach;
  expectSameBitsAsFlowOnSphere(randomUnitVectors(20, 47u), 0.05, 0.3, &reach);
  const long points = 2562 + 20;
  EXPECT_GT(reach.fixedPoints, points / 10);
  EXPECT_LT(reach.landmarkVisits, points * 20 / 4) << "a narrow kernel should leave most landmarks out per point";
  EXPECT_GT(reach.displacementBound, 0.0);
}

TEST(SphereFlowWithinReach, EqualsFlowOnSphereForLargeDeformationsAndWideKernels) {
  pipeline::SphereFlowReach reach;
  // The 12 vertices of the icosahedron, well apart: 7 of them moved by 0.4 rad under the default-like
  // width of a 7-landmark sample, all 12 by 0.5 rad.
  const std::vector<Vec3> icosahedron = makeIcosphere(0).vertices;
  expectSameBitsAsFlowOnSphere({icosahedron.begin(), icosahedron.begin() + 7}, 0.4, 1.3, &reach);
  EXPECT_GT(reach.landmarkVisits, 0);
  expectSameBitsAsFlowOnSphere(icosahedron, 0.5, 1.0, &reach);
}

// Points go through the flow in blocks of several: fewer points than a block, and a block of
// moving points mixed with fixed ones, give flowOnSphere's bits too.
TEST(SphereFlowWithinReach, EqualsFlowOnSphereForASingleOrPartlyFixedBlock) {
  const std::vector<Vec3> sources = randomUnitVectors(5, 3u);
  SphereLddmmOptions options;
  options.kernelWidth = 0.4;
  const SphereLddmmResult shot = shootSphereLandmarks(sources, movedBy(sources, 0.1, 5u), options);
  std::vector<std::vector<Vec3>> cases = {{sources[0]}, {sources[1], -sources[1], sources[2]}};
  cases.push_back(randomUnitVectors(13, 8u));  // one block and a partial one, most points fixed
  for (const std::vector<Vec3>& start : cases) {
    std::vector<Vec3> expected = start, points = start;
    flowOnSphere(shot.flow, expected);
    const pipeline::SphereFlowReach reach = pipeline::flowOnSphereWithinReach(shot.flow, points);
    size_t moved = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(points[i].x(), expected[i].x()) << start.size() << " points, point " << i;
      EXPECT_EQ(points[i].y(), expected[i].y()) << start.size() << " points, point " << i;
      EXPECT_EQ(points[i].z(), expected[i].z()) << start.size() << " points, point " << i;
      if (points[i] != start[i]) ++moved;
    }
    EXPECT_GT(moved, 0u) << start.size() << " points: the flow must move some";
    EXPECT_LE(reach.fixedPoints + static_cast<long>(moved), static_cast<long>(start.size()));
  }
}

}  // namespace
}  // namespace ms
