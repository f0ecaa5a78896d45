// Group-wise refinement (groupwise_refinement.h): copies of one bumpy surface whose spherical maps
// are distorted between the landmarks by known smooth diffeomorphisms. The refinement must bring
// the remeshes closer to the truth (every copy's remesh equal to the undistorted one) and to their
// mean, never move a landmark (bit for bit) and never fold a triangle, on every step. The copies are
// congruent, so the landmark splines between them are the identity and the group's target is the
// average of the other copies' remeshes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/correspondence/groupwise_refinement.h"
#include "core/correspondence/sphere_geometry.h"
#include "core/mesh/icosphere.h"
#include "core/mesh/sphere_folds.h"
#include "core/mesh/surface_point.h"

namespace ms {
namespace {

// A closed surface with features to slide on: the icosphere pushed out by smooth bumps.
TriangleMesh bumpySurface(int level) {
  TriangleMesh mesh = makeIcosphere(level);
  for (Vec3& v : mesh.vertices)
    v *= 1.0 + 0.12 * std::sin(3.0 * v.x()) * std::cos(2.0 * v.y()) + 0.08 * std::sin(4.0 * v.z() + v.x());
  return mesh;
}

std::vector<Vec3> landmarkPoints() {
  std::vector<Vec3> points = {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0),
                              Vec3(0, -1, 0)};
  return points;
}

TEST(GroupwiseRefinement, SlidesTowardsTheTruthWithoutMovingLandmarksOrFolding) {
  const TriangleMesh surface = bumpySurface(4);
  const TriangleMesh sampling = makeIcosphere(4);
  const std::vector<Vec3> landmarks = landmarkPoints();
  GroupwiseRefinementOptions options;
  options.basisLevel = 2;
  options.fitLevel = 4;
  const SlidingField basis = makeSlidingField(landmarks, options);
  const TriangleMesh truthRemesh = resampleOnSphere(surface, makeIcosphere(4).vertices, sampling).remesh;

  // Specimen i: the surface's own sphere (its icosphere positions) distorted by a random field of
  // the same family, vanishing at the landmarks.
  std::mt19937_64 random(11);
  std::normal_distribution<double> normal(0.0, 0.04);
  const int count = 4;
  std::vector<std::vector<Vec3>> spheres(count), remeshes(count);
  for (int i = 0; i < count; ++i) {
    SlidingField distortion = basis;
    for (size_t k = 0; k < distortion.centres.size(); ++k) {
      Vec3 e1, e2;
      sphere::tangentBasis(distortion.centres[k], e1, e2);
      distortion.coefficients[k] = normal(random) * e1 + normal(random) * e2;
    }
    spheres[i] = makeIcosphere(4).vertices;
    flowSlidingField(distortion, 1.0, 16, spheres[i]);
    ASSERT_EQ(countSphericalFolds(surface.triangles, spheres[i]), 0);
    remeshes[i] = resampleOnSphere(surface, spheres[i], sampling).remesh.vertices;
  }
  std::vector<const std::vector<Vec3>*> pointers;
  for (const auto& r : remeshes) pointers.push_back(&r);
  double truthBefore = 0.0;
  for (const auto& r : remeshes) truthBefore += rmsDistance(r, truthRemesh.vertices) / count;
  const std::vector<Vec3> start0 = spheres[0];

  // The specimens' landmarks in 3D: the surface at the landmark directions (the distortions
  // leave them in place) plus the surface points of a few more sphere directions per specimen.
  std::vector<std::vector<std::optional<Vec3>>> landmarks3d(count);
  for (int i = 0; i < count; ++i)
    for (const Vec3& c : landmarks) {
      const SphereLocation at = SpherePointLocator(spheres[i], surface.triangles).locate(c);
      landmarks3d[i].push_back(evaluateSurfacePoint(surface, SurfacePoint{at.triangle, at.barycentric}));
    }
  std::vector<const std::vector<std::optional<Vec3>>*> landmarkPointers;
  for (const auto& l : landmarks3d) landmarkPointers.push_back(&l);

  double meanBefore = 0.0, meanAfter = 0.0;
  int accepted = 0;
  for (int iteration = 0; iteration < 3; ++iteration) {
    const RefinementMean mean = refinementMean(pointers, options.procrustesIterations);
    for (int i = 0; i < count; ++i) {
      if (iteration == 0) meanBefore += mean.distances[i] / count;
      const std::vector<Vec3> wanted = groupwiseTargets(pointers, landmarkPointers, i);
      const RefinementStep step = refineSpecimenStep(surface, spheres[i], remeshes[i], wanted, sampling, basis, options);
      if (!step.accepted) continue;
      ++accepted;
      EXPECT_LT(step.distanceAfter, step.distanceBefore);
      EXPECT_EQ(step.folds.foldedTriangles, 0);
      EXPECT_EQ(measureSphereFolds(surface.triangles, spheres[i], step.sphere).foldedTriangles, 0);
      // The landmarks do not move: the field is exactly zero there, and a point on a landmark
      // flows to itself bit for bit.
      std::vector<Vec3> fixed = landmarks;
      flowSlidingField(step.field, -1.0, step.flowSteps, fixed);
      for (size_t j = 0; j < landmarks.size(); ++j) {
        EXPECT_EQ(step.field.at(landmarks[j]), Vec3::Zero());
        EXPECT_EQ(fixed[j], landmarks[j]);
      }
      spheres[i] = step.sphere;
      remeshes[i] = step.resampled.remesh.vertices;
    }
  }
  EXPECT_GE(accepted, count);
  const RefinementMean final = refinementMean(pointers, options.procrustesIterations);
  for (int i = 0; i < count; ++i) meanAfter += final.distances[i] / count;
  double truthAfter = 0.0;
  for (const auto& r : remeshes) truthAfter += rmsDistance(r, truthRemesh.vertices) / count;
  EXPECT_LT(meanAfter, 0.7 * meanBefore);
  EXPECT_LT(truthAfter, 0.8 * truthBefore) << "before " << truthBefore << ", after " << truthAfter;
  // The composed map stays bijective.
  EXPECT_EQ(measureSphereFolds(surface.triangles, start0, spheres[0]).foldedTriangles, 0);
}

TEST(GroupwiseRefinement, MeanOfCongruentRemeshesIsThemAndTheirDistanceIsZero) {
  const TriangleMesh surface = bumpySurface(3);
  std::vector<Vec3> moved = surface.vertices;
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (Vec3& v : moved) v = 2.0 * (rotation * v) + Vec3(5, -1, 2);
  const RefinementMean mean = refinementMean({&surface.vertices, &moved}, 5);
  EXPECT_LT(mean.distances[0], 1e-9);
  EXPECT_LT(mean.distances[1], 1e-9);
  EXPECT_NEAR(distanceToMean(moved, mean.mean), 0.0, 1e-9);
}

}  // namespace
}  // namespace ms
