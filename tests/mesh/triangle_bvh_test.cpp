// The closest-point tree against brute force over all triangles: the same triangle (lowest index
// among exact ties), the same barycentric weights, point and squared distance, bit for bit, with and
// without hints, on random meshes and on queries built to tie (shared vertices and edges, mirror
// images, duplicated triangles).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/common/errors.h"
#include "core/mesh/closest_point_on_triangle.h"
#include "core/mesh/icosphere.h"
#include "core/mesh/ray_triangle.h"
#include "core/mesh/triangle_bvh.h"

namespace {

using ms::Triangle;
using ms::TriangleBvh;
using ms::TriangleHit;
using ms::TriangleMesh;
using ms::Vec3;

// Small deterministic generator (splitmix64).
struct TestRandom {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  Vec3 vector(double scale) { return Vec3(uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)); }
};

// Every triangle in index order; a later triangle replaces the best only when strictly nearer, so
// the lowest index wins every exact tie. Also counts the triangles at the minimum distance.
struct BruteForce {
  TriangleHit hit;
  int tiedTriangles = 0;
};
BruteForce bruteForce(const TriangleMesh& mesh, const Vec3& q) {
  BruteForce result;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Triangle& tri = mesh.triangles[static_cast<std::size_t>(t)];
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
    const Vec3& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
    const Vec3& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
    const Eigen::Vector3d w = ms::closestPointOnTriangle(q, a, b, c);
    const Vec3 p = w[0] * a + w[1] * b + w[2] * c;
    const double d2 = (p - q).squaredNorm();
    if (d2 < result.hit.squaredDistance) {
      result.hit = TriangleHit{t, w, p, d2};
      result.tiedTriangles = 1;
    } else if (d2 == result.hit.squaredDistance) {
      ++result.tiedTriangles;
    }
  }
  return result;
}

// Asserts the tree's answer equals brute force exactly, for no hint, a random hint and a bad hint;
// returns the number of triangles tied at the minimum.
int expectMatchesBruteForce(const TriangleMesh& mesh, const TriangleBvh& tree, const Vec3& q, TestRandom& random,
                            const std::string& what) {
  const BruteForce expected = bruteForce(mesh, q);
  const int hints[] = {-1, random.below(mesh.triangleCount()), expected.hit.triangle, mesh.triangleCount() + 3};
  for (int hint : hints) {
    const TriangleHit found = tree.closest(q, hint);
    EXPECT_EQ(found.triangle, expected.hit.triangle) << what << ", hint " << hint;
    EXPECT_EQ(found.barycentric, expected.hit.barycentric) << what << ", hint " << hint;
    EXPECT_EQ(found.point, expected.hit.point) << what << ", hint " << hint;
    EXPECT_EQ(found.squaredDistance, expected.hit.squaredDistance) << what << ", hint " << hint;
    EXPECT_EQ(tree.squaredDistance(q, hint), expected.hit.squaredDistance) << what << ", hint " << hint;
  }
  return expected.tiedTriangles;
}

// The triangles in a random order, so that low indices are not spatially clustered.
void shuffleTriangles(TriangleMesh& mesh, TestRandom& random) {
  for (int i = mesh.triangleCount() - 1; i > 0; --i) std::swap(mesh.triangles[i], mesh.triangles[random.below(i + 1)]);
}

TEST(TriangleBvh, MatchesBruteForceOnRandomlyDeformedSpheres) {
  TestRandom random{11};
  for (int mesh_index = 0; mesh_index < 3; ++mesh_index) {
    TriangleMesh mesh = ms::makeIcosphere(3);
    const Vec3 scale(random.uniform(0.5, 3.0), random.uniform(0.5, 3.0), random.uniform(0.5, 3.0));
    for (Vec3& v : mesh.vertices) v = v.cwiseProduct(scale) + random.vector(0.05) + Vec3(0.3 * v.x() * v.x(), 0, 0);
    shuffleTriangles(mesh, random);
    const TriangleBvh tree(mesh);
    ASSERT_EQ(tree.triangleCount(), mesh.triangleCount());
    for (int q = 0; q < 150; ++q) {
      const Vec3 query = random.vector(q < 75 ? 1.5 : 6.0);
      expectMatchesBruteForce(mesh, tree, query, random, "mesh " + std::to_string(mesh_index) + " query " + std::to_string(q));
    }
  }
}

// A tree large enough to be built by two threads answers as brute force does, and as the one-thread
// tree does, closest points and ray hits alike.
TEST(TriangleBvh, ABuildOnTwoThreadsAnswersAsBruteForceAndAsOneThread) {
  TestRandom random{31};
  TriangleMesh mesh = ms::makeIcosphere(7);  // 327,680 triangles: above the two-thread threshold
  for (Vec3& v : mesh.vertices) v = v.cwiseProduct(Vec3(1.6, 0.9, 1.2)) + random.vector(0.002);
  shuffleTriangles(mesh, random);
  const TriangleBvh one(mesh, 1);
  const TriangleBvh two(mesh, 2);
  ASSERT_EQ(two.triangleCount(), mesh.triangleCount());
  for (int q = 0; q < 20; ++q)
    expectMatchesBruteForce(mesh, two, random.vector(q < 10 ? 1.5 : 4.0), random, "query " + std::to_string(q));
  for (int q = 0; q < 2000; ++q) {
    const Vec3 query = random.vector(q % 2 == 0 ? 1.8 : 0.6);
    const TriangleHit a = one.closest(query);
    const TriangleHit b = two.closest(query);
    ASSERT_EQ(a.triangle, b.triangle) << q;
    ASSERT_EQ(a.barycentric, b.barycentric) << q;
    ASSERT_EQ(a.squaredDistance, b.squaredDistance) << q;
    const Vec3 direction = random.vector(0.5) - query;
    const auto hitOne = one.firstHit(query, direction);
    const auto hitTwo = two.firstHit(query, direction);
    ASSERT_EQ(hitOne.has_value(), hitTwo.has_value()) << q;
    if (hitOne) {
      ASSERT_EQ(hitOne->triangle, hitTwo->triangle) << q;
      ASSERT_EQ(hitOne->barycentric, hitTwo->barycentric) << q;
    }
  }
}

TEST(TriangleBvh, MatchesBruteForceOnRandomTriangleSoupsWithDegenerateTriangles) {
  TestRandom random{5};
  TriangleMesh soup;
  for (int t = 0; t < 400; ++t) {
    const Vec3 centre = random.vector(2.0);
    const double size = random.uniform(0.01, 0.8);
    const int first = soup.vertexCount();
    soup.vertices.push_back(centre + random.vector(size));
    soup.vertices.push_back(centre + random.vector(size));
    if (t % 17 == 0) soup.vertices.push_back(0.5 * (soup.vertices[first] + soup.vertices[first + 1]));  // collinear
    else soup.vertices.push_back(centre + random.vector(size));
    soup.triangles.push_back(t % 23 == 0 ? Triangle{first, first, first + 2} : Triangle{first, first + 1, first + 2});
  }
  const TriangleBvh tree(soup);
  for (int q = 0; q < 300; ++q)
    expectMatchesBruteForce(soup, tree, random.vector(q < 200 ? 2.5 : 8.0), random, "query " + std::to_string(q));
}

// A flat grid of unit squares with dyadic coordinates: the distances of queries above vertices and
// edges are computed exactly, so the triangles around them tie exactly and the lowest index must win.
TEST(TriangleBvh, ExactTiesOnAGridGoToTheLowestTriangleIndex) {
  constexpr int kCells = 12;
  TriangleMesh grid;
  for (int j = 0; j <= kCells; ++j)
    for (int i = 0; i <= kCells; ++i) grid.vertices.emplace_back(i, j, 0.0);
  const auto vertex = [](int i, int j) { return j * (kCells + 1) + i; };
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      grid.triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      grid.triangles.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  TestRandom random{3};
  shuffleTriangles(grid, random);
  const TriangleBvh tree(grid);
  int tiedQueries = 0;
  for (int q = 0; q < 400; ++q) {
    const int i = random.below(kCells + 1), j = random.below(kCells + 1);
    const double height = q % 4 == 0 ? 0.0 : 0.25 * random.below(8);
    Vec3 query(i, j, height);                                        // above (or on) a vertex
    if (q % 3 == 1) query.x() = std::min(i, kCells - 1) + 0.5;       // above a horizontal edge
    if (q % 3 == 2) {  // above a diagonal
      query.x() = std::min(i, kCells - 1) + 0.25;
      query.y() = std::min(j, kCells - 1) + 0.25;
    }
    if (q % 5 == 0) query.x() -= 3.0;                                // beyond the border: ties along the border
    if (expectMatchesBruteForce(grid, tree, query, random, "grid query " + std::to_string(q)) > 1) ++tiedQueries;
  }
  EXPECT_GT(tiedQueries, 300);  // the test really exercises ties
}

// Every triangle twice (the copy at a random later index) plus a mirror image: every query ties.
TEST(TriangleBvh, DuplicatedAndMirroredTrianglesTieAndTheLowestIndexWins) {
  TestRandom random{8};
  TriangleMesh mesh = ms::makeIcosphere(2);
  for (Vec3& v : mesh.vertices) v = Vec3(2.0 * v.x(), v.y(), 0.5 * v.z());
  const int n = mesh.triangleCount();
  for (int t = 0; t < n; ++t) mesh.triangles.push_back(mesh.triangles[static_cast<std::size_t>(t)]);
  shuffleTriangles(mesh, random);
  const TriangleBvh tree(mesh);
  for (int q = 0; q < 150; ++q) {
    const int ties = expectMatchesBruteForce(mesh, tree, random.vector(3.0), random, "query " + std::to_string(q));
    EXPECT_GE(ties, 2) << "query " << q;
  }
  // Two triangles mirrored in the plane x = 0 (dyadic coordinates): queries on the plane tie exactly.
  TriangleMesh pair;
  pair.vertices = {Vec3(1, 0, 0), Vec3(2, 1, 0), Vec3(1.5, 0, 1), Vec3(-1, 0, 0), Vec3(-2, 1, 0), Vec3(-1.5, 0, 1)};
  pair.triangles = {{3, 4, 5}, {0, 1, 2}};
  const TriangleBvh pairTree(pair);
  for (int q = 0; q < 50; ++q) {
    const Vec3 query(0.0, 0.25 * random.below(12) - 1.0, 0.25 * random.below(12) - 1.0);
    EXPECT_EQ(expectMatchesBruteForce(pair, pairTree, query, random, "pair query " + std::to_string(q)), 2);
  }
}

// Queries exactly at vertices (distance 0 on every incident triangle) and on shared edges.
TEST(TriangleBvh, QueriesOnVerticesAndSharedEdgesMatchBruteForce) {
  TestRandom random{21};
  TriangleMesh mesh = ms::makeIcosphere(3);
  for (Vec3& v : mesh.vertices) v = Vec3(3.0 * v.x(), 2.0 * v.y(), v.z());
  shuffleTriangles(mesh, random);
  const TriangleBvh tree(mesh);
  int tiedVertices = 0;
  for (int v = 0; v < mesh.vertexCount(); v += 7) {
    if (expectMatchesBruteForce(mesh, tree, mesh.vertices[static_cast<std::size_t>(v)], random,
                                "vertex " + std::to_string(v)) >= 5)
      ++tiedVertices;
  }
  EXPECT_EQ(tiedVertices, (mesh.vertexCount() + 6) / 7);  // 5 or 6 triangles meet at every vertex
  for (int t = 0; t < mesh.triangleCount(); t += 5) {
    const Triangle& tri = mesh.triangles[static_cast<std::size_t>(t)];
    const double s = random.uniform(0.0, 1.0);
    const Vec3 onEdge = (1.0 - s) * mesh.vertices[static_cast<std::size_t>(tri[0])] + s * mesh.vertices[static_cast<std::size_t>(tri[1])];
    expectMatchesBruteForce(mesh, tree, onEdge, random, "edge of triangle " + std::to_string(t));
  }
}

TEST(TriangleBvh, PointsOnTheSurfaceHaveZeroDistanceAndAreNotSnapped) {
  const TriangleMesh mesh = ms::makeIcosphere(3);
  const TriangleBvh tree(mesh);
  for (int t = 0; t < mesh.triangleCount(); t += 17) {
    const Triangle& tri = mesh.triangles[static_cast<std::size_t>(t)];
    const Eigen::Vector3d inside(0.2, 0.3, 0.5);
    const Vec3 p = inside[0] * mesh.vertices[tri[0]] + inside[1] * mesh.vertices[tri[1]] + inside[2] * mesh.vertices[tri[2]];
    const TriangleHit hit = tree.closest(p);
    EXPECT_EQ(hit.triangle, t);
    EXPECT_NEAR((hit.barycentric - inside).norm(), 0.0, 1e-9);
    EXPECT_LT(hit.distance(), 1e-14);
  }
}

TEST(TriangleBvh, RejectsBadSurfacesAndQueriesNamingTheTriangle) {
  EXPECT_THROW(TriangleBvh(TriangleMesh{}), ms::InvalidInputError);
  TriangleMesh broken;
  broken.vertices = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  broken.triangles = {{0, 1, 2}, {0, 1, 3}};
  try {
    const TriangleBvh tree(broken);
    FAIL() << "expected InvalidInputError";
  } catch (const ms::InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 1 names vertex 3"), std::string::npos) << e.what();
  }
  broken.triangles = {{0, 1, 2}};
  broken.vertices[2].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TriangleBvh{broken}, ms::InvalidInputError);
  broken.vertices[2].y() = 1.0;
  const TriangleBvh tree(broken);
  EXPECT_THROW(tree.closest(Vec3(0, std::numeric_limits<double>::infinity(), 0)), ms::InvalidInputError);
  EXPECT_THROW(tree.squaredDistance(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0)), ms::InvalidInputError);
}

// The first hit of a ray by brute force: smallest t, the lowest index among equal t.
std::optional<TriangleHit> bruteForceFirstHit(const TriangleMesh& mesh, const Vec3& origin, const Vec3& direction) {
  std::optional<TriangleHit> best;
  double bestT = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Triangle& tri = mesh.triangles[static_cast<std::size_t>(t)];
    const auto hit = ms::intersectRayTriangle(origin, direction, mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                                              mesh.vertices[tri[2]]);
    if (!hit || !(hit->t < bestT)) continue;
    bestT = hit->t;
    const Vec3 p = hit->barycentric[0] * mesh.vertices[tri[0]] + hit->barycentric[1] * mesh.vertices[tri[1]] +
                   hit->barycentric[2] * mesh.vertices[tri[2]];
    best = TriangleHit{t, hit->barycentric, p, hit->t * hit->t * direction.squaredNorm()};
  }
  return best;
}

TEST(TriangleBvh, FirstRayHitMatchesBruteForceOnDeformedSpheresAndSoups) {
  TestRandom random{23};
  TriangleMesh sphere = ms::makeIcosphere(3);
  for (Vec3& v : sphere.vertices) v = v.cwiseProduct(Vec3(1.7, 0.8, 1.2)) + random.vector(0.04);
  shuffleTriangles(sphere, random);
  TriangleMesh soup;
  for (int t = 0; t < 300; ++t) {
    const Vec3 centre = random.vector(2.0);
    const int first = soup.vertexCount();
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(centre + random.vector(0.6));
    soup.triangles.push_back(Triangle{first, first + 1, first + 2});
  }
  int hits = 0;
  int misses = 0;
  for (const TriangleMesh* mesh : {&sphere, &soup}) {
    const TriangleBvh tree(*mesh);
    for (int r = 0; r < 400; ++r) {
      // Origins outside and inside; some rays along a coordinate axis (zero direction components).
      const Vec3 origin = random.vector(r % 2 == 0 ? 6.0 : 0.5);
      Vec3 direction = random.vector(1.0);
      if (r % 7 == 0) direction = Vec3(0, 0, r % 14 == 0 ? 1.0 : -1.0);
      if (r % 3 == 0) direction = (random.vector(0.6) - origin);  // aimed at the object
      const auto expected = bruteForceFirstHit(*mesh, origin, direction);
      const auto found = tree.firstHit(origin, direction);
      ASSERT_EQ(found.has_value(), expected.has_value()) << "ray " << r;
      if (!expected) {
        ++misses;
        continue;
      }
      ++hits;
      EXPECT_EQ(found->triangle, expected->triangle) << "ray " << r;
      EXPECT_EQ(found->barycentric, expected->barycentric) << "ray " << r;
      EXPECT_EQ(found->point, expected->point) << "ray " << r;
      EXPECT_EQ(found->squaredDistance, expected->squaredDistance) << "ray " << r;
    }
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 50);
  const TriangleBvh tree(sphere);
  EXPECT_THROW(tree.firstHit(Vec3::Zero(), Vec3::Zero()), ms::InvalidInputError);
  EXPECT_THROW(tree.firstHit(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0), Vec3::UnitX()), ms::InvalidInputError);
}

TEST(TriangleBvh, RayThroughASharedEdgeHitsTheLowerIndexedTriangle) {
  TriangleMesh square;
  square.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  square.triangles = {{0, 2, 3}, {0, 1, 2}};  // the diagonal (0,0)-(1,1) is shared
  const TriangleBvh tree(square);
  const auto hit = tree.firstHit(Vec3(0.5, 0.5, 3.0), Vec3(0, 0, -1));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->triangle, 0);
  EXPECT_NEAR((hit->point - Vec3(0.5, 0.5, 0)).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(hit->distance(), 3.0);
}

}  // namespace
