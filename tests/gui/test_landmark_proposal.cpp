// Proposal by alignment on the bundled sample: the landmarks of one specimen, carried to another
// (different shape, pose and size), land near that specimen's own landmarks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "app/gui/annotation/landmark_proposal.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/correspondence/spherical_procrustes.h"
#include "core/mesh/triangle_bvh.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_io.h"
#include "core/project/project.h"
#include "core/sample/sample_project.h"

namespace {

namespace fs = std::filesystem;

TEST(LandmarkProposal, SampleLandmarksCarryOverWithinAFewPercentOfTheSize) {
  const fs::path folder = fs::temp_directory_path() / ("morphosphere_proposal_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  ms::SampleOptions options;
  options.specimensPerGroup = 2;
  options.meshLevel = 4;
  const ms::SampleResult sample = ms::writeSampleProject(folder, options);
  const ms::Project project = ms::loadProject(sample.projectFile);
  const auto surface = [&](int i) { return ms::readMesh(project.specimens[static_cast<size_t>(i)].mesh); };
  const auto truth = [&](int i) { return ms::alignToTemplate(ms::readLandmarks(project.specimens[static_cast<size_t>(i)].landmarks), project.landmarks, "truth"); };
  const ms::TriangleMesh source = surface(0), target = surface(3);  // A01 -> B02: other group, pose and size
  ms::gui::SpecimenPoints sourcePoints;
  for (const auto& p : truth(0)) sourcePoints.push_back({ms::gui::PointState::Placed, {}, *p});
  sourcePoints[4] = {};  // a missing one stays missing
  const ms::gui::ProposalResult result = ms::gui::proposeByAlignment(source, sourcePoints, target);
  const auto expected = truth(3);
  double diagonal = 0;
  {
    ms::Vec3 lo = target.vertices[0], hi = target.vertices[0];
    for (const ms::Vec3& v : target.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    diagonal = (hi - lo).norm();
  }
  ASSERT_EQ(result.points.size(), expected.size());
  EXPECT_EQ(result.points[4].state, ms::gui::PointState::Missing);
  double worst = 0.0;
  for (size_t k = 0; k < expected.size(); ++k) {
    if (k == 4) continue;
    if (result.points[k].present()) worst = std::max(worst, (result.points[k].position - *expected[k]).norm());
    ASSERT_EQ(result.points[k].state, ms::gui::PointState::Proposed);
    EXPECT_TRUE(ms::isValidSurfacePoint(target, result.points[k].surface, 1e-9));
    // The sample's specimens differ by up to ~12 % in shape: within 6 % of the size is a useful start.
    EXPECT_LT((result.points[k].position - *expected[k]).norm(), 0.06 * diagonal) << project.landmarks.names[k];
  }
  EXPECT_LT(result.rmsDistance, 0.03 * diagonal);
  RecordProperty("worst_landmark_error_relative", std::to_string(worst / diagonal));
  RecordProperty("surface_rms_relative", std::to_string(result.rmsDistance / diagonal));
  fs::remove_all(folder);
}

}  // namespace

namespace {

// Leave one out on the bundled sample: the consensus of the other specimens' landmark images
// (spherical Procrustes of f_i(l_ij), as the run computes it), pulled back through the held-out
// specimen's own conformal map after the rotation fit of its rigid-alignment guesses. Both the
// guesses and the refined proposals are measured against the specimen's true landmarks.
TEST(LandmarkProposal, ThroughTheSphereAfterARunLandsNearTheTrueLandmarks) {
  const fs::path folder = fs::temp_directory_path() / ("morphosphere_sphere_proposal_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  ms::SampleOptions options;
  options.specimensPerGroup = 3;
  options.meshLevel = 4;
  const ms::SampleResult sample = ms::writeSampleProject(folder, options);
  const ms::Project project = ms::loadProject(sample.projectFile);
  const size_t n = project.specimens.size(), m = static_cast<size_t>(project.landmarks.size());
  std::vector<ms::TriangleMesh> surfaces;
  std::vector<std::vector<ms::Vec3>> spheres;
  std::vector<ms::gui::SpecimenPoints> truth;
  ms::SphericalLandmarkSets images;
  for (const ms::SpecimenEntry& entry : project.specimens) {
    surfaces.push_back(ms::readMesh(entry.mesh));
    spheres.push_back(ms::computeSphericalConformalMap(surfaces.back()).sphere.vertices);
    const ms::TriangleBvh tree(surfaces.back());
    ms::gui::SpecimenPoints points;
    std::vector<std::optional<ms::Vec3>> image;
    for (const auto& p : ms::alignToTemplate(ms::readLandmarks(entry.landmarks), project.landmarks, "truth")) {
      const ms::TriangleHit hit = tree.closest(*p);
      points.push_back(ms::gui::pointOnSurface(surfaces.back(), {hit.triangle, hit.barycentric}));
      const ms::Triangle& t = surfaces.back().triangles[static_cast<size_t>(hit.triangle)];
      image.push_back(ms::Vec3((hit.barycentric[0] * spheres.back()[t[0]] + hit.barycentric[1] * spheres.back()[t[1]] +
                                hit.barycentric[2] * spheres.back()[t[2]]).normalized()));
    }
    truth.push_back(points);
    images.push_back(image);
  }
  std::vector<double> rigidErrors, sphereErrors;
  for (size_t k = 0; k < n; ++k) {
    ms::SphericalLandmarkSets others;
    for (size_t i = 0; i < n; ++i)
      if (i != k) others.push_back(images[i]);
    const std::vector<ms::Vec3> consensus = ms::alignSphericalLandmarks(others).consensus;
    const size_t source = k == 0 ? 1 : 0;
    const ms::gui::ProposalResult guesses = ms::gui::proposeByAlignment(surfaces[source], truth[source], surfaces[k]);
    const ms::gui::SphereProposalResult refined = ms::gui::proposeThroughSphere(
        surfaces[k], spheres[k], std::vector<std::optional<ms::Vec3>>(consensus.begin(), consensus.end()), guesses.points);
    const double diagonal = ms::boundingBox(surfaces[k]).diagonal();
    for (size_t j = 0; j < m; ++j) {
      ASSERT_EQ(refined.points[j].state, ms::gui::PointState::Proposed);
      EXPECT_TRUE(ms::isValidSurfacePoint(surfaces[k], refined.points[j].surface, 1e-9));
      rigidErrors.push_back((guesses.points[j].position - truth[k][j].position).norm() / diagonal);
      sphereErrors.push_back((refined.points[j].position - truth[k][j].position).norm() / diagonal);
    }
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const auto worst = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
  std::printf("[ proposal ] relative to the bounding-box diagonal, %zu specimens x %zu landmarks: rigid median %.4f max %.4f; "
              "through the sphere median %.4f max %.4f\n",
              n, m, median(rigidErrors), worst(rigidErrors), median(sphereErrors), worst(sphereErrors));
  RecordProperty("rigid_median_relative", std::to_string(median(rigidErrors)));
  RecordProperty("sphere_median_relative", std::to_string(median(sphereErrors)));
  RecordProperty("sphere_max_relative", std::to_string(worst(sphereErrors)));
  // Measured: rigid median 0.0155, max 0.0317; through the sphere median 0.0126, max 0.0307.
  EXPECT_LT(median(sphereErrors), 0.02);
  EXPECT_LT(worst(sphereErrors), 0.05);
  EXPECT_LT(median(sphereErrors), median(rigidErrors));  // the refinement helps
  fs::remove_all(folder);
}

}  // namespace
