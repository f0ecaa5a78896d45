// End to end: a synthetic two-group sample built from a low-level icosphere, with random sizes,
// rotations and translations, through analyzeShapes.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "analysis_test_shapes.h"
#include "core/analysis/shape_analysis.h"
#include "core/analysis/unit_volume.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"

namespace ms {
namespace {

// Landmarks sit on icosphere vertices: both poles and four ring vertices (not coplanar).
const std::vector<int> kLandmarkVertices = {0, 11, 1, 3, 6, 8};

ShapeAnalysisInput twoGroupSample(int perGroup, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.04, 0.04);
  std::uniform_real_distribution<double> size(0.5, 3.0);
  ShapeAnalysisInput input;
  for (std::size_t l = 0; l < kLandmarkVertices.size(); ++l) input.landmarkNames.push_back("L" + std::to_string(l + 1));
  for (int i = 0; i < 2 * perGroup; ++i) {
    const bool wide = i % 2 == 1;  // groups interleaved: "narrow" is listed first
    TriangleMesh mesh = wide ? test::ellipsoid(3, 1.0, 1.3 + jitter(rng), 0.9 + jitter(rng))
                             : test::ellipsoid(3, 1.3 + jitter(rng), 1.0, 0.9 + jitter(rng));
    if (wide) {  // a local bulge: not an affine difference, so the landmark-only TPS cannot follow it
      for (Vec3& p : mesh.vertices) p *= 1.0 + 0.2 * std::exp(-(p - Vec3(0.0, 0.0, 0.9)).squaredNorm() / 0.1);
    }
    test::transform(mesh, size(rng), test::randomRotation(rng), test::randomVector(rng, 20.0));
    std::vector<std::optional<Vec3>> landmarks;
    for (int v : kLandmarkVertices) landmarks.emplace_back(mesh.vertices[v]);
    if (i == 2) landmarks[5] = std::nullopt;  // one missing landmark
    if (i > 0) mesh.triangles.clear();        // shared connectivity: only the first carries it
    input.remeshes.push_back(std::move(mesh));
    input.ids.push_back("specimen_" + std::to_string(i));
    input.groups.push_back(wide ? "wide" : "narrow");
    input.landmarks.push_back(landmarks);
  }
  return input;
}

TEST(ShapeAnalysis, TwoGroupSampleIsSeparatedByPc1AndEveryStepHoldsItsInvariant) {
  const ShapeAnalysisInput input = twoGroupSample(5, 42);
  const ShapeAnalysisResult result = analyzeShapes(input);
  const std::size_t n = input.remeshes.size();
  const std::vector<Triangle>& triangles = input.remeshes[0].triangles;

  // Unit volume exactly, and the aligned shape is the scaled shape moved rigidly.
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(enclosedVolume(result.procrustes.aligned[i], triangles), 1.0, 1e-12);
    EXPECT_NEAR(result.scaling[i].scale, 1.0 / std::cbrt(enclosedVolume(input.remeshes[i].vertices, triangles)), 1e-15);
    for (int k : {0, 100, 641}) {
      const Vec3 expected = result.procrustes.transforms[i].apply(result.scaling[i].scale * input.remeshes[i].vertices[k]);
      EXPECT_LT((expected - result.procrustes.aligned[i][k]).norm(), 1e-12);
    }
    // Landmarks follow the same scale and rigid motion: here they are vertices, so they coincide.
    for (std::size_t l = 0; l < kLandmarkVertices.size(); ++l) {
      if (i == 2 && l == 5) {
        EXPECT_FALSE(result.alignedLandmarks[i][l].has_value());
        continue;
      }
      EXPECT_LT((*result.alignedLandmarks[i][l] - result.procrustes.aligned[i][kLandmarkVertices[l]]).norm(), 1e-12);
    }
  }

  // PC1 separates the groups, whose difference dominates the variance.
  ASSERT_GE(result.pca.componentCount(), 1);
  double narrowMax = -1e300, narrowMin = 1e300, wideMax = -1e300, wideMin = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = result.pca.scores(static_cast<Eigen::Index>(i), 0);
    if (input.groups[i] == "narrow") {
      narrowMax = std::max(narrowMax, s);
      narrowMin = std::min(narrowMin, s);
    } else {
      wideMax = std::max(wideMax, s);
      wideMin = std::min(wideMin, s);
    }
  }
  EXPECT_TRUE(narrowMax < wideMin || wideMax < narrowMin) << "PC1 does not separate the groups";
  EXPECT_GT(result.pca.percent[0], 80.0);
  EXPECT_LE(result.pca.componentCount(), static_cast<int>(n) - 1);
  EXPECT_GE(result.pca.componentCount(), 3);
  ASSERT_EQ(result.pcShapes.size(), 3u);

  // Means: groups in the order of first appearance, grand mean = PCA mean, volumes near 1.
  ASSERT_EQ(result.groupMeans.size(), 2u);
  EXPECT_EQ(result.groupMeans[0].group, "narrow");
  EXPECT_EQ(result.groupMeans[1].group, "wide");
  EXPECT_EQ(result.grandMean.positions, result.pca.mean);
  for (const MeanShape& mean : result.groupMeans) EXPECT_NEAR(mean.volume, 1.0, 0.05);

  // Default comparison: the first two groups; the consistent morph reaches the target exactly,
  // the TPS is exact at its landmarks but not elsewhere.
  ASSERT_TRUE(result.comparison.has_value());
  const GroupComparison& c = *result.comparison;
  EXPECT_EQ(c.from, "narrow");
  EXPECT_EQ(c.to, "wide");
  EXPECT_EQ(c.tpsLandmarks.size(), kLandmarkVertices.size());
  EXPECT_EQ(c.morphToTarget.max, 0.0);
  EXPECT_GT(c.tpsToTarget.max, 1e-3);
  EXPECT_LE(c.tpsToTarget.mean, c.tpsToTarget.percentile95);
  EXPECT_LE(c.tpsToTarget.percentile95, c.tpsToTarget.max);
  // The TPS does bring the surfaces closer than the unwarped from-mean is.
  const std::vector<double> unwarped = distancesToSurface(result.groupMeans[0].positions, result.groupMeans[1].positions, triangles);
  EXPECT_GT(summarizeDistances(unwarped).mean, c.tpsToTarget.mean);
  const MeanShape& to = result.groupMeans[1];
  for (std::size_t l = 0; l < 5; ++l) {  // L6 is missing in one "narrow" specimen: its mean is not vertex 8's
    EXPECT_LT((c.tpsWarped[kLandmarkVertices[l]] - *to.landmarks[l]).norm(), 1e-10) << "landmark " << l;
  }
  EXPECT_LT(c.tpsMaxLandmarkError, 1e-10);

  const nlohmann::json report = shapeAnalysisReport(result);
  EXPECT_EQ(report["pca"]["components"].size(), static_cast<std::size_t>(result.pca.componentCount()));
  EXPECT_EQ(report["pca"]["components"][0]["percent"].get<double>(), result.pca.percent[0]);
  EXPECT_EQ(report["comparison"]["tps"]["distance_to_target"]["max"].get<double>(), c.tpsToTarget.max);
  EXPECT_EQ(report["comparison"]["consistent_morph_t1_distance_to_target"]["max"].get<double>(), 0.0);
  EXPECT_EQ(report["specimens"][3]["scale_factor"].get<double>(), result.scaling[3].scale);
  EXPECT_EQ(report["procrustes"]["iterations"].get<int>(), result.procrustes.iterations);
}

TEST(ShapeAnalysis, IsDeterministicAndInvariantToTheSpecimensPlacement) {
  const ShapeAnalysisInput input = twoGroupSample(3, 7);
  const ShapeAnalysisResult a = analyzeShapes(input);
  const ShapeAnalysisResult b = analyzeShapes(input);
  EXPECT_EQ(a.procrustes.aligned, b.procrustes.aligned);
  EXPECT_EQ(a.pca.eigenvalues, b.pca.eigenvalues);
  EXPECT_TRUE(a.pca.scores == b.pca.scores);
  // Moving and resizing a specimen changes nothing but its transform: same eigenvalues.
  ShapeAnalysisInput moved = input;
  test::transform(moved.remeshes[1], 4.0, Eigen::AngleAxisd(1.0, Vec3::UnitZ()).toRotationMatrix(), Vec3(5, 5, 5));
  const ShapeAnalysisResult c = analyzeShapes(moved);
  for (int j = 0; j < a.pca.componentCount(); ++j) EXPECT_NEAR(c.pca.eigenvalues[j], a.pca.eigenvalues[j], 1e-9 * a.pca.eigenvalues[0]);
}

TEST(ShapeAnalysis, ExplicitComparisonAndItsErrors) {
  ShapeAnalysisInput input = twoGroupSample(2, 3);
  input.compare = ComparePair{"wide", "narrow"};
  const ShapeAnalysisResult result = analyzeShapes(input);
  ASSERT_TRUE(result.comparison.has_value());
  EXPECT_EQ(result.comparison->from, "wide");
  input.compare = ComparePair{"wide", "tall"};
  EXPECT_THROW(analyzeShapes(input), InvalidInputError);
  input.compare = ComparePair{"wide", "wide"};
  EXPECT_THROW(analyzeShapes(input), InvalidInputError);
  // One group: no comparison, and the report says why.
  input.compare.reset();
  for (std::string& g : input.groups) g = "one";
  const ShapeAnalysisResult single = analyzeShapes(input);
  EXPECT_FALSE(single.comparison.has_value());
  EXPECT_TRUE(shapeAnalysisReport(single)["comparison"].is_null());
  EXPECT_FALSE(single.comparisonSkippedReason.empty());
}

TEST(ShapeAnalysis, RefusesInconsistentInput) {
  const ShapeAnalysisInput good = twoGroupSample(2, 5);
  ShapeAnalysisInput bad = good;
  bad.remeshes[1].vertices.pop_back();
  EXPECT_THROW(analyzeShapes(bad), InvalidInputError);
  bad = good;
  bad.remeshes[1].triangles = bad.remeshes[0].triangles;
  std::swap(bad.remeshes[1].triangles[0][1], bad.remeshes[1].triangles[0][2]);
  EXPECT_THROW(analyzeShapes(bad), InvalidInputError);  // different connectivity
  bad = good;
  bad.remeshes[0].triangles.pop_back();
  EXPECT_THROW(analyzeShapes(bad), InvalidInputError);  // open surface
  bad = good;
  bad.ids.pop_back();
  EXPECT_THROW(analyzeShapes(bad), InvalidInputError);
  bad = good;
  bad.landmarks[0].pop_back();
  EXPECT_THROW(analyzeShapes(bad), InvalidInputError);
  bad = good;
  for (auto& specimen : bad.landmarks) specimen[1] = specimen[0];  // coincident TPS landmarks
  EXPECT_THROW(analyzeShapes(bad), InvalidInputError);
  bad = good;
  for (Vec3& p : bad.remeshes[2].vertices) p.x() = -p.x();  // mirrored: inward-oriented
  EXPECT_THROW(analyzeShapes(bad), InvalidInputError);
}

// Every number of two analyses, bit for bit: scales, alignment, PCA, means and the comparison.
void expectTheSameBits(const ShapeAnalysisResult& a, const ShapeAnalysisResult& b) {
  ASSERT_EQ(a.scaling.size(), b.scaling.size());
  for (std::size_t i = 0; i < a.scaling.size(); ++i) EXPECT_EQ(a.scaling[i].scale, b.scaling[i].scale);
  EXPECT_EQ(a.procrustes.aligned, b.procrustes.aligned);
  EXPECT_EQ(a.procrustes.sumOfSquaresPerIteration, b.procrustes.sumOfSquaresPerIteration);
  EXPECT_EQ(a.pca.eigenvalues, b.pca.eigenvalues);
  EXPECT_TRUE(a.pca.scores == b.pca.scores);
  EXPECT_EQ(a.pca.directions, b.pca.directions);
  EXPECT_EQ(a.grandMean.positions, b.grandMean.positions);
  ASSERT_TRUE(a.comparison && b.comparison);
  EXPECT_EQ(a.comparison->fields.logAreaRatio, b.comparison->fields.logAreaRatio);
  EXPECT_EQ(a.comparison->tpsToTarget.mean, b.comparison->tpsToTarget.mean);
  EXPECT_EQ(a.comparison->tpsToTarget.max, b.comparison->tpsToTarget.max);
}

// The remesh files of a sample, written in double precision (so they hold the same numbers).
std::vector<std::filesystem::path> writeRemeshFiles(const ShapeAnalysisInput& input, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "test_output" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> files;
  for (std::size_t i = 0; i < input.remeshes.size(); ++i) {
    files.push_back(dir / (input.ids[i] + ".ply"));
    writePly(files.back(), TriangleMesh{input.remeshes[i].vertices, input.remeshes.front().triangles});
  }
  return files;
}

TEST(ShapeAnalysis, StreamedRemeshFilesGiveTheSameBitsAsRemeshesInMemory) {
  const ShapeAnalysisInput inMemory = twoGroupSample(3, 13);
  ShapeAnalysisInput streamed = inMemory;
  streamed.remeshes.clear();
  streamed.streamed = streamRemeshFiles(writeRemeshFiles(inMemory, "streamed_remeshes"));
  expectTheSameBits(analyzeShapes(inMemory), analyzeShapes(streamed));
}

TEST(ShapeAnalysis, StreamedRemeshesNameTheFileOrSpecimenThatDoesNotFit) {
  const ShapeAnalysisInput inMemory = twoGroupSample(2, 17);
  std::vector<std::filesystem::path> files = writeRemeshFiles(inMemory, "streamed_remeshes_bad");
  ShapeAnalysisInput streamed = inMemory;
  streamed.remeshes.clear();
  auto messageOf = [&]() -> std::string {
    try {
      analyzeShapes(streamed);
    } catch (const InvalidInputError& error) {
      return error.what();
    }
    return "no error";
  };
  // A file with other triangles (one flipped) than the first.
  TriangleMesh flipped{inMemory.remeshes[2].vertices, inMemory.remeshes.front().triangles};
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  writePly(files[2], flipped);
  streamed.streamed = streamRemeshFiles(files);
  EXPECT_NE(messageOf().find(files[2].string()), std::string::npos) << messageOf();
  // A missing file: the reader's own error, which names it.
  files[2] = files[2].parent_path() / "absent.ply";
  streamed.streamed = streamRemeshFiles(files);
  try {
    analyzeShapes(streamed);
    ADD_FAILURE() << "a missing remesh file was not reported";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("absent.ply"), std::string::npos) << error.what();
  }
  // A reader that returns too few positions: the specimen is named.
  streamed.streamed->positions = [&](std::size_t i) {
    std::vector<Vec3> positions = inMemory.remeshes[i].vertices;
    if (i == 1) positions.pop_back();
    return positions;
  };
  EXPECT_NE(messageOf().find("specimen 2 ('specimen_1')"), std::string::npos) << messageOf();
  // Both kinds of input at once is refused rather than one silently ignored.
  streamed.remeshes = inMemory.remeshes;
  EXPECT_NE(messageOf().find("both"), std::string::npos) << messageOf();
}

TEST(ShapeAnalysis, GivesTheSameBitsOnOneOrSeveralThreads) {
  // Level-3 ellipsoids (642 vertices, 1,926 coordinates) span one PCA block; the PCA's slabs and
  // blocks are split over threads only when there are several, so use a level-5 sample as well.
  for (const int level : {3, 5}) {
    ShapeAnalysisInput input = twoGroupSample(3, 11);
    if (level == 5) {
      for (size_t i = 0; i < input.remeshes.size(); ++i) {
        TriangleMesh fine = test::ellipsoid(5, 1.0 + 0.05 * static_cast<double>(i), 1.2, 0.9);
        if (i > 0) fine.triangles.clear();
        input.remeshes[i] = std::move(fine);
        for (size_t l = 0; l < kLandmarkVertices.size(); ++l)
          if (input.landmarks[i][l]) input.landmarks[i][l] = input.remeshes[i].vertices[kLandmarkVertices[l]];
      }
    }
    ShapeAnalysisOptions one, three;
    one.threads = 1;
    three.threads = 3;
    const ShapeAnalysisResult a = analyzeShapes(input, one);
    SCOPED_TRACE("level " + std::to_string(level));
    expectTheSameBits(a, analyzeShapes(input, three));
  }
}

TEST(ShapeAnalysis, CancellationIsHonoured) {
  const ShapeAnalysisInput input = twoGroupSample(2, 9);
  std::atomic<bool> cancel{true};
  EXPECT_THROW(analyzeShapes(input, {}, Progress(nullptr, &cancel)), CancelledError);
}

}  // namespace
}  // namespace ms
