// The sample-wide steps of the run pipeline: the kernel width chosen by hold-out prediction (in
// report.json, fixed by settings.kernel_width, the former rule by settings.kernel_selection), and
// the group-wise refinement (settings.refinement): it lowers every specimen's distance to the group's
// target, moves no landmark and folds no triangle; the output folder holds the refined maps, the
// same as the analysis object's (the refinement does not depend on the threads).
#include <gtest/gtest.h>

#include <unistd.h>

#include "core/correspondence/sphere_lddmm.h"
#include "core/io/mesh_io.h"
#include "core/mesh/sphere_folds.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/pipeline/project_analysis.h"
#include "tests/pipeline/pipeline_test_support.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ms_sample_stages_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

TEST(SampleStages, KernelWidthIsChosenByHoldOutPredictionAndReported) {
  const fs::path root = freshFolder("selection");
  Project project = test::smallSample(root / "project", 3);
  const CorrespondenceRun run = runCorrespondencePipeline(project, root / "out");
  const nlohmann::json& kernel = run.report["kernel"];
  const nlohmann::json& selection = kernel["selection"];
  const std::vector<double> widths = selection["candidate_widths"].get<std::vector<double>>();
  const int chosen = selection["chosen_index"].get<int>();
  const int best = selection["best_index"].get<int>();
  ASSERT_GE(chosen, best);
  ASSERT_GE(best, 0);
  EXPECT_EQ(kernel["width"].get<double>(), widths[chosen]);
  EXPECT_EQ(run.kernelWidth, widths[chosen]);
  for (size_t w = 0; w < widths.size(); ++w) {
    if (selection["rms_error_rad"][w].is_null()) continue;  // not evaluated (stopped early)
    EXPECT_GE(selection["rms_error_rad"][w].get<double>(), selection["rms_error_rad"][best].get<double>());
  }
  EXPECT_EQ(selection["specimens"].get<int>(), 4);
  EXPECT_GT(selection["shootings"].get<int>(), 0);
  EXPECT_LE(run.report["totals"]["max_landmark_residual_rad"].get<double>(), 1e-9);

  // By hand, and by the former rule.
  project.settings.kernelWidth = 0.9;
  const CorrespondenceRun fixed = runCorrespondencePipeline(project, root / "fixed");
  EXPECT_EQ(fixed.kernelWidth, 0.9);
  EXPECT_EQ(fixed.report["kernel"]["width_source"], "settings.kernel_width");
  EXPECT_FALSE(fixed.report["kernel"].contains("selection"));
  project.settings.kernelWidth.reset();
  project.settings.kernelSelection = ProjectSettings::KernelSelection::NearestNeighbourRule;
  const CorrespondenceRun rule = runCorrespondencePipeline(project, root / "rule");
  EXPECT_EQ(rule.kernelWidth, defaultSphereKernelWidth(rule.consensus));
}

TEST(SampleStages, RefinementLowersTheBendingEnergyWithoutMovingLandmarksOrFolding) {
  const fs::path root = freshFolder("refinement");
  Project project = test::smallSample(root / "project", 3);  // 642 semilandmarks keep the dense energy small
  project.settings.kernelWidth = 1.0;  // the refinement is tested, not the selection
  project.settings.refinementIterations = 2;
  const CorrespondenceRun run = runCorrespondencePipeline(project, root / "out");
  ASSERT_EQ(run.specimens.size(), project.specimens.size());
  EXPECT_EQ(run.report["refinement"]["iterations"], 2);
  for (const nlohmann::json& s : run.report["specimens"]) {
    const nlohmann::json& r = s["refinement"];
    const std::vector<double> distances = r["distance_to_mean"].get<std::vector<double>>();
    ASSERT_EQ(distances.size(), 3u);  // the Procrustes distance to the mean, reported beside
    // Every step lowers the bending energy against its iteration's mean (refused otherwise).
    const auto steps = r["bending_energy"].get<std::vector<std::pair<double, double>>>();
    ASSERT_EQ(steps.size(), 2u);
    for (const auto& [before, after] : steps) EXPECT_LE(after, before) << s["id"];
    EXPECT_LT(steps.back().second, steps.front().first) << s["id"];
    EXPECT_GE(r["accepted_steps"].get<int>(), 1) << s["id"];
    EXPECT_LE(r["landmark_residual_rad"].get<double>(), 1e-9) << s["id"];
    EXPECT_EQ(r["folded_triangles"].get<int>(), 0) << s["id"];
    EXPECT_GT(r["min_area_ratio"].get<double>(), 0.0) << s["id"];
  }
  EXPECT_EQ(run.report["totals"]["folded_triangles"].get<int>(), 0);
  // The output holds the refined maps: spheres/ fold-free and consistent with remesh/.
  for (size_t i = 0; i < project.specimens.size(); ++i) {
    const std::string& id = project.specimens[i].id;
    const TriangleMesh sphere = readPly(root / "out" / "spheres" / (id + ".ply"));
    EXPECT_EQ(countSphericalFolds(sphere.triangles, sphere.vertices), 0) << id;
    EXPECT_EQ(readPly(root / "out" / "remesh" / (id + ".ply")).vertices, run.specimens[i].remesh.vertices) << id;
  }

  // The analysis object gives the same refined remeshes, and drops them when refinement is off.
  ProjectAnalysis analysis(project);
  analysis.update();
  for (size_t i = 0; i < project.specimens.size(); ++i)
    EXPECT_EQ(analysis.results().specimens[i].outputRemesh().remesh.vertices, run.specimens[i].remesh.vertices);
  ProjectSettings off = project.settings;
  off.refinementIterations = 0;
  analysis.setSettings(off);
  analysis.update();
  EXPECT_EQ(analysis.lastUpdateCounts().flows, 0);
  for (const SpecimenResults& s : analysis.results().specimens) EXPECT_FALSE(s.refinement.has_value());
}

}  // namespace
}  // namespace ms
