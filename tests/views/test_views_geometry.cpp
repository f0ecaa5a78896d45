// Geometry of the views, without rendering: the grid lines are the θ/φ circles of the sphere, the
// meridians end at the poles, the seam split leaves no triangle spanning the image, the camera-fixed
// coordinates agree with the exact ones, the LOD edges are the coarse icosphere's edges.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"
#include "viz/views/sphere_texture_mapping.h"
#include "viz/views/spherical_grid.h"
#include "viz/views/view_pose.h"

namespace {

using ms::Vec3;
using namespace ms::viz;
constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d someRotation() {
  return (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(-0.3, Vec3::UnitX())).toRotationMatrix();
}

TEST(SphericalGrid, LinesOfTheUnitSphereAreItsThetaAndPhiCircles) {
  const ms::TriangleMesh sphere = ms::makeIcosphere(4);
  SphericalGridOptions options;
  options.spacingDegrees = 30.0;
  options.frame = someRotation();
  const SurfacePolylines grid = extractSphericalGrid(sphere.triangles, sphere.vertices, options);
  // 5 parallels (30..150°) closed, 12 meridians (0..330°) open, each one polyline.
  int thetaLines = 0, phiLines = 0;
  for (std::size_t i = 0; i < grid.polylines.size(); ++i) {
    const auto& line = grid.polylines[i];
    const std::vector<Vec3> normals = ms::vertexNormals(sphere);
    const std::vector<Vec3> points = evaluatePolylinePoints(grid, sphere.triangles, sphere.vertices, normals, 0.0);
    const double value = grid.lineValueDegrees[i] * kPi / 180.0;
    for (int p : line) {
      const GridCoordinates c = gridCoordinates(options.frame, points[p]);
      if (grid.family[i] == GridFamilies::Theta) {
        EXPECT_NEAR(c.theta, value, 1e-9);
      } else if (std::sin(c.theta) > 1e-6) {  // the meridian's last point is the pole
        EXPECT_NEAR(std::remainder(c.phi - value, 2 * kPi), 0.0, 1e-9);
      }
    }
    if (grid.family[i] == GridFamilies::Theta) {
      ++thetaLines;
      EXPECT_EQ(line.front(), line.back()) << "a parallel is a closed loop";
    } else {
      ++phiLines;
      EXPECT_NE(line.front(), line.back());
      // Both ends at the poles: |θ| of the end points near 0 and π (on the chord, inside the sphere).
      const GridCoordinates a = gridCoordinates(options.frame, points[line.front()]);
      const GridCoordinates b = gridCoordinates(options.frame, points[line.back()]);
      EXPECT_NEAR(std::min(a.theta, b.theta), 0.0, 1e-9);
      EXPECT_NEAR(std::max(a.theta, b.theta), kPi, 1e-9);
    }
  }
  EXPECT_EQ(thetaLines, 5);
  EXPECT_EQ(phiLines, 12);
}

TEST(SphericalGrid, MeridianAcrossTheSeamIsOneLine) {
  const ms::TriangleMesh sphere = ms::makeIcosphere(3);
  SphericalGridOptions options;
  options.families = GridFamilies::Phi;
  options.spacingDegrees = 90.0;
  const SurfacePolylines grid = extractSphericalGrid(sphere.triangles, sphere.vertices, options);
  ASSERT_EQ(grid.polylines.size(), 4u);  // φ = 0 (the seam itself), 90, 180, 270
  EXPECT_EQ(grid.lineValueDegrees[0], 0.0);
}

TEST(SphericalGrid, FollowsTheSurfaceThroughAMorph) {
  const ms::TriangleMesh sphere = ms::makeIcosphere(3);
  const SurfacePolylines grid = extractSphericalGrid(sphere.triangles, sphere.vertices);
  std::vector<Vec3> scaled = sphere.vertices;
  for (Vec3& v : scaled) v = Vec3(2.0 * v.x(), v.y(), 0.5 * v.z());
  const std::vector<Vec3> normals(scaled.size(), Vec3::Zero());
  const std::vector<Vec3> before = evaluatePolylinePoints(grid, sphere.triangles, sphere.vertices, normals, 0.0);
  const std::vector<Vec3> after = evaluatePolylinePoints(grid, sphere.triangles, scaled, normals, 0.0);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_NEAR((after[i] - Vec3(2.0 * before[i].x(), before[i].y(), 0.5 * before[i].z())).norm(), 0.0, 1e-12);
  }
}

TEST(SphericalGrid, RejectsBadSpacing) {
  const ms::TriangleMesh sphere = ms::makeIcosphere(1);
  SphericalGridOptions options;
  options.spacingDegrees = 0.0;
  EXPECT_THROW(extractSphericalGrid(sphere.triangles, sphere.vertices, options), ms::InvalidInputError);
}

TEST(LevelOfDetail, CoarseEdgesAreTheCoarseIcosphereEdgesAsFinePaths) {
  const ms::TriangleMesh fine = ms::makeIcosphere(5);
  const ms::TriangleMesh coarse = ms::makeIcosphere(2);
  const auto paths = icosphereCoarseEdges(fine.triangles, 2);
  std::set<std::pair<int, int>> coarseEdges, fineEdges, found;
  for (const ms::Triangle& t : coarse.triangles) {
    for (int i = 0; i < 3; ++i) coarseEdges.insert(std::minmax(t[i], t[(i + 1) % 3]));
  }
  for (const ms::Triangle& t : fine.triangles) {
    for (int i = 0; i < 3; ++i) fineEdges.insert(std::minmax(t[i], t[(i + 1) % 3]));
  }
  ASSERT_EQ(paths.size(), coarseEdges.size());
  for (const auto& path : paths) {
    ASSERT_EQ(path.size(), 9u);  // 2^(5-2) fine edges
    found.insert(std::minmax(path.front(), path.back()));
    for (std::size_t k = 0; k + 1 < path.size(); ++k) EXPECT_TRUE(fineEdges.count(std::minmax(path[k], path[k + 1])));
    // The fine path follows the coarse edge's great circle.
    const Vec3 n = fine.vertices[path.front()].cross(fine.vertices[path.back()]).normalized();
    for (int v : path) EXPECT_NEAR(n.dot(fine.vertices[v]), 0.0, 1e-9);
  }
  EXPECT_EQ(found, coarseEdges);
  EXPECT_THROW(icosphereCoarseEdges(fine.triangles, 5), ms::InvalidInputError);
}

TEST(SeamSplit, NoTriangleSpansTheImageAndPositionsFollow) {
  const ms::TriangleMesh sphere = ms::makeIcosphere(4);
  const SeamSplitSurface split = splitAtSeam(sphere.triangles, sphere.vertices, someRotation());
  EXPECT_GT(split.splitVertexCount(), sphere.vertexCount());
  for (const ms::Triangle& t : split.triangles) {
    double lo = 9, hi = -9, minSine = 1;
    for (int c : t) {
      lo = std::min(lo, split.uv[c].x());
      hi = std::max(hi, split.uv[c].x());
      minSine = std::min(minSine, std::sin(kPi * split.uv[c].y()));
    }
    if (minSine > 0.1) {  // never across the seam (the pole's own triangle excepted)
      EXPECT_LE(hi - lo, 0.5);
    }
    if (minSine > 0.3) {
      EXPECT_LT(hi - lo, 0.05);  // away from the poles: a few degrees wide
    }
  }
  for (int k = 0; k < split.splitVertexCount(); ++k) {
    const GridCoordinates c = gridCoordinates(someRotation(), sphere.vertices[split.sourceVertex[k]]);
    EXPECT_NEAR(std::remainder(split.uv[k].x() - c.phi / (2 * kPi), 1.0), 0.0, 1e-12);
    EXPECT_NEAR(split.uv[k].y(), c.theta / kPi, 1e-12);
  }
}

TEST(CameraFixed, CoordinatesMatchTheExactOnesWithoutSeamBand) {
  const ms::TriangleMesh sphere = ms::makeIcosphere(4);
  const CameraFixedTextureCoordinates mapping(sphere.triangles, sphere.vertices);
  std::vector<ms::Vec2> uv;
  const Eigen::Matrix3d frame = someRotation();
  mapping.update(frame, uv);
  ASSERT_EQ(uv.size(), 3 * sphere.triangles.size());
  for (std::size_t f = 0; f < sphere.triangles.size(); ++f) {
    double lo = 9, hi = -9, minSine = 1;
    for (int i = 0; i < 3; ++i) {
      minSine = std::min(minSine, std::sin(kPi * uv[3 * f + i].y()));
      const GridCoordinates c = gridCoordinates(frame, sphere.vertices[sphere.triangles[f][i]]);
      lo = std::min(lo, uv[3 * f + i].x());
      hi = std::max(hi, uv[3 * f + i].x());
      EXPECT_NEAR(uv[3 * f + i].y(), c.theta / kPi, 1e-5);
      EXPECT_NEAR(std::remainder(uv[3 * f + i].x() - c.phi / (2 * kPi), 1.0), 0.0, 1e-5);
    }
    if (minSine > 0.1) {
      EXPECT_LE(hi - lo, 0.5);
    }
    if (minSine > 0.3) {
      EXPECT_LT(hi - lo, 0.05);
    }
  }
}

TEST(Pose, SymmetricEllipsoidGoesToTheCanonicalAxes) {
  // An ellipsoid 3 x 2 x 1 turned by R, with midplane landmarks in its symmetry plane (y = 0 before R).
  const Eigen::Matrix3d r = someRotation();
  ms::TriangleMesh e = ms::makeIcosphere(3);
  for (Vec3& v : e.vertices) v = r * Vec3(3 * v.x(), 2 * v.y(), v.z()) + Vec3(5, 6, 7);
  std::vector<ms::LabelledPoint> landmarks{{"front", r * Vec3(3, 0, 0) + Vec3(5, 6, 7)},
                                           {"back", r * Vec3(-3, 0, 0) + Vec3(5, 6, 7)},
                                           {"top", r * Vec3(0, 0, 1) + Vec3(5, 6, 7)}};
  PoseOptions options;
  options.midplaneLandmarks = {"front", "back", "top"};
  options.anteriorLandmark = "front";
  options.superiorLandmark = "top";
  const Pose pose = canonicalPose(e.vertices, landmarks, options);
  EXPECT_NEAR((pose.apply(landmarks[0].position) - Vec3(3, 0, 0)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((pose.apply(landmarks[2].position) - Vec3(0, 0, 1)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(pose.rotation.determinant(), 1.0, 1e-12);
  // The sphere image of the icosphere is carried by R: sphereToSurface recovers it.
  const ms::TriangleMesh sphere = ms::makeIcosphere(3);
  EXPECT_NEAR((sphereToSurfaceRotation(sphere.vertices, e.vertices) - r).norm(), 0.0, 0.05);
}

}  // namespace
