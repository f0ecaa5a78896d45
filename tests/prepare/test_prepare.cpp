// Preparation: deviation measurement, components, handle cutting, wrapping, simplification,
// remeshing and the whole pipeline, on meshes with known topology and geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"
#include "core/prepare/alpha_wrap.h"
#include "core/prepare/component_bridging.h"
#include "core/prepare/handle_cutting.h"
#include "core/prepare/mesh_components.h"
#include "core/prepare/prepare_surface.h"
#include "core/prepare/remesh_surface.h"
#include "core/prepare/simplify_surface.h"
#include "core/prepare/surface_deviation.h"
#include "core/topology/topology_check.h"
#include "tests/prepare/prepare_test_meshes.h"

namespace ms {
namespace {

using test::makeCube;
using test::makeSphereWithHandle;
using test::makeTorus;
using test::merged;
using test::scaled;

bool hasStep(const PreparationResult& r, const std::string& name) {
  for (const PreparationStep& s : r.steps)
    if (s.name == name) return true;
  return false;
}

const RepairAttempt* acceptedAttempt(const PreparationResult& r) {
  for (const RepairAttempt& a : r.repairAttempts)
    if (a.accepted) return &a;
  return nullptr;
}

TEST(SurfaceDeviation, ConcentricCubesGiveTheAnalyticDistances) {
  // Samples: 8 corners + 12 triangle centroids per cube. Every inner sample lies 0.01 inside an
  // outer face; outer centroids are 0.01 from the inner cube, outer corners sqrt(3) * 0.01.
  const double s3 = std::sqrt(3.0);
  const SurfaceDeviation d = measureSurfaceDeviation(makeCube(1.0), makeCube(1.01));
  EXPECT_EQ(d.referenceToResult.count, 20);
  EXPECT_NEAR(d.referenceToResult.mean, 0.01, 1e-12);
  EXPECT_NEAR(d.referenceToResult.max, 0.01, 1e-12);
  EXPECT_NEAR(d.resultToReference.mean, (8 * s3 * 0.01 + 12 * 0.01) / 20, 1e-12);
  EXPECT_EQ(d.twoSided.count, 40);
  EXPECT_NEAR(d.twoSided.mean, (32 * 0.01 + 8 * s3 * 0.01) / 40, 1e-12);
  EXPECT_NEAR(d.twoSided.max, s3 * 0.01, 1e-12);
  EXPECT_NEAR(d.twoSided.percentile95, s3 * 0.01, 1e-12);  // nearest rank 38 of 40
  EXPECT_NEAR(d.referenceDiagonal, 2.0 * s3, 1e-12);
  EXPECT_NEAR(d.meanRelative(), d.twoSided.mean / (2.0 * s3), 1e-15);
}

TEST(SurfaceDeviation, IdenticalSurfacesHaveZeroDeviation) {
  const TriangleMesh sphere = makeIcosphere(2);
  const SurfaceDeviation d = measureSurfaceDeviation(sphere, sphere);
  EXPECT_LT(d.twoSided.max, 1e-14);  // centroids are rounded once
  EXPECT_THROW(measureSurfaceDeviation(TriangleMesh{}, sphere), InvalidInputError);
}

TEST(MeshComponents, KeepsTheLargestByArea) {
  const TriangleMesh big = makeIcosphere(2), small = scaled(makeIcosphere(1), 0.3, Vec3(5, 0, 0));
  const LargestComponentResult r = keepLargestComponent(merged(small, big));
  EXPECT_EQ(r.componentsBefore, 2);
  EXPECT_EQ(r.removedComponents, 1);
  EXPECT_EQ(r.removedTriangles, small.triangleCount());
  EXPECT_EQ(r.mesh.vertexCount(), big.vertexCount());
  EXPECT_EQ(r.mesh.vertices, big.vertices);  // renumbered in original order
  EXPECT_EQ(r.mesh.triangles, big.triangles);
}

TEST(ComponentBridging, JoinsTwoSpheresIntoOneGenusZeroSurface) {
  const TriangleMesh a = makeIcosphere(2), b = scaled(makeIcosphere(2), 0.5, Vec3(1.8, 0, 0));
  const ComponentBridgingResult r = bridgeComponents(merged(a, b));
  ASSERT_EQ(r.bridges.size(), 1u);
  // Face centre to face centre across the gap between x = 1 and x = 1.3 (centres lie inside the spheres).
  EXPECT_GT(r.bridges[0].length, 0.3);
  EXPECT_LT(r.bridges[0].length, 0.45);
  const TopologyReport report = checkTopology(r.mesh);
  EXPECT_TRUE(report.validGenus0) << (report.problems.empty() ? "" : report.problems[0]);
  EXPECT_EQ(r.mesh.vertexCount(), a.vertexCount() + b.vertexCount());  // no vertex added or moved
  EXPECT_EQ(r.mesh.triangleCount(), a.triangleCount() + b.triangleCount() - 2 + 6);
}

TEST(HandleCutting, CutsATorusAroundItsTube) {
  const double R = 1.0, r = 0.3;
  const TriangleMesh torus = makeTorus(R, r);
  const HandleCuttingResult cut = cutHandles(torus);
  ASSERT_EQ(cut.cuts.size(), 1u);
  // The shortest non-separating loop goes around the tube: about 2 pi r, not 2 pi (R - r).
  EXPECT_NEAR(cut.cuts[0].loopLength, 2 * M_PI * r, 0.1 * 2 * M_PI * r);
  const TopologyReport report = checkTopology(cut.mesh);
  EXPECT_TRUE(report.validGenus0) << (report.problems.empty() ? "" : report.problems[0]);
  // The cut removes a thin slice only: the volume stays near 2 pi^2 R r^2.
  EXPECT_NEAR(signedVolume(cut.mesh), 2 * M_PI * M_PI * R * r * r, 0.05 * 2 * M_PI * M_PI * R * r * r);
}

TEST(HandleCutting, RefusesOpenMeshes) {
  TriangleMesh open = makeIcosphere(2);
  open.triangles.pop_back();
  EXPECT_THROW(cutHandles(open), InvalidInputError);
}

TEST(AlphaWrap, ClosesHolesAndStaysNearTheInput) {
  TriangleMesh holed = makeIcosphere(3);
  holed.triangles.erase(holed.triangles.begin() + 100, holed.triangles.begin() + 103);
  AlphaWrapOptions options;
  options.alphaRelative = 1.0 / 10;
  options.offsetRelative = 1.0 / 1000;
  const AlphaWrapResult wrap = alphaWrapSurface(holed, options);
  const TopologyReport report = checkTopology(wrap.mesh);
  EXPECT_TRUE(report.validGenus0 && report.outwardOriented);
  EXPECT_NEAR(wrap.offset, 2 * std::sqrt(3.0) / 1000, 1e-12);
  EXPECT_NEAR(signedVolume(wrap.mesh), 4.0 / 3.0 * M_PI, 0.05 * 4.0 / 3.0 * M_PI);
  // The wrap lies on the offset surface: away from the three holes it is about the offset away.
  const SurfaceDeviation d = measureSurfaceDeviation(holed, wrap.mesh);
  EXPECT_LT(d.resultToReference.percentile95, 3 * wrap.offset);
  EXPECT_GT(d.resultToReference.mean, 0.5 * wrap.offset);
}

TEST(Simplify, ReachesTheTargetAndKeepsTheSphere) {
  const TriangleMesh sphere = makeIcosphere(5);  // 10,242 vertices
  SimplifyOptions options;
  options.targetVertices = 2000;
  const SimplifyResult r = simplifySurface(sphere, options);
  EXPECT_EQ(r.verticesBefore, 10242);
  EXPECT_EQ(r.verticesAfter, 2000);
  EXPECT_EQ(r.mesh.vertexCount(), 2000);
  EXPECT_TRUE(checkTopology(r.mesh).validGenus0);
  for (const Vec3& p : r.mesh.vertices) EXPECT_NEAR(p.norm(), 1.0, 0.01);
  EXPECT_LT(measureSurfaceDeviation(sphere, r.mesh).meanRelative(), 0.002);
  options.targetVertices = 3;
  EXPECT_THROW(simplifySurface(sphere, options), InvalidInputError);
}

TEST(Remesh, ReachesTheEdgeLengthOnTheSphere) {
  RemeshOptions options;
  options.targetEdgeLength = 0.1;
  const RemeshResult r = remeshSurface(makeIcosphere(3), options);
  EXPECT_NEAR(r.meanEdgeLengthAfter, 0.1, 0.03);
  EXPECT_TRUE(checkTopology(r.mesh).validGenus0);
  for (const Vec3& p : r.mesh.vertices) EXPECT_NEAR(p.norm(), 1.0, 0.02);
  options.targetEdgeLength = 0.0;
  EXPECT_THROW(remeshSurface(makeIcosphere(3), options), InvalidInputError);
}

TEST(PrepareSurface, ValidInputPassesThroughBitIdentical) {
  const TriangleMesh sphere = scaled(makeIcosphere(3), 2.5, Vec3(1, 2, 3));
  const PreparationResult r = prepareSurface(sphere);
  EXPECT_FALSE(r.changed);
  EXPECT_EQ(r.mesh.vertices, sphere.vertices);
  EXPECT_EQ(r.mesh.triangles, sphere.triangles);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].name, "pass through");
  EXPECT_TRUE(r.repairAttempts.empty());
  EXPECT_EQ(r.deviation.twoSided.max, 0.0);
}

TEST(PrepareSurface, TorusBecomesGenusZeroOnlyWithAReportedChange) {
  const TriangleMesh torus = makeTorus(1.0, 0.4);
  const PreparationResult r = prepareSurface(torus);
  EXPECT_EQ(r.inputReport.genus, 1);
  EXPECT_TRUE(r.changed);
  EXPECT_TRUE(r.resultReport.validGenus0);
  EXPECT_TRUE(hasStep(r, "repair"));
  const RepairAttempt* accepted = acceptedAttempt(r);
  ASSERT_NE(accepted, nullptr);
  EXPECT_EQ(accepted->method, "cut handles");
  EXPECT_GT(r.verticesAfter, r.verticesBefore);  // the copies of the cut loop and two cap centres
  EXPECT_GT(r.deviation.twoSided.max, 0.0);
  EXPECT_LT(r.deviation.meanRelative(), 0.005);
  // Same input, same bits.
  const PreparationResult again = prepareSurface(torus);
  EXPECT_EQ(again.mesh.vertices, r.mesh.vertices);
  EXPECT_EQ(again.mesh.triangles, r.mesh.triangles);
}

TEST(PrepareSurface, TorusWithoutHandleCuttingIsRefusedOrWrappedAsAsked) {
  const TriangleMesh torus = makeTorus(1.0, 0.5, 32, 16);
  PreparationOptions options;
  options.repair.allowHandleCutting = false;
  options.repair.wrapSchedule = {{1.0 / 40, 1.0 / 1000}};  // far narrower than the hole
  try {
    prepareSurface(torus, options);
    ADD_FAILURE() << "a narrow wrap cannot close the torus hole";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("genus 1"), std::string::npos) << e.what();
  }
  // A wrap wider than the hole closes it, with a large, reported deviation.
  options.repair.wrapSchedule = {{1.0 / 4, 1.0 / 200}};
  options.repair.maxMeanDeviationRelative = 0.5;
  const PreparationResult r = prepareSurface(torus, options);
  EXPECT_TRUE(r.resultReport.validGenus0);
  ASSERT_NE(acceptedAttempt(r), nullptr);
  EXPECT_EQ(acceptedAttempt(r)->method, "alpha wrap");
  EXPECT_GT(r.deviation.maxRelative(), 0.05);  // the filled hole is far from the input
}

TEST(PrepareSurface, SphereWithASmallTunnelIsRepairedWithASmallDeviation) {
  const TriangleMesh mesh = makeSphereWithHandle(4, Vec3(1, 0, 0.2), Vec3(1, 0, -0.2), 0.1);
  ASSERT_EQ(checkTopology(mesh).genus, 1);
  const PreparationResult r = prepareSurface(mesh);
  EXPECT_TRUE(r.resultReport.validGenus0);
  EXPECT_TRUE(r.changed);
  EXPECT_LT(r.deviation.meanRelative(), 0.001);
  EXPECT_LT(r.deviation.maxRelative(), 0.05);
}

TEST(PrepareSurface, SphereWithATunnelCanBeWrappedShut) {
  const TriangleMesh mesh = makeSphereWithHandle(3, Vec3(1, 0, 0.25), Vec3(1, 0, -0.25), 0.1);
  PreparationOptions options;
  options.repair.allowHandleCutting = false;
  options.repair.wrapSchedule = {{1.0 / 100, 1.0 / 3000}, {1.0 / 15, 1.0 / 1000}};
  const PreparationResult r = prepareSurface(mesh, options);
  EXPECT_TRUE(r.resultReport.validGenus0);
  ASSERT_EQ(r.repairAttempts.size(), 2u);
  EXPECT_FALSE(r.repairAttempts[0].accepted);  // the narrow wrap keeps the tunnel
  EXPECT_EQ(r.repairAttempts[0].genus, 1);
  EXPECT_TRUE(r.repairAttempts[1].accepted);
  EXPECT_LT(r.deviation.meanRelative(), 0.005);
}

TEST(PrepareSurface, SimplifiesAValidSurfaceWhenAsked) {
  PreparationOptions options;
  options.targetVertices = 1000;
  const PreparationResult r = prepareSurface(makeIcosphere(4), options);
  EXPECT_TRUE(r.changed);
  EXPECT_EQ(r.verticesAfter, 1000);
  EXPECT_TRUE(hasStep(r, "simplify"));
  EXPECT_FALSE(hasStep(r, "repair"));
  EXPECT_TRUE(r.resultReport.validGenus0);
}

TEST(PrepareSurface, BigInvalidInputIsSimplifiedBeforeAndAfterTheRepair) {
  PreparationOptions options;
  options.targetVertices = 800;
  const PreparationResult r = prepareSurface(makeTorus(1.0, 0.4, 96, 48), options);  // 4,608 vertices, genus 1
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_EQ(r.steps[0].name, "simplify");
  EXPECT_EQ(r.steps[0].verticesAfter, 800);
  EXPECT_EQ(r.steps[1].name, "repair");
  EXPECT_EQ(r.steps[2].name, "simplify");
  EXPECT_EQ(r.verticesAfter, 800);
  EXPECT_TRUE(r.resultReport.validGenus0);
  EXPECT_LT(r.deviation.meanRelative(), 0.005);  // measured against the original input
}

TEST(PrepareSurface, RejectsEmptyInputAndBadTargets) {
  EXPECT_THROW(prepareSurface(TriangleMesh{}), InvalidInputError);
  PreparationOptions options;
  options.targetEdgeLength = -1.0;
  EXPECT_THROW(prepareSurface(makeIcosphere(1), options), InvalidInputError);
}

}  // namespace
}  // namespace ms
