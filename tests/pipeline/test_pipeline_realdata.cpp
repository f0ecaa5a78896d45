// The run pipeline on real surfaces from ../shared/data (skipped when absent).
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "core/io/mesh_io.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "tests/pipeline/pose_copies.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

const fs::path kData = MORPHOSPHERE_SOURCE_DIR "/../shared/data/conformal-benchmark";

// Six landmarks: the vertices extreme along +-x, +-y, +-z (lowest index on ties).
LandmarkList extremeVertexLandmarks(const TriangleMesh& mesh) {
  LandmarkList list;
  const char* names[] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      int best = 0;
      for (int v = 1; v < mesh.vertexCount(); ++v) {
        const double a = mesh.vertices[v][axis], b = mesh.vertices[best][axis];
        if (side == 0 ? a < b : a > b) best = v;
      }
      list.push_back({names[2 * axis + side], mesh.vertices[best]});
    }
  return list;
}

TEST(PipelineRealData, DavidUnderSimilarityTransformsGivesTheSameRemeshWithoutFolds) {
  const fs::path file = kData / "david.ply";
  if (!fs::exists(file)) GTEST_SKIP() << "../shared/data/conformal-benchmark/david.ply is absent";
  const TriangleMesh mesh = readMesh(file);
  const fs::path root = fs::temp_directory_path() / ("ms_pipeline_real_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  Project project;
  project.file = root / "project.json";
  project.landmarks.names = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  project.settings.samplingLevel = 6;
  const double worst = poseCopiesWorstRelativeDifference(project, mesh, extremeVertexLandmarks(mesh), root);
  EXPECT_LE(worst, 1e-6);
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(root / "out" / "report.json"));
  EXPECT_LE(report["totals"]["max_landmark_residual_rad"].get<double>(), 1e-9);
  EXPECT_EQ(report["totals"]["folded_triangles"].get<int>(), 0);
  fs::remove_all(root);
}

}  // namespace
}  // namespace ms
