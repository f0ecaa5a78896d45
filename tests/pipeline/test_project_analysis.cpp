// The analysis object: after an edit, update() re-runs only what depends on it, and its results
// equal those of an analysis computed from scratch on the edited project, bit for bit (every step
// is deterministic in its inputs and the sample is processed in project order either way).
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>

#include "core/common/errors.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/pipeline/project_analysis.h"
#include "core/pipeline/shape_analysis_stage.h"
#include "tests/common/process_scratch.h"
#include "tests/pipeline/pipeline_test_support.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

const test::ProcessScratch scratch("ms_project_analysis_");

// 2 + 2 specimens of 2,562 vertices, remeshed at level 3: the whole analysis in about a second.
Project sample(const std::string& name) { return test::smallSample(scratch.fresh(name), 3); }

ProjectAnalysisOptions serialOptions() {
  ProjectAnalysisOptions options;
  options.workers = 2;
  return options;
}

// Landmark `j` of specimen `i` moved inside its triangle (a new point of the same surface).
SurfacePoint movedPoint(const ProjectAnalysis& analysis, int i, int j) {
  SurfacePoint p = *analysis.results().specimens[i].input.landmarkPoints[j];
  p.barycentric = 0.6 * p.barycentric + 0.4 * Eigen::Vector3d(0.2, 0.3, 0.5);
  return p;
}

void expectSameResults(const ProjectResults& a, const ProjectResults& b) {
  ASSERT_EQ(a.specimens.size(), b.specimens.size());
  ASSERT_TRUE(a.alignment && b.alignment);
  EXPECT_EQ(a.alignment->procrustes.consensus, b.alignment->procrustes.consensus);
  EXPECT_EQ(a.alignment->procrustes.rotations, b.alignment->procrustes.rotations);
  EXPECT_EQ(a.alignment->kernelWidth, b.alignment->kernelWidth);
  for (size_t i = 0; i < a.specimens.size(); ++i) {
    const SpecimenResults& x = a.specimens[i];
    const SpecimenResults& y = b.specimens[i];
    SCOPED_TRACE(x.entry.id);
    ASSERT_EQ(x.entry.id, y.entry.id);
    ASSERT_TRUE(x.corresponded() && y.corresponded());
    EXPECT_EQ(x.map->sphere, y.map->sphere);
    EXPECT_EQ(x.sphereLandmarks, y.sphereLandmarks);
    EXPECT_EQ(x.flow->mapped, y.flow->mapped);
    EXPECT_EQ(x.flow->lddmm.energy, y.flow->lddmm.energy);
    EXPECT_EQ(x.remesh->remesh.vertices, y.remesh->remesh.vertices);
  }
  ASSERT_TRUE(a.analysis && b.analysis);
  EXPECT_EQ(a.analysis->pca.eigenvalues, b.analysis->pca.eigenvalues);
  EXPECT_EQ(a.analysis->pca.scores, b.analysis->pca.scores);
  EXPECT_EQ(a.analysis->grandMean.positions, b.analysis->grandMean.positions);
  ASSERT_EQ(a.analysis->groupMeans.size(), b.analysis->groupMeans.size());
  for (size_t g = 0; g < a.analysis->groupMeans.size(); ++g)
    EXPECT_EQ(a.analysis->groupMeans[g].positions, b.analysis->groupMeans[g].positions);
  ASSERT_TRUE(a.analysis->comparison && b.analysis->comparison);
  EXPECT_EQ(a.analysis->comparison->fields.normalDisplacement, b.analysis->comparison->fields.normalDisplacement);
  EXPECT_EQ(a.analysis->comparison->tpsWarped, b.analysis->comparison->tpsWarped);
}

TEST(ProjectAnalysis, AMovedLandmarkReRunsTheSampleStepsButNoConformalMap) {
  const Project project = sample("move");
  ProjectAnalysis analysis(project, serialOptions());
  analysis.update();
  EXPECT_EQ(analysis.lastUpdateCounts().conformalMaps, 4);
  EXPECT_TRUE(analysis.upToDate());
  const SurfacePoint moved = movedPoint(analysis, 1, 2);
  analysis.moveLandmark(project.specimens[1].id, 2, moved);
  EXPECT_FALSE(analysis.upToDate());
  analysis.update();
  const StepCounts counts = analysis.lastUpdateCounts();
  EXPECT_EQ(counts.loads, 0);
  EXPECT_EQ(counts.conformalMaps, 0);
  EXPECT_EQ(counts.landmarkImages, 1);  // only the moved specimen's
  EXPECT_EQ(counts.alignments, 1);
  EXPECT_EQ(counts.flows, 4);  // the consensus moved, so every flow's target did
  EXPECT_EQ(counts.remeshes, 4);
  EXPECT_EQ(counts.shapeAnalyses, 1);
  EXPECT_EQ(analysis.totalCounts().conformalMaps, 4);

  // From scratch: the same edit given before anything was computed.
  ProjectAnalysis scratchAnalysis(project, serialOptions());
  std::vector<std::optional<SurfacePoint>> points = analysis.results().specimens[1].input.landmarkPoints;
  scratchAnalysis.setLandmarks(project.specimens[1].id, points);
  scratchAnalysis.update();
  EXPECT_EQ(scratchAnalysis.lastUpdateCounts().conformalMaps, 4);
  expectSameResults(analysis.results(), scratchAnalysis.results());

  // Nothing changed: nothing runs.
  analysis.update();
  EXPECT_EQ(analysis.lastUpdateCounts().flows, 0);
  EXPECT_EQ(analysis.lastUpdateCounts().shapeAnalyses, 0);
}

TEST(ProjectAnalysis, AnAddedSpecimenMapsOnlyItselfAndARemovedOneIsDropped) {
  const Project full = sample("add");
  Project three = full;
  three.specimens.pop_back();
  ProjectAnalysis analysis(three, serialOptions());
  analysis.update();
  analysis.addSpecimen(full.specimens.back());
  analysis.update();
  EXPECT_EQ(analysis.lastUpdateCounts().loads, 1);
  EXPECT_EQ(analysis.lastUpdateCounts().conformalMaps, 1);
  ProjectAnalysis fromScratch(full, serialOptions());
  fromScratch.update();
  expectSameResults(analysis.results(), fromScratch.results());

  analysis.removeSpecimen(full.specimens.back().id);
  analysis.update();
  EXPECT_EQ(analysis.lastUpdateCounts().conformalMaps, 0);
  EXPECT_EQ(analysis.lastUpdateCounts().loads, 0);
  ProjectAnalysis threeFromScratch(three, serialOptions());
  threeFromScratch.update();
  expectSameResults(analysis.results(), threeFromScratch.results());
  EXPECT_THROW(analysis.removeSpecimen("no such specimen"), InvalidInputError);
  EXPECT_THROW(analysis.addSpecimen(full.specimens.front()), InvalidInputError);
}

TEST(ProjectAnalysis, ACancelledUpdateKeepsWhatFinishedAndTheNextOneCompletesIt) {
  const Project project = sample("cancel");
  std::atomic<bool> cancel{false};
  const Progress progress(
      [&](double, const std::string& stage) {
        if (stage.rfind("correspondence", 0) == 0) cancel = true;
      },
      &cancel);
  ProjectAnalysis analysis(project, serialOptions());
  EXPECT_THROW(analysis.update(progress), CancelledError);
  EXPECT_FALSE(analysis.upToDate());
  cancel = false;
  analysis.update();
  EXPECT_EQ(analysis.lastUpdateCounts().conformalMaps, 0);  // kept from the cancelled update
  EXPECT_EQ(analysis.totalCounts().conformalMaps, 4);
  ProjectAnalysis fromScratch(project, serialOptions());
  fromScratch.update();
  expectSameResults(analysis.results(), fromScratch.results());
}

TEST(ProjectAnalysis, ItsOutputFolderIsTheOneOfRun) {
  const Project project = sample("folder");
  const fs::path root = scratch.fresh("folder_out");
  CorrespondencePipelineOptions runOptions;
  runOptions.analysis = shapeAnalysisStage(project.settings);
  runCorrespondencePipeline(project, root / "run", runOptions);
  ProjectAnalysis analysis(project, serialOptions());
  analysis.update();
  writeRunOutputFolder(analysis.results(), project.settings, root / "object");
  // Every file but the report (timings) is the same, byte for byte.
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root / "run")) {
    if (!entry.is_regular_file() || entry.path().filename() == "report.json") continue;
    const fs::path other = root / "object" / fs::relative(entry.path(), root / "run");
    std::ifstream a(entry.path(), std::ios::binary), b(other, std::ios::binary);
    ASSERT_TRUE(b) << other;
    const std::string x((std::istreambuf_iterator<char>(a)), {}), y((std::istreambuf_iterator<char>(b)), {});
    EXPECT_TRUE(x == y) << entry.path();
    ++compared;
  }
  EXPECT_GT(compared, 10);
}

TEST(ProjectAnalysis, RefusesEditsItCannotApply) {
  const Project project = sample("refuse");
  ProjectAnalysis analysis(project, serialOptions());
  EXPECT_THROW(analysis.moveLandmark(project.specimens[0].id, 0, SurfacePoint{}), InvalidInputError);  // not loaded
  analysis.update();
  EXPECT_THROW(analysis.moveLandmark("nobody", 0, SurfacePoint{}), InvalidInputError);
  EXPECT_THROW(analysis.moveLandmark(project.specimens[0].id, 99, SurfacePoint{}), InvalidInputError);
  SurfacePoint off;
  off.triangle = 1 << 30;
  EXPECT_THROW(analysis.moveLandmark(project.specimens[0].id, 0, off), InvalidInputError);
  EXPECT_TRUE(analysis.upToDate());  // a refused edit changes nothing
}

}  // namespace
}  // namespace ms

#include <mutex>
#include <thread>

#include "core/pipeline/parallel_specimens.h"

namespace ms {
namespace {

TEST(ParallelSpecimens, KeepsTheEstimatedMemoryOfTheJobsInFlightWithinTheBudget) {
  // Four workers, jobs of 3 units under a budget of 8: never more than two at once; a job heavier
  // than the whole budget still runs (alone).
  const std::vector<std::size_t> bytes = {3, 3, 3, 3, 3, 20, 3};
  std::mutex mutex;
  int running = 0, mostRunning = 0, ran = 0;
  std::size_t inFlight = 0, mostInFlight = 0;
  pipeline::forEachSpecimen(
      static_cast<int>(bytes.size()), 4, {}, "test",
      [&](int i, const Progress&) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          ++running;
          inFlight += bytes[i];
          mostRunning = std::max(mostRunning, running);
          if (bytes[i] <= 8) mostInFlight = std::max(mostInFlight, inFlight);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        std::lock_guard<std::mutex> lock(mutex);
        --running;
        inFlight -= bytes[i];
        ++ran;
      },
      bytes, 8);
  EXPECT_EQ(ran, 7);
  EXPECT_EQ(mostRunning, 2);
  EXPECT_LE(mostInFlight, 8u);
}

}  // namespace
}  // namespace ms
