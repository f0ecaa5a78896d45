// writeShapeAnalysisOutputs: the files exist with the documented headers, and their numbers read
// back to exactly the result's.
#include <charconv>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "analysis_test_shapes.h"
#include "core/analysis/shape_analysis.h"
#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"

namespace ms {
namespace {

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readWholeFile(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream fields(line);
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

double number(const std::string& text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_TRUE(ec == std::errc() && end == text.data() + text.size()) << "not a number: " << text;
  return value;
}

ShapeAnalysisInput sample() {
  std::mt19937 rng(77);
  ShapeAnalysisInput input;
  input.landmarkNames = {"n", "s", "a", "b", "c"};
  const std::vector<int> vertices = {0, 11, 1, 3, 6};
  for (int i = 0; i < 6; ++i) {
    const double stretch = 1.0 + 0.1 * i;
    TriangleMesh mesh = i % 2 == 0 ? test::ellipsoid(2, stretch, 1.0, 1.0) : test::ellipsoid(2, 1.0, stretch, 1.0);
    test::transform(mesh, 1.0 + i, test::randomRotation(rng), test::randomVector(rng, 3.0));
    std::vector<std::optional<Vec3>> landmarks;
    for (int v : vertices) landmarks.emplace_back(mesh.vertices[v]);
    if (i == 1) landmarks[4].reset();
    input.landmarks.push_back(landmarks);
    input.remeshes.push_back(mesh);
    input.ids.push_back(i == 0 ? "id, with comma" : "s" + std::to_string(i));
    input.groups.push_back(i % 2 == 0 ? "Pan troglodytes" : "Homo");
  }
  return input;
}

TEST(ShapeAnalysisOutputs, WritesEveryFileWithTheDocumentedContent) {
  const ShapeAnalysisInput input = sample();
  const ShapeAnalysisResult result = analyzeShapes(input);
  const std::filesystem::path dir = std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "test_output" / "analysis_outputs";
  std::filesystem::remove_all(dir);
  writeShapeAnalysisOutputs(dir, input, result);

  // Every specimen is diag(a, b, c)·sphere, a 3-dimensional linear family: exactly 3 components remain.
  ASSERT_EQ(result.pca.componentCount(), 3);
  const auto variance = readCsv(dir / "pca" / "variance.csv");
  ASSERT_EQ(variance.size(), 1u + result.pca.componentCount());
  EXPECT_EQ(variance[0], (std::vector<std::string>{"component", "eigenvalue", "percent", "cumulative_percent"}));
  for (int c = 0; c < result.pca.componentCount(); ++c) {
    EXPECT_EQ(variance[c + 1][0], std::to_string(c + 1));
    EXPECT_EQ(number(variance[c + 1][1]), result.pca.eigenvalues[c]);
    EXPECT_EQ(number(variance[c + 1][3]), result.pca.cumulativePercent[c]);
  }

  const std::string scores = readWholeFile(dir / "pca" / "scores.csv");
  EXPECT_EQ(scores.substr(0, scores.find('\n')), "id,group,PC1,PC2,PC3");
  EXPECT_NE(scores.find("\n\"id, with comma\",Pan troglodytes,"), std::string::npos);

  for (int k = 1; k <= 3; ++k) {
    for (const char* side : {"_plus", "_minus"}) {
      const TriangleMesh pc = readPly(dir / "pca" / ("PC" + std::to_string(k) + side + ".ply"));
      EXPECT_EQ(pc.vertices, side[1] == 'p' ? result.pcShapes[k - 1].plus : result.pcShapes[k - 1].minus);
      EXPECT_EQ(pc.triangles, result.triangles);
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "pca" / "PC4_plus.ply"));

  EXPECT_EQ(readPly(dir / "means" / "Pan_troglodytes.ply").vertices, result.groupMeans[0].positions);
  EXPECT_EQ(readPly(dir / "means" / "Homo.ply").vertices, result.groupMeans[1].positions);
  EXPECT_EQ(readPly(dir / "means" / "all.ply").vertices, result.grandMean.positions);

  const std::filesystem::path compare = dir / "compare" / "Pan_troglodytes_to_Homo.ply";
  EXPECT_EQ(readPly(compare).vertices, result.groupMeans[1].positions);
  const std::vector<ScalarField> fields = readPlyVertexScalars(compare);
  std::vector<std::string> names;
  for (const ScalarField& f : fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"normal_displacement", "tangential_x", "tangential_y", "tangential_z",
                                             "log_area_ratio"}));
  ASSERT_EQ(fields.size(), 5u);
  EXPECT_EQ(fields[0].values, result.comparison->fields.normalDisplacement);
  EXPECT_EQ(fields[4].values, result.comparison->fields.logAreaRatio);
  for (std::size_t k = 0; k < fields[2].values.size(); ++k) {
    EXPECT_EQ(fields[2].values[k], result.comparison->fields.tangentialDisplacement[k].y());
  }
  EXPECT_EQ(readPly(dir / "compare" / "Pan_troglodytes_to_Homo_tps.ply").vertices, result.comparison->tpsWarped);

  const auto semilandmarks = readCsv(dir / "semilandmarks.csv");
  const std::size_t points = result.procrustes.mean.size();
  ASSERT_EQ(semilandmarks.size(), 7u);
  ASSERT_EQ(semilandmarks[0].size(), 1 + 3 * points);
  EXPECT_EQ(semilandmarks[0][1], "x1");
  EXPECT_EQ(semilandmarks[0][3 * points], "z" + std::to_string(points));
  // Row 2 is specimen s1 (no quoting): every coordinate reads back bit for bit.
  ASSERT_EQ(semilandmarks[2].size(), 1 + 3 * points);
  EXPECT_EQ(semilandmarks[2][0], "s1");
  for (std::size_t k = 0; k < points; ++k) {
    for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(number(semilandmarks[2][1 + 3 * k + axis]), result.procrustes.aligned[1][k][axis]);
  }

  const auto landmarks = readCsv(dir / "landmarks_aligned.csv");
  ASSERT_EQ(landmarks.size(), 7u);
  EXPECT_EQ(landmarks[0][1], "n_x");
  EXPECT_EQ(landmarks[0][15], "c_z");
  EXPECT_EQ(landmarks[2][13], "NA");  // specimen s1 lacks landmark c
  EXPECT_EQ(number(landmarks[2][1]), result.alignedLandmarks[1][0]->x());

  // Nothing but the documented files (no temporaries left behind).
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2 + 6 + 3 + 2 + 2);
}

TEST(ShapeAnalysisOutputs, RefusesGroupsWhoseFileNamesCollide) {
  ShapeAnalysisInput input = sample();
  for (std::size_t i = 0; i < input.groups.size(); ++i) input.groups[i] = i % 2 == 0 ? "a b" : "a_b";
  const ShapeAnalysisResult result = analyzeShapes(input);
  const std::filesystem::path dir = std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "test_output" / "analysis_collide";
  std::filesystem::remove_all(dir);
  EXPECT_THROW(writeShapeAnalysisOutputs(dir, input, result), InvalidInputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "pca"));
  EXPECT_EQ(groupFileStem("all"), "all");
  EXPECT_EQ(groupFileStem("../x"), ".._x");
}

}  // namespace
}  // namespace ms
