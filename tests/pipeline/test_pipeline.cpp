// The run pipeline end to end: the bundled sample, invalid specimens, cancellation, determinism
// across worker counts, and invariance of the remesh under similarity transforms of a specimen.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <fstream>
#include <unistd.h>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_io.h"
#include "core/mesh/icosphere.h"
#include "core/mesh/triangle_bvh.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/project/project.h"
#include "core/sample/sample_project.h"
#include "tests/pipeline/pipeline_test_support.h"
#include "tests/pipeline/pose_copies.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ms_pipeline_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

// A small sample: 2 + 2 specimens of 2,562 vertices, resampled at level 4.
Project smallSample(const fs::path& dir) { return test::smallSample(dir, 4); }

using test::hasHiddenLeftovers;

TEST(Pipeline, EndToEndOnTheBundledSampleLandsEveryLandmarkWithoutFolds) {
  const fs::path root = freshFolder("sample");
  const Project project = smallSample(root / "project");
  const fs::path out = root / "out";
  const CorrespondenceRun run = runCorrespondencePipeline(project, out);
  ASSERT_EQ(run.specimens.size(), project.specimens.size());
  const nlohmann::json& totals = run.report["totals"];
  EXPECT_LE(totals["max_landmark_residual_rad"].get<double>(), 1e-9);
  EXPECT_EQ(totals["folded_triangles"].get<int>(), 0);
  EXPECT_GT(totals["min_area_ratio"].get<double>(), 0.0);
  EXPECT_FALSE(hasHiddenLeftovers(root));
  EXPECT_TRUE(fs::exists(out / "consensus.csv"));
  EXPECT_TRUE(fs::exists(out / "report.json"));
  const TriangleMesh icosphere = makeIcosphere(4);
  for (size_t i = 0; i < project.specimens.size(); ++i) {
    const SpecimenEntry& s = project.specimens[i];
    const TriangleMesh surface = readMesh(s.mesh);
    const TriangleMesh sphere = readPly(out / "spheres" / (s.id + ".ply"));
    const TriangleMesh remesh = readPly(out / "remesh" / (s.id + ".ply"));
    EXPECT_EQ(sphere.triangles, surface.triangles);
    for (const Vec3& v : sphere.vertices) ASSERT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_EQ(remesh.triangles, icosphere.triangles);
    // Every remesh vertex lies on the specimen's surface.
    const TriangleBvh bvh(surface);
    const double diagonal = boundingBox(surface).diagonal();
    for (const Vec3& p : remesh.vertices) ASSERT_LE(bvh.closest(p).distance(), 1e-12 * diagonal);
    EXPECT_EQ(run.specimens[i].remesh.vertices, remesh.vertices);
  }
  // The consensus file holds the template's landmarks on the sphere, canonically oriented.
  std::ifstream csv(out / "consensus.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "name,x,y,z");
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, project.landmarks.size());
  EXPECT_LE((run.consensus[0] - Vec3::UnitZ()).norm(), 1e-12);
}

TEST(Pipeline, AnInvalidSpecimenStopsTheRunBeforeAnyWorkUnlessSkipped) {
  const fs::path root = freshFolder("invalid");
  Project project = smallSample(root / "project");
  TriangleMesh broken = readMesh(project.specimens[1].mesh);
  broken.triangles.pop_back();  // a hole: not closed
  writePly(project.specimens[1].mesh, broken);
  const fs::path out = root / "out";
  try {
    runCorrespondencePipeline(project, out);
    FAIL() << "an open mesh was accepted";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find(project.specimens[1].id), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(hasHiddenLeftovers(root));
  CorrespondencePipelineOptions options;
  options.skipInvalid = true;
  const CorrespondenceRun run = runCorrespondencePipeline(project, out, options);
  ASSERT_EQ(run.skipped.size(), 1u);
  EXPECT_EQ(run.skipped[0].id, project.specimens[1].id);
  EXPECT_EQ(run.specimens.size(), project.specimens.size() - 1);
  EXPECT_FALSE(fs::exists(out / "remesh" / (project.specimens[1].id + ".ply")));
}

TEST(Pipeline, ACancelledRunLeavesNoOutput) {
  const fs::path root = freshFolder("cancel");
  const Project project = smallSample(root / "project");
  std::atomic<bool> cancel{false};
  const Progress progress(
      [&](double fraction, const std::string&) {
        if (fraction > 0.3) cancel.store(true);
      },
      &cancel);
  EXPECT_THROW(runCorrespondencePipeline(project, root / "out", {}, progress), CancelledError);
  EXPECT_FALSE(fs::exists(root / "out"));
  EXPECT_FALSE(hasHiddenLeftovers(root));
}

TEST(Pipeline, ResultsDoNotDependOnTheNumberOfWorkers) {
  const fs::path root = freshFolder("workers");
  const Project project = smallSample(root / "project");
  CorrespondencePipelineOptions one, two;
  one.workers = 1;
  two.workers = 2;
  const CorrespondenceRun a = runCorrespondencePipeline(project, root / "one", one);
  const CorrespondenceRun b = runCorrespondencePipeline(project, root / "two", two);
  ASSERT_EQ(a.specimens.size(), b.specimens.size());
  for (size_t i = 0; i < a.specimens.size(); ++i) EXPECT_EQ(a.specimens[i].remesh.vertices, b.specimens[i].remesh.vertices);
  EXPECT_EQ(a.consensus, b.consensus);
}

TEST(Pipeline, OneMeshUnderSimilarityTransformsGivesTheSameRemesh) {
  const fs::path root = freshFolder("similarity");
  Project project = smallSample(root / "project");
  const SpecimenEntry base = project.specimens[0];
  const double worst = poseCopiesWorstRelativeDifference(project, readMesh(base.mesh), readLandmarks(base.landmarks), root);
  EXPECT_LE(worst, 1e-6);
}

}  // namespace
}  // namespace ms
