// Group-wise refinement (groupwise_refinement.h): copies of one bumpy surface whose spherical maps
// are distorted between the landmarks by known smooth diffeomorphisms. The refinement must bring
// the remeshes closer to the truth (every copy's remesh equal to the undistorted one) and to their
// mean, never move a landmark (bit for bit) and never fold a triangle, on every step. The copies are
// congruent, so the bending energy from their mean is lowest where their remeshes agree. The
// energy itself is checked against the thin-plate spline of the shape analysis.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

#include "core/analysis/thin_plate_spline.h"
#include "core/correspondence/groupwise_refinement.h"
#include "core/correspondence/sphere_geometry.h"
#include "core/mesh/icosphere.h"
#include "core/mesh/sphere_folds.h"
#include "core/mesh/surface_point.h"

namespace ms {
namespace {

// RMS distance between corresponding points.
double rmsDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double sum = 0.0;
  for (size_t q = 0; q < a.size(); ++q) sum += (a[q] - b[q]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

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
  options.slidingLevel = 3;  // 642 semilandmarks of the level-4 sampling: a small dense energy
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

  const std::vector<size_t> common = commonLandmarks(landmarkPointers);
  ASSERT_EQ(common.size(), landmarks.size());
  double meanBefore = 0.0, meanAfter = 0.0;
  int accepted = 0;
  for (int iteration = 0; iteration < 3; ++iteration) {
    const RefinementMean mean = refinementMean(pointers, options.procrustesIterations);
    const BendingEnergy energy = bendingEnergyAgainstMean(mean, landmarkPointers, common,
                                                          icosphereVertexCount(options.slidingLevel), options.smoothing);
    for (int i = 0; i < count; ++i) {
      if (iteration == 0) meanBefore += mean.distances[i] / count;
      std::vector<Vec3> own;
      for (size_t j : common) own.push_back(*landmarks3d[i][j]);
      const RefinementStep step =
          refineSpecimenStep(surface, spheres[i], remeshes[i], own, energy, sampling, basis, options);
      if (!step.accepted) continue;
      ++accepted;
      EXPECT_LT(step.energyAfter, step.energyBefore);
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

// Without smoothing, the energy is the bending energy of the interpolating thin-plate spline from
// the reference onto the configuration (thin_plate_spline.h, an independent fit), zero for an
// affine image of the reference; smoothing lowers it and keeps it non-negative.
TEST(GroupwiseRefinement, BendingEnergyIsTheThinPlateSplinesAndVanishesOnAffineImages) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Vec3> fixedReference, slidingReference;
  for (int i = 0; i < 6; ++i) fixedReference.emplace_back(uniform(random), uniform(random), uniform(random));
  for (int i = 0; i < 40; ++i) slidingReference.emplace_back(uniform(random), uniform(random), uniform(random));
  const BendingEnergy exact = bendingEnergyAgainst(fixedReference, slidingReference, 0.0, 2);
  const BendingEnergy smooth = bendingEnergyAgainst(fixedReference, slidingReference, 0.5, 2);
  EXPECT_EQ(exact.form, bendingEnergyAgainst(fixedReference, slidingReference, 0.0, 1).form);  // threads

  Eigen::Matrix3d linear;
  linear << 1.1, 0.2, -0.1, 0.05, 0.9, 0.3, -0.2, 0.1, 1.2;
  const Vec3 shift(0.3, -2.0, 1.0);
  std::vector<Vec3> fixedImage, slidingImage;
  for (const Vec3& p : fixedReference) fixedImage.push_back(linear * p + shift);
  for (const Vec3& p : slidingReference) slidingImage.push_back(linear * p + shift);
  EXPECT_NEAR(exact(fixedImage, slidingImage), 0.0, 1e-9);
  EXPECT_NEAR(smooth(fixedImage, slidingImage), 0.0, 1e-9);

  // A non-affine configuration: the spline's own bending energy, to rounding.
  for (Vec3& p : slidingImage) p += 0.1 * Vec3(std::sin(3.0 * p.y()), std::cos(2.0 * p.z()), p.x() * p.x());
  std::vector<Vec3> all = fixedReference, image = fixedImage;
  all.insert(all.end(), slidingReference.begin(), slidingReference.end());
  image.insert(image.end(), slidingImage.begin(), slidingImage.end());
  const double spline = fitThinPlateSpline(all, image).bendingEnergy;
  ASSERT_GT(spline, 1e-3);
  EXPECT_NEAR(exact(fixedImage, slidingImage), spline, 1e-9 * spline);
  EXPECT_GT(smooth(fixedImage, slidingImage), 0.0);
  EXPECT_LT(smooth(fixedImage, slidingImage), exact(fixedImage, slidingImage));
}

// The form of a level-4 sampling takes seconds to build: a cancelled run stops inside it.
TEST(GroupwiseRefinement, BuildingTheEnergyStopsWhenCancelled) {
  const std::vector<Vec3> points = makeIcosphere(2).vertices;
  const std::vector<Vec3> fixed(points.begin(), points.begin() + 6), sliding(points.begin() + 6, points.end());
  std::atomic<bool> cancel{true};
  EXPECT_THROW(bendingEnergyAgainst(fixed, sliding, 0.1, 2, Progress(nullptr, &cancel)), CancelledError);
  cancel = false;
  EXPECT_EQ(bendingEnergyAgainst(fixed, sliding, 0.1, 2, Progress(nullptr, &cancel)).form.rows(), 162);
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
