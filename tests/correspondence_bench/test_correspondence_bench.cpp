// The correspondence benchmark's harness: the truth is exact where it is known analytically, the
// generator keeps every surface embedded and genus 0, the landmarks are where they are said to be,
// and the measurement of `run` and of the TPS baseline on a small real-data population.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <Eigen/Geometry>

#include "core/io/mesh_io.h"
#include "core/sample/braincase_shape.h"
#include "core/topology/self_intersections.h"
#include "core/topology/topology_check.h"
#include "tests/common/sanitizers.h"
#include "tests/correspondence_bench/correspondence_measure.h"

namespace ms::bench {
namespace {
namespace fs = std::filesystem;

using ms::test::underAddressSanitizer;

// A braincase of the bundled sample (642 vertices): smooth, closed, genus 0, mm-sized.
TriangleMesh smallBase() { return makeBraincase(BraincaseParameters{}, 3); }

// Two specimens of the small base (not simplified), with `landmarks` landmarks.
PopulationOptions smallPopulationOptions(int landmarks) {
  PopulationOptions options;
  options.specimens = 2;
  options.baseVertices = 0;
  options.landmarks = landmarks;
  return options;
}

Eigen::Isometry3d rigidMotion() {
  return Eigen::Translation3d(12.0, -4.0, 7.5) * Eigen::AngleAxisd(0.7, Vec3(1.0, -2.0, 0.5).normalized());
}

TEST(CorrespondenceTruth, IsExactForARigidMotionOfTheSameTriangulation) {
  const TriangleMesh base = smallBase();
  const std::vector<int> landmarks = farthestPointVertices(base, 8);
  const Eigen::Isometry3d motion = rigidMotion();
  CorrespondencePopulation population;
  population.base = base;
  population.landmarkVertices = landmarks;
  population.specimens.push_back(makeSpecimen("a", base, [](const Vec3& x) { return x; }, landmarks, 0.0));
  population.specimens.push_back(makeSpecimen("b", base, [&](const Vec3& x) { return Vec3(motion * x); }, landmarks, 0.0));
  population.sizeDiagonal = boundingBox(base).diagonal();
  const double tolerance = 1e-9 * population.sizeDiagonal;
  // Every point of a triangle (not only vertices) goes to its rigid image.
  for (int t = 0; t < base.triangleCount(); t += 7) {
    const Vec3 p = evaluateSurfacePoint(base, SurfacePoint{t, Eigen::Vector3d(0.2, 0.3, 0.5)});
    EXPECT_LE((population.trueCorrespondent(0, p, 1) - motion * p).norm(), tolerance) << "triangle " << t;
    EXPECT_LE((population.trueCorrespondentOnSurface(1, motion * p, 0) - p).norm(), tolerance) << "triangle " << t;
  }
  // The TPS of a rigid motion is that motion (its affine part is exact), so the baseline's error is
  // zero; a "run" that returned the rigid image of every point would have zero error too.
  std::vector<const TriangleMesh*> surfaces{&population.specimens[0].surface, &population.specimens[1].surface};
  const BaselineErrors baseline = thinPlateSplineErrors(population, 8, surfaces);
  EXPECT_LE(summarizeDistances(baseline.thinPlateSpline).max, 1e-7 * population.sizeDiagonal);
  EXPECT_LE(summarizeDistances(baseline.floor).max, tolerance);
  EXPECT_LE(summarizeDistances(runCorrespondenceErrors(population, surfaces)).max, tolerance);
  // An index shift of the semilandmarks is a real error and is measured as one.
  TriangleMesh shifted = population.specimens[1].surface;
  std::rotate(shifted.vertices.begin(), shifted.vertices.begin() + 1, shifted.vertices.end());
  surfaces[1] = &shifted;
  EXPECT_GT(summarizeDistances(runCorrespondenceErrors(population, surfaces)).mean, 1.0);
}

TEST(CorrespondenceTruth, FollowsTheBaseThroughAnIndependentRemesh) {
  const TriangleMesh base = smallBase();
  const std::vector<int> landmarks = farthestPointVertices(base, 6);
  const Eigen::Isometry3d motion = rigidMotion();
  const PopulationSpecimen specimen =
      makeSpecimen("b", base, [&](const Vec3& x) { return Vec3(motion * x); }, landmarks, 0.8 * meanEdgeLength(base));
  ASSERT_NE(specimen.surface.vertexCount(), base.vertexCount());
  // Every remeshed vertex lies on the deformed surface, and its base point is its rigid preimage.
  const double diagonal = boundingBox(base).diagonal();
  for (std::size_t v = 0; v < specimen.surface.vertices.size(); ++v) {
    const Vec3& p = specimen.surface.vertices[v];
    const Vec3 onBase = evaluateSurfacePoint(base, specimen.surfaceVertexBasePoint[v]);
    EXPECT_LE((motion * onBase - p).norm(), 1e-6 * diagonal) << "vertex " << v;
  }
}

TEST(CorrespondenceGenerator, IsADiffeomorphismThatKeepsTheSurfaceEmbeddedAndGenusZero) {
  const TriangleMesh base = smallBase();
  const PopulationOptions options = smallPopulationOptions(12);
  const CorrespondencePopulation population = makePopulation(base, options);
  const BoundingBox box = boundingBox(base);
  for (int k = 0; k < options.specimens; ++k) {
    const PopulationSpecimen& specimen = population.specimens[static_cast<std::size_t>(k)];
    SCOPED_TRACE(specimen.id);
    for (const TriangleMesh* mesh : {&specimen.dense, &specimen.surface}) {
      const TopologyReport topology = checkTopology(*mesh);
      EXPECT_EQ(topology.components, 1);
      EXPECT_EQ(topology.boundaryEdges, 0);
      ASSERT_TRUE(topology.genus.has_value());
      EXPECT_EQ(*topology.genus, 0);
      EXPECT_EQ(findSelfIntersections(*mesh).intersectingPairs, 0);
    }
    EXPECT_GT(signedVolume(specimen.dense), 0.0);  // orientation kept
    // The dense mesh is the deformation of the base, each factor's bound is the one stated, and
    // the Jacobian of the whole map (central differences at points throughout the box) is positive.
    ASSERT_TRUE(specimen.deformation.has_value());
    const SmoothDeformation& deformation = *specimen.deformation;
    for (int v = 0; v < base.vertexCount(); v += 13)
      EXPECT_EQ(specimen.dense.vertices[static_cast<std::size_t>(v)], deformation(base.vertices[static_cast<std::size_t>(v)]));
    for (const GaussianBumpField& field : deformation.bumps)
      EXPECT_NEAR(field.lipschitzBound(), options.deformation.lipschitzPerScale, 1e-12);
    SplitMix64 random(99);
    const double h = 1e-5 * box.diagonal();
    for (int s = 0; s < 200; ++s) {
      Vec3 x;
      for (int a = 0; a < 3; ++a) x[a] = random.uniform(box.min[a], box.max[a]);
      Eigen::Matrix3d jacobian;
      for (int a = 0; a < 3; ++a)
        jacobian.col(a) = (deformation(x + h * Vec3::Unit(a)) - deformation(x - h * Vec3::Unit(a))) / (2.0 * h);
      // det(I + Du) >= (1 - Lip(u))^3 for every factor: a bound the map must respect.
      const double lowest = deformation.linear.determinant() *
                            std::pow(1.0 - options.deformation.lipschitzPerScale, 3.0 * double(deformation.bumps.size()));
      EXPECT_GE(jacobian.determinant(), lowest * (1.0 - 1e-6));
    }
  }
  // The specimens differ from each other and from the base, and are not one triangulation.
  EXPECT_NE(population.specimens[0].surface.vertexCount(), population.specimens[1].surface.vertexCount());
  EXPECT_GT((population.specimens[0].dense.vertices[0] - population.specimens[1].dense.vertices[0]).norm(), 0.1);
  // Deterministic: the same options give the same bits.
  const CorrespondencePopulation again = makePopulation(base, options);
  EXPECT_EQ(again.specimens[1].surface.vertices, population.specimens[1].surface.vertices);
}

TEST(CorrespondenceGenerator, PutsTheLandmarksAtFarthestPointSampledBaseVertices) {
  const TriangleMesh base = smallBase();
  const PopulationOptions options = smallPopulationOptions(30);
  const CorrespondencePopulation population = makePopulation(base, options);
  ASSERT_EQ(population.landmarkVertices.size(), 30u);
  // Farthest-point order: each landmark is at least as far from the earlier ones as any later one.
  double previous = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < population.landmarkVertices.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < i; ++j)
      nearest = std::min(nearest, (base.vertices[static_cast<std::size_t>(population.landmarkVertices[i])] -
                                   base.vertices[static_cast<std::size_t>(population.landmarkVertices[j])]).norm());
    EXPECT_LE(nearest, previous + 1e-12);
    previous = nearest;
  }
  const double diagonal = boundingBox(base).diagonal();
  for (const PopulationSpecimen& specimen : population.specimens)
    for (std::size_t j = 0; j < population.landmarkVertices.size(); ++j) {
      const int v = population.landmarkVertices[j];
      EXPECT_EQ(specimen.landmarks[j], specimen.dense.vertices[static_cast<std::size_t>(v)]);
      // Its base point (through the truth's own lookup) is the base vertex.
      EXPECT_LE((evaluateSurfacePoint(base, specimen.basePoint(specimen.landmarks[j])) -
                 base.vertices[static_cast<std::size_t>(v)]).norm(), 1e-9 * diagonal);
    }
}

// Issue 17 on the benchmark's smallest real case (brain.ply simplified, 3 specimens, sampling
// level 4, 6 and 30 landmarks): the measurement itself, then `run` with the group-wise refinement
// (settings.refinement) closer to the truth than the landmark thin-plate spline + closest point at
// both landmark counts, every landmark exact and no fold. Without the refinement it is not
// (recorded). The kernel is the nearest-neighbour rule (the selection's 30-landmark shootings
// would double the test's time; it is measured by the benchmark program).
TEST(CorrespondenceBenchmark, RefinedRunBeatsTheThinPlateSplineOnTheBrain) {
  const fs::path brain = sharedDataFile("conformal-benchmark/brain.ply", MORPHOSPHERE_SOURCE_DIR);
  if (brain.empty()) GTEST_SKIP() << "../shared/data/conformal-benchmark/brain.ply is absent";
  if (underAddressSanitizer()) GTEST_SKIP() << "two whole `run`s of 3 specimens are too slow under ASan";
  const BenchmarkCase smallest = smallestBenchmarkCase();
  const CorrespondencePopulation population = makePopulation(readMesh(brain), smallest.population);
  for (const PopulationSpecimen& specimen : population.specimens) {
    EXPECT_EQ(findSelfIntersections(specimen.surface).intersectingPairs, 0) << specimen.id;
    EXPECT_EQ(checkTopology(specimen.surface).genus, std::optional<int>(0)) << specimen.id;
  }
  CorrespondenceMeasureOptions measure = smallest.measure;
  measure.settings.kernelSelection = ProjectSettings::KernelSelection::NearestNeighbourRule;
  const CorrespondenceBenchmarkResult plain = measureCorrespondence(population, measure);
  ASSERT_EQ(plain.rows.size(), 2u);
  EXPECT_EQ(plain.samplingVertices, 2562);
  for (const LandmarkCountResult& row : plain.rows) {
    SCOPED_TRACE(std::to_string(row.landmarks) + " landmarks, unrefined");
    EXPECT_TRUE(row.failed.empty());
    EXPECT_EQ(row.pairs, 6);
    EXPECT_EQ(row.run.millimetres.count, 6 * 2562);
    EXPECT_LE(row.maxLandmarkResidualRad, 1e-9);
    EXPECT_EQ(row.foldedTriangles, 0);
    // Errors are real distances on a 200 mm brain: positive, below a tenth of its size.
    for (const CorrespondenceErrors* errors : {&row.run, &row.thinPlateSpline}) {
      EXPECT_GT(errors->millimetres.mean, 0.0);
      EXPECT_LT(errors->millimetres.percentile95, 0.1 * population.sizeDiagonal);
      EXPECT_NEAR(errors->meanRelative, errors->millimetres.mean / population.sizeDiagonal, 1e-15);
    }
  }
  // More landmarks constrain the TPS more: its error drops.
  EXPECT_LT(plain.rows[1].thinPlateSpline.millimetres.mean, plain.rows[0].thinPlateSpline.millimetres.mean);

  measure.settings.refinementIterations = 3;
  const CorrespondenceBenchmarkResult refined = measureCorrespondence(population, measure);
  ASSERT_EQ(refined.rows.size(), 2u);
  for (size_t r = 0; r < refined.rows.size(); ++r) {
    const LandmarkCountResult& row = refined.rows[r];
    SCOPED_TRACE(std::to_string(row.landmarks) + " landmarks, refined");
    EXPECT_TRUE(row.failed.empty());
    EXPECT_LE(row.maxLandmarkResidualRad, 1e-9);
    EXPECT_EQ(row.foldedTriangles, 0);
    EXPECT_LT(row.run.millimetres.mean, 0.75 * plain.rows[r].run.millimetres.mean);
    EXPECT_LT(row.run.millimetres.mean, 0.8 * row.thinPlateSpline.millimetres.mean);
    RecordProperty("run_over_tps_" + std::to_string(row.landmarks) + "_landmarks",
                   std::to_string(row.run.millimetres.mean / row.thinPlateSpline.millimetres.mean));
    RecordProperty("unrefined_run_over_tps_" + std::to_string(row.landmarks) + "_landmarks",
                   std::to_string(plain.rows[r].run.millimetres.mean / plain.rows[r].thinPlateSpline.millimetres.mean));
  }
}

}  // namespace
}  // namespace ms::bench
