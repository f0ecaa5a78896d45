// The analysis stage appended to the run pipeline, end to end on the bundled sample (4 + 4
// synthetic braincases): the analysis files appear in the output folder, and PC1 separates the
// two groups (their mean PC1 scores differ by far more than the within-group spread).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include "core/io/mesh_io.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/pipeline/shape_analysis_stage.h"
#include "core/project/project.h"
#include "core/sample/sample_project.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

std::map<std::string, std::vector<double>> pc1ScoresByGroup(const fs::path& scoresCsv) {
  std::ifstream in(scoresCsv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("id,group,PC1", 0), 0u) << line;
  std::map<std::string, std::vector<double>> scores;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string id, group, pc1;
    std::getline(row, id, ',');
    std::getline(row, group, ',');
    std::getline(row, pc1, ',');
    scores[group].push_back(std::stod(pc1));
  }
  return scores;
}

TEST(ShapeAnalysisStage, OnTheBundledSamplePc1SeparatesTheGroups) {
  const fs::path root = fs::temp_directory_path() / ("ms_analysis_stage_" + std::to_string(::getpid()));
  fs::remove_all(root);
  Project project = loadProject(writeSampleProject(root / "project").projectFile);
  project.settings.samplingLevel = 5;  // enough for the group difference, quick in CI
  CorrespondencePipelineOptions options;
  options.analysis = shapeAnalysisStage(project.settings);
  const CorrespondenceRun run = runCorrespondencePipeline(project, root / "out", options);

  for (const char* file : {"pca/variance.csv", "pca/scores.csv", "means/all.ply", "semilandmarks.csv",
                           "landmarks_aligned.csv", "compare/A_to_B.ply", "compare/A_to_B_tps.ply"})
    EXPECT_TRUE(fs::exists(root / "out" / file)) << file;
  ASSERT_TRUE(run.report.contains("analysis"));

  const auto scores = pc1ScoresByGroup(root / "out" / "pca" / "scores.csv");
  ASSERT_EQ(scores.size(), 2u);
  const std::vector<double>& a = scores.at("A");
  const std::vector<double>& b = scores.at("B");
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  // Separation: every A score lies on one side of every B score.
  const bool aBelow = *std::max_element(a.begin(), a.end()) < *std::min_element(b.begin(), b.end());
  const bool aAbove = *std::min_element(a.begin(), a.end()) > *std::max_element(b.begin(), b.end());
  EXPECT_TRUE(aBelow || aAbove);

  // The comparison surface carries the displacement and growth fields.
  const std::vector<ScalarField> fields = readPlyVertexScalars(root / "out" / "compare" / "A_to_B.ply");
  std::vector<std::string> names;
  for (const ScalarField& f : fields) names.push_back(f.name);
  for (const char* name : {"normal_displacement", "tangential_x", "tangential_y", "tangential_z", "log_area_ratio"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  fs::remove_all(root);
}

}  // namespace
}  // namespace ms
