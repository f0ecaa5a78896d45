// Icosphere: counts, nesting, unit sphere, outward orientation, closed genus 0, edge uniformity.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"

namespace {

using ms::TriangleMesh;
using ms::Vec3;

std::map<std::pair<int, int>, int> directedEdgeCounts(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> counts;
  for (const ms::Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++counts[{t[k], t[(k + 1) % 3]}];
  return counts;
}

TEST(Icosphere, CountsFollowTheClosedForm) {
  for (int level = 0; level <= 6; ++level) {
    const TriangleMesh mesh = ms::makeIcosphere(level);
    const long expected = 10L * (1L << (2 * level)) + 2;
    EXPECT_EQ(mesh.vertexCount(), expected) << "level " << level;
    EXPECT_EQ(ms::icosphereVertexCount(level), expected);
    EXPECT_EQ(mesh.triangleCount(), 20L * (1L << (2 * level)));
    EXPECT_EQ(ms::icosphereTriangleCount(level), mesh.triangleCount());
  }
  EXPECT_EQ(ms::icosphereVertexCount(7), 163842);
  EXPECT_EQ(ms::icosphereVertexCount(8), 655362);
  for (int level = 0; level <= ms::kMaxIcosphereLevel; ++level)
    EXPECT_EQ(ms::icosphereLevelOfVertexCount(ms::icosphereVertexCount(level)), level);
  EXPECT_THROW(ms::icosphereLevelOfVertexCount(163841), ms::InvalidInputError);
}

TEST(Icosphere, RejectsLevelsOutsideTheRange) {
  EXPECT_THROW(ms::makeIcosphere(-1), ms::InvalidInputError);
  EXPECT_THROW(ms::makeIcosphere(9), ms::InvalidInputError);
  EXPECT_THROW(ms::icosphereVertexCount(9), ms::InvalidInputError);
}

TEST(Icosphere, CanonicalOrientation) {
  const TriangleMesh mesh = ms::makeIcosphere(0);
  EXPECT_NEAR((mesh.vertices[0] - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((mesh.vertices[11] - Vec3(0, 0, -1)).norm(), 0.0, 1e-15);
  EXPECT_GT(mesh.vertices[1].x(), 0.0);
  EXPECT_NEAR(mesh.vertices[1].y(), 0.0, 1e-15);
  EXPECT_NEAR(mesh.vertices[1].z(), 1.0 / std::sqrt(5.0), 1e-15);
  // Upper ring at +1/sqrt(5), lower ring at -1/sqrt(5), lower ring rotated by 36 degrees.
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(mesh.vertices[1 + k].z(), 1.0 / std::sqrt(5.0), 1e-15);
    EXPECT_NEAR(mesh.vertices[6 + k].z(), -1.0 / std::sqrt(5.0), 1e-15);
    const double upper = std::atan2(mesh.vertices[1 + k].y(), mesh.vertices[1 + k].x());
    const double lower = std::atan2(mesh.vertices[6 + k].y(), mesh.vertices[6 + k].x());
    EXPECT_NEAR(std::remainder(lower - upper, 2 * M_PI), M_PI / 5, 1e-12);
  }
}

TEST(Icosphere, LevelsAreNestedAndNumberedDeterministically) {
  TriangleMesh coarse = ms::makeIcosphere(0);
  for (int level = 1; level <= 5; ++level) {
    const TriangleMesh fine = ms::makeIcosphere(level);
    for (int v = 0; v < coarse.vertexCount(); ++v)
      ASSERT_EQ(fine.vertices[v], coarse.vertices[v]) << "level " << level << " vertex " << v;
    // Face f of the coarse level becomes faces 4f..4f+3 with its corners in the documented slots.
    for (int f = 0; f < coarse.triangleCount(); ++f) {
      const ms::Triangle& parent = coarse.triangles[f];
      EXPECT_EQ(fine.triangles[4 * f][0], parent[0]);
      EXPECT_EQ(fine.triangles[4 * f + 1][1], parent[1]);
      EXPECT_EQ(fine.triangles[4 * f + 2][2], parent[2]);
      // The midpoint of corner 0 and 1 is their normalized sum.
      const Vec3 expected = (coarse.vertices[parent[0]] + coarse.vertices[parent[1]]).normalized();
      EXPECT_EQ(fine.vertices[fine.triangles[4 * f][1]], expected);
    }
    // New vertices are numbered in order of first use: coarse faces in order, edges ab, bc, ca.
    int nextNew = coarse.vertexCount();
    for (int f = 0; f < coarse.triangleCount(); ++f) {
      const int midpoints[3] = {fine.triangles[4 * f][1], fine.triangles[4 * f + 1][2], fine.triangles[4 * f][2]};
      for (int m : midpoints)
        if (m >= nextNew) {
          ASSERT_EQ(m, nextNew);
          ++nextNew;
        }
    }
    EXPECT_EQ(nextNew, fine.vertexCount());
    coarse = fine;
  }
  const TriangleMesh again = ms::makeIcosphere(5);
  EXPECT_EQ(again.vertices, coarse.vertices);
  EXPECT_EQ(again.triangles, coarse.triangles);
}

TEST(Icosphere, VerticesOnTheUnitSphereAndTrianglesOutward) {
  const TriangleMesh mesh = ms::makeIcosphere(6);
  for (const Vec3& v : mesh.vertices) ASSERT_NEAR(v.norm(), 1.0, 1e-14);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const ms::Triangle& tri = mesh.triangles[t];
    const Vec3 centroid = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    const Vec3& a = mesh.vertices[tri[0]];
    const Vec3 normal = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
    ASSERT_GT(normal.dot(centroid), 0.0) << "triangle " << t;
  }
  // Independent volume: sum of tetrahedra to the origin (inside the sphere).
  double volume = 0.0;
  for (const ms::Triangle& tri : mesh.triangles)
    volume += mesh.vertices[tri[0]].dot(Vec3(mesh.vertices[tri[1]]).cross(Vec3(mesh.vertices[tri[2]]))) / 6.0;
  EXPECT_NEAR(ms::signedVolume(mesh), volume, 1e-12);
  EXPECT_GT(ms::signedVolume(mesh), 0.0);
  // The inscribed polyhedron's volume approaches 4/3 pi from below.
  EXPECT_LT(ms::signedVolume(mesh), 4.0 / 3.0 * M_PI);
  EXPECT_GT(ms::signedVolume(mesh), 0.999 * 4.0 / 3.0 * M_PI);
}

TEST(Icosphere, ClosedOrientedManifoldOfGenusZero) {
  for (int level : {0, 1, 3, 5}) {
    const TriangleMesh mesh = ms::makeIcosphere(level);
    const auto directed = directedEdgeCounts(mesh);
    std::set<std::pair<int, int>> undirected;
    for (const auto& [edge, count] : directed) {
      ASSERT_EQ(count, 1) << "directed edge used twice: inconsistent orientation";
      ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << "boundary edge";
      undirected.insert({std::min(edge.first, edge.second), std::max(edge.first, edge.second)});
    }
    const long euler = mesh.vertexCount() - static_cast<long>(undirected.size()) + mesh.triangleCount();
    EXPECT_EQ(euler, 2) << "level " << level;
    std::vector<int> valence(mesh.vertexCount(), 0);
    for (const auto& edge : undirected) ++valence[edge.first], ++valence[edge.second];
    for (int v = 0; v < mesh.vertexCount(); ++v) ASSERT_EQ(valence[v], v < 12 ? 5 : 6);
  }
}

TEST(Icosphere, EdgeLengthsAreNearlyUniform) {
  const TriangleMesh mesh = ms::makeIcosphere(5);
  double shortest = 1e9, longest = 0.0;
  for (const ms::Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const double length = (mesh.vertices[t[k]] - mesh.vertices[t[(k + 1) % 3]]).norm();
      shortest = std::min(shortest, length);
      longest = std::max(longest, length);
    }
  // Projected midpoint subdivision keeps the edge-length ratio bounded (about 1.2 at high levels).
  EXPECT_LT(longest / shortest, 1.3);
}

}  // namespace

namespace {

// coarserSubdivisionTriangles undoes a subdivision exactly (level 7 to 6 and on to 0), and refuses
// triangles that are no subdivision in this numbering: reordered faces, one child turned, a count
// that is no multiple of 4, a coarse face with a repeated corner.
TEST(Icosphere, CoarserSubdivisionTrianglesAreTheLevelBelow) {
  std::vector<ms::Triangle> triangles = ms::makeIcosphere(7).triangles;
  for (int level = 6; level >= 0; --level) {
    const auto coarse = ms::coarserSubdivisionTriangles(triangles);
    ASSERT_TRUE(coarse) << "level " << level;
    EXPECT_EQ(*coarse, ms::makeIcosphere(level).triangles) << "level " << level;
    triangles = *coarse;
  }
  EXPECT_FALSE(ms::coarserSubdivisionTriangles(triangles)) << "the icosahedron is no subdivision";
  EXPECT_FALSE(ms::coarserSubdivisionTriangles({}));

  const std::vector<ms::Triangle> level3 = ms::makeIcosphere(3).triangles;
  std::vector<ms::Triangle> reordered = level3;
  std::swap(reordered[5], reordered[6]);
  EXPECT_FALSE(ms::coarserSubdivisionTriangles(reordered));
  std::vector<ms::Triangle> turned = level3;
  std::rotate(turned[7].begin(), turned[7].begin() + 1, turned[7].end());  // the same face, another first corner
  EXPECT_FALSE(ms::coarserSubdivisionTriangles(turned));
  std::vector<ms::Triangle> shorter(level3.begin(), level3.end() - 1);
  EXPECT_FALSE(ms::coarserSubdivisionTriangles(shorter));
  // Four children of a face whose corners a and b coincide.
  const std::vector<ms::Triangle> degenerate = {{0, 3, 4}, {3, 0, 5}, {4, 5, 2}, {3, 5, 4}};
  EXPECT_FALSE(ms::coarserSubdivisionTriangles(degenerate));
  const std::vector<ms::Triangle> valid = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}, {3, 5, 4}};
  ASSERT_TRUE(ms::coarserSubdivisionTriangles(valid));
  EXPECT_EQ(*ms::coarserSubdivisionTriangles(valid), (std::vector<ms::Triangle>{{0, 1, 2}}));
}

}  // namespace
