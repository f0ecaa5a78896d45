// Proposal by alignment on the bundled sample: the landmarks of one specimen, carried to another
// (different shape, pose and size), land near that specimen's own landmarks.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <unistd.h>

#include "app/gui/annotation/landmark_proposal.h"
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
