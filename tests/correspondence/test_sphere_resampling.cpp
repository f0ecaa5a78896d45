// Sphere point location and icosphere resampling.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/common/errors.h"
#include "core/correspondence/sphere_lddmm.h"
#include "core/correspondence/sphere_point_locator.h"
#include "core/correspondence/sphere_resampling.h"
#include "core/mesh/icosphere.h"

namespace ms {
namespace {

// Squared distance from p to triangle (a, b, c), brute force over the plane and the three edges.
double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  auto segment = [&](const Vec3& u, const Vec3& v) {
    const double t = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
    return (p - (u + t * (v - u))).norm();
  };
  double best = std::min({segment(a, b), segment(b, c), segment(c, a)});
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 projected = p - n.dot(p - a) * n;
  const bool inside = (b - a).cross(projected - a).dot(n) >= 0 && (c - b).cross(projected - b).dot(n) >= 0 &&
                      (a - c).cross(projected - c).dot(n) >= 0;
  if (inside) best = std::min(best, std::abs(n.dot(p - a)));
  return best;
}

TEST(SphereResampling, AUnitSphereSurfaceReproducesTheIcosphereVertices) {
  const TriangleMesh surface = makeIcosphere(5);  // contains the level-3 vertices first
  const TriangleMesh sampling = makeIcosphere(3);
  const SphereResamplingResult result = resampleOnSphere(surface, surface.vertices, sampling);
  ASSERT_EQ(result.remesh.vertexCount(), sampling.vertexCount());
  EXPECT_EQ(result.remesh.triangles, sampling.triangles);
  EXPECT_EQ(result.fallbackPoints, 0);
  for (int i = 0; i < sampling.vertexCount(); ++i) EXPECT_LE((result.remesh.vertices[i] - sampling.vertices[i]).norm(), 1e-14);
}

TEST(SphereResampling, OnARotatedSphereMeshEverySampleIsOnTheRayOfItsIcosphereVertex) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.77, Vec3(1, -2, 0.4).normalized()).toRotationMatrix();
  TriangleMesh surface = makeIcosphere(4);
  for (Vec3& v : surface.vertices) v = r * v;
  const TriangleMesh sampling = makeIcosphere(5);
  const SphereResamplingResult result = resampleOnSphere(surface, surface.vertices, sampling);
  EXPECT_EQ(result.fallbackPoints, 0);
  for (int i = 0; i < sampling.vertexCount(); ++i) {
    EXPECT_LE((result.remesh.vertices[i].normalized() - sampling.vertices[i]).norm(), 1e-13);
    EXPECT_LE(result.remesh.vertices[i].norm(), 1.0 + 1e-15);
  }
}

TEST(SphereResampling, EveryRemeshVertexLiesOnTheSpecimenSurface) {
  // A bumpy ellipsoid parameterized by a deformed sphere (an LDDMM flow of the icosphere).
  const TriangleMesh sphere = makeIcosphere(3);
  TriangleMesh surface = sphere;
  for (Vec3& v : surface.vertices) v = Vec3(2.0 * v.x(), v.y(), 0.6 * v.z()) * (1.0 + 0.2 * std::sin(3 * v.x()) * v.y());
  const std::vector<Vec3> sources = {Vec3::UnitZ(), Vec3::UnitX(), Vec3(0, 1, 0), Vec3(-1, -1, -1).normalized()};
  const std::vector<Vec3> targets = {Vec3(0.2, 0, 1).normalized(), Vec3(1, 0.3, 0.1).normalized(), Vec3(-0.1, 1, 0.2).normalized(),
                                     Vec3(-1, -0.7, -1.2).normalized()};
  const SphereLddmmResult lddmm = shootSphereLandmarks(sources, targets);
  std::vector<Vec3> mapped = sphere.vertices;
  flowOnSphere(lddmm.flow, mapped);
  const TriangleMesh sampling = makeIcosphere(4);
  const SphereResamplingResult result = resampleOnSphere(surface, mapped, sampling);
  EXPECT_EQ(result.fallbackPoints, 0);
  for (int i = 0; i < sampling.vertexCount(); ++i) {
    const Vec3& p = result.remesh.vertices[i];
    double nearest = 1e300;
    for (const Triangle& t : surface.triangles)
      nearest = std::min(nearest, pointTriangleDistance(p, surface.vertices[t[0]], surface.vertices[t[1]], surface.vertices[t[2]]));
    ASSERT_LE(nearest, 1e-12) << "remesh vertex " << i;
    // The reported location maps back to the sampling direction on h(M).
    const SphereLocation& l = result.locations[i];
    const Triangle& t = surface.triangles[l.triangle];
    const Vec3 onSphere = l.barycentric[0] * mapped[t[0]] + l.barycentric[1] * mapped[t[1]] + l.barycentric[2] * mapped[t[2]];
    ASSERT_LE((onSphere.normalized() - sampling.vertices[i]).norm(), 1e-12);
  }
}

TEST(SpherePointLocator, FindsEveryVertexAndEdgePointAndHandlesInwardOrientation) {
  TriangleMesh mesh = makeIcosphere(3);
  for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);  // inward
  const SpherePointLocator locator(mesh.vertices, mesh.triangles);
  EXPECT_EQ(locator.skippedTriangles(), 0);
  for (const Triangle& t : mesh.triangles) {
    for (int corner = 0; corner < 3; ++corner) {
      const Vec3& a = mesh.vertices[t[corner]];
      const Vec3& b = mesh.vertices[t[(corner + 1) % 3]];
      for (const Vec3& q : {a, Vec3((a + b).normalized())}) {
        const SphereLocation l = locator.locate(q);
        ASSERT_GE(l.triangle, 0);
        EXPECT_FALSE(l.fallback);
        const Triangle& f = mesh.triangles[l.triangle];
        const Vec3 p = l.barycentric[0] * mesh.vertices[f[0]] + l.barycentric[1] * mesh.vertices[f[1]] +
                       l.barycentric[2] * mesh.vertices[f[2]];
        EXPECT_LE((p.normalized() - q).norm(), 1e-14);
        EXPECT_GE(l.barycentric.minCoeff(), 0.0);
      }
    }
  }
}

TEST(SpherePointLocator, APointInAHoleIsAnErrorNotASilentGuess) {
  TriangleMesh mesh = makeIcosphere(2);
  const Triangle removed = mesh.triangles[17];
  mesh.triangles.erase(mesh.triangles.begin() + 17);
  const SpherePointLocator locator(mesh.vertices, mesh.triangles);
  const Vec3 centre = (mesh.vertices[removed[0]] + mesh.vertices[removed[1]] + mesh.vertices[removed[2]]).normalized();
  EXPECT_THROW(locator.locate(centre), NumericalError);
  // A point on the hole's rim is still inside a neighbour.
  EXPECT_FALSE(locator.locate(mesh.vertices[removed[0]]).fallback);
}

}  // namespace
}  // namespace ms
