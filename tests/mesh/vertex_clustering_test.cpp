// Vertex clustering, the coarse stand-in a large surface is drawn with while the camera moves:
// about the asked-for size, every vertex near its cluster, the shape and orientation kept.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"
#include "core/mesh/vertex_clustering.h"

namespace ms {
namespace {

TEST(VertexClustering, KeepsTheShapeAndOrientationAtAboutTheAskedSize) {
  TriangleMesh sphere = makeIcosphere(6);  // 81,920 triangles
  for (Vec3& p : sphere.vertices) p = Vec3(2.0 * p.x(), p.y(), 0.7 * p.z());  // an ellipsoid
  const ClusteredMesh coarse = clusterVertices(sphere, 8000);
  EXPECT_GT(coarse.mesh.triangleCount(), 4000);
  EXPECT_LT(coarse.mesh.triangleCount(), 16000);
  // Each vertex lies in its cluster's cell, and so does the cluster's mean.
  for (std::size_t v = 0; v < sphere.vertices.size(); ++v) {
    ASSERT_LE((sphere.vertices[v] - coarse.mesh.vertices[coarse.clusterOf[v]]).norm(), std::sqrt(3.0) * coarse.cellSize);
  }
  // The same solid, outward: the volume within 3 % of the fine mesh's (4/3 pi 2 * 1 * 0.7).
  EXPECT_NEAR(signedVolume(coarse.mesh) / signedVolume(sphere), 1.0, 0.03);
  // Cluster means of a linear field are the field at the cluster positions.
  std::vector<double> x;
  for (const Vec3& p : sphere.vertices) x.push_back(p.x());
  const std::vector<double> means = clusterMeans(coarse, x);
  for (std::size_t c = 0; c < means.size(); ++c) EXPECT_NEAR(means[c], coarse.mesh.vertices[c].x(), 1e-12);
  // Deterministic.
  const ClusteredMesh again = clusterVertices(sphere, 8000);
  EXPECT_EQ(again.mesh.triangles, coarse.mesh.triangles);
  EXPECT_EQ(again.mesh.vertices, coarse.mesh.vertices);
}

TEST(VertexClustering, NormalsAreTheClustersMeanDirection) {
  const TriangleMesh sphere = makeIcosphere(5);
  const ClusteredMesh coarse = clusterVertices(sphere, 2000);
  const std::vector<Vec3> normals = clusterNormals(coarse, sphere.vertices);  // a unit sphere's normals
  for (std::size_t c = 0; c < normals.size(); ++c) {
    EXPECT_NEAR(normals[c].norm(), 1.0, 1e-12);
    EXPECT_GT(normals[c].dot(coarse.mesh.vertices[c].normalized()), 0.999);
  }
}

TEST(VertexClustering, RefusesATinyTargetAnEmptyMeshAndMismatchedFields) {
  const TriangleMesh sphere = makeIcosphere(2);
  EXPECT_THROW(clusterVertices(sphere, 3), InvalidInputError);
  EXPECT_THROW(clusterVertices(TriangleMesh{}, 100), InvalidInputError);
  const ClusteredMesh coarse = clusterVertices(sphere, 100);
  EXPECT_THROW(clusterMeans(coarse, {1.0, 2.0}), InvalidInputError);
  EXPECT_THROW(clusterNormals(coarse, {}), InvalidInputError);
  // A non-finite vertex (a broken file) still gives a stand-in, not undefined behaviour.
  TriangleMesh broken = makeIcosphere(3);
  broken.vertices[5] = Vec3(std::nan(""), 0.0, std::numeric_limits<double>::infinity());
  const ClusteredMesh stillDrawn = clusterVertices(broken, 200);
  EXPECT_GT(stillDrawn.mesh.triangleCount(), 0);
}

}  // namespace
}  // namespace ms
