// Failure isolation and staged output of the run pipeline (issue 7):
//  * a specimen whose mapping fails is listed (id, stage, message) in the result, in report.json and
//    with "status": "partial", while every other specimen is mapped and analysed;
//  * fewer than two survivors: a typed error naming every failure, and no output folder;
//  * a failed or cancelled run leaves no folder that looks finished, and an existing output folder
//    of an earlier run survives a failed or cancelled run with overwrite allowed, byte for byte.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <map>
#include <sstream>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_io.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/pipeline/shape_analysis_stage.h"
#include "core/project/project.h"
#include "core/sample/sample_project.h"
#include "tests/common/process_scratch.h"
#include "tests/pipeline/pipeline_test_support.h"
#include "tests/pipeline/failing_specimen.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

const test::ProcessScratch kScratch("ms_isolation_");

fs::path freshFolder(const std::string& name) { return kScratch.fresh(name); }

Project smallSample(const fs::path& dir) { return test::smallSample(dir, 3); }

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file under `folder` with its bytes: equal snapshots mean an untouched folder.
std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), folder).string()] = readFile(entry.path());
  return files;
}

using test::hasHiddenLeftovers;

TEST(FailureIsolation, AFailingSpecimenIsListedAndTheOthersAreMappedAndAnalysed) {
  const fs::path root = freshFolder("partial");
  Project project = smallSample(root / "project");
  const size_t good = project.specimens.size();
  project.specimens.insert(project.specimens.begin() + 1, addFailingSpecimen(project, root / "bad"));
  const std::string badId = project.specimens[1].id;
  CorrespondencePipelineOptions options;
  options.analysis = shapeAnalysisStage(project.settings);
  const fs::path out = root / "out";
  const CorrespondenceRun run = runCorrespondencePipeline(project, out, options);

  ASSERT_EQ(run.failed.size(), 1u);
  EXPECT_EQ(run.failed[0].id, badId);
  EXPECT_EQ(run.failed[0].stage, kFailingSpecimenStage);
  EXPECT_NE(run.failed[0].message.find("'" + badId + "'"), std::string::npos) << run.failed[0].message;
  EXPECT_FALSE(run.complete());
  ASSERT_EQ(run.specimens.size(), good);
  for (const SpecimenCorrespondence& s : run.specimens) EXPECT_NE(s.id, badId);

  // report.json on disk: the failure with id, stage and message; the survivors exact and analysed.
  const nlohmann::json report = nlohmann::json::parse(readFile(out / "report.json"));
  EXPECT_EQ(report["status"], "partial");
  ASSERT_EQ(report["failed"].size(), 1u);
  EXPECT_EQ(report["failed"][0]["id"], badId);
  EXPECT_EQ(report["failed"][0]["stage"], kFailingSpecimenStage);
  EXPECT_EQ(report["failed"][0]["message"], run.failed[0].message);
  EXPECT_EQ(report["totals"]["failed"], 1);
  EXPECT_EQ(report["totals"]["specimens"], good);
  ASSERT_EQ(report["specimens"].size(), good);
  for (const nlohmann::json& s : report["specimens"]) {
    EXPECT_LE(s["lddmm"]["landmark_residual_rad"].get<double>(), 1e-9) << s["id"];
    EXPECT_EQ(s["folds"]["folded_triangles"], 0) << s["id"];
  }
  EXPECT_EQ(report["analysis"]["specimen_count"], good);
  // Nothing of the failed specimen is in the output; every survivor has its files.
  EXPECT_FALSE(fs::exists(out / "spheres" / (badId + ".ply")));
  EXPECT_FALSE(fs::exists(out / "remesh" / (badId + ".ply")));
  for (const SpecimenCorrespondence& s : run.specimens) {
    EXPECT_TRUE(fs::exists(out / "spheres" / (s.id + ".ply"))) << s.id;
    EXPECT_TRUE(fs::exists(out / "remesh" / (s.id + ".ply"))) << s.id;
  }
  EXPECT_EQ(readFile(out / "semilandmarks.csv").find(badId + ","), std::string::npos);
  EXPECT_FALSE(hasHiddenLeftovers(root));
}

// An LDDMM step budget below the minimum step count (16): every specimen fails at its landmark
// matching, each for its own reason message, deterministically.
CorrespondencePipelineOptions withNoStepBudget() {
  CorrespondencePipelineOptions options;
  options.lddmm.maxSteps = 8;
  return options;
}

TEST(FailureIsolation, FewerThanTwoSurvivorsIsATypedErrorNamingEveryFailureAndWritesNothing) {
  const fs::path root = freshFolder("too_few");
  Project project = smallSample(root / "project");
  // The width by the fixed rule: the hold-out shootings of the selection would fail first, with the
  // selection's own error (the failures of the specimens' own matching are what is tested here).
  project.settings.kernelSelection = ProjectSettings::KernelSelection::NearestNeighbourRule;
  const fs::path out = root / "out";
  try {
    runCorrespondencePipeline(project, out, withNoStepBudget());
    FAIL() << "a run without survivors was accepted";
  } catch (const NumericalError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("0 of 4 specimens could be mapped; a consensus needs at least two"), std::string::npos)
        << message;
    for (const SpecimenEntry& s : project.specimens)
      EXPECT_NE(message.find("\n  " + s.id + " (lddmm): LDDMM on the sphere: specimen '" + s.id +
                             "' needs more than 8 time steps"),
                std::string::npos)
          << s.id << " is not named: " << message;
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(hasHiddenLeftovers(root));
}

// A run that goes through every stage and writes its files, then fails in its last step (the
// analysis stage) or is cancelled there.
CorrespondencePipelineOptions failingAtTheEnd() {
  CorrespondencePipelineOptions options;
  options.overwrite = true;
  options.analysis = [](const CorrespondenceRun&, const fs::path& staging, nlohmann::json&, const Progress&) {
    std::ofstream(staging / "half_written.csv") << "id,x\n";
    throw InvalidInputError("the analysis refused the sample (test)");
  };
  return options;
}

TEST(StagedOutput, AFailedOrCancelledRunLeavesNoFolderThatLooksFinished) {
  const fs::path root = freshFolder("no_output");
  const Project project = smallSample(root / "project");
  EXPECT_THROW(runCorrespondencePipeline(project, root / "failed", failingAtTheEnd()), InvalidInputError);
  EXPECT_FALSE(fs::exists(root / "failed"));
  // Cancelled in the analysis stage, after every remesh was written into the staging folder.
  std::atomic<bool> cancel{false};
  bool stagedFilesSeen = false;
  CorrespondencePipelineOptions options;
  options.analysis = [&](const CorrespondenceRun& run, const fs::path& staging, nlohmann::json&,
                         const Progress& progress) {
    stagedFilesSeen = fs::exists(staging / "remesh" / (run.specimens[0].id + ".ply"));
    cancel.store(true);
    progress.step(0.5, "analysis");
  };
  EXPECT_THROW(runCorrespondencePipeline(project, root / "cancelled", options, Progress(nullptr, &cancel)),
               CancelledError);
  EXPECT_TRUE(stagedFilesSeen);
  EXPECT_FALSE(fs::exists(root / "cancelled"));
  EXPECT_FALSE(hasHiddenLeftovers(root));
}

TEST(StagedOutput, AnEarlierOutputSurvivesAFailedOrCancelledRunThatMayOverwriteIt) {
  const fs::path root = freshFolder("keep_earlier");
  const Project project = smallSample(root / "project");
  const fs::path out = root / "out";
  runCorrespondencePipeline(project, out);
  const auto before = snapshot(out);
  ASSERT_TRUE(before.count("report.json"));

  EXPECT_THROW(runCorrespondencePipeline(project, out, failingAtTheEnd()), InvalidInputError);
  EXPECT_TRUE(snapshot(out) == before) << "the earlier output folder changed";
  EXPECT_FALSE(hasHiddenLeftovers(root));

  std::atomic<bool> cancel{false};
  CorrespondencePipelineOptions options;
  options.overwrite = true;
  const Progress progress(
      [&](double fraction, const std::string&) {
        if (fraction > 0.9) cancel.store(true);
      },
      &cancel);
  EXPECT_THROW(runCorrespondencePipeline(project, out, options, progress), CancelledError);
  EXPECT_TRUE(snapshot(out) == before) << "the earlier output folder changed";
  EXPECT_FALSE(hasHiddenLeftovers(root));

  // No survivors with overwrite allowed: refused, the earlier folder untouched.
  CorrespondencePipelineOptions noBudget = withNoStepBudget();
  noBudget.overwrite = true;
  EXPECT_THROW(runCorrespondencePipeline(project, out, noBudget), NumericalError);
  EXPECT_TRUE(snapshot(out) == before) << "the earlier output folder changed";
  EXPECT_FALSE(hasHiddenLeftovers(root));

  // Without overwrite a non-empty folder is refused before any work.
  EXPECT_THROW(runCorrespondencePipeline(project, out), InvalidInputError);
  EXPECT_TRUE(snapshot(out) == before) << "the earlier output folder changed";
}

}  // namespace
}  // namespace ms
