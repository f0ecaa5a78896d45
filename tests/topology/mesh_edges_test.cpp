// The one edge table (core/topology/mesh_edges.h) and its check for closed, consistently oriented
// surfaces, which the analysis' connectivity check and the component bridging both use.
#include <gtest/gtest.h>

#include "core/mesh/icosphere.h"
#include "core/topology/mesh_edges.h"

namespace ms {
namespace {

TEST(MeshEdges, EveryEdgeOfAClosedSurfaceOnceWithOneSideEachWay) {
  const TriangleMesh sphere = makeIcosphere(2);  // 162 vertices, 320 triangles
  const MeshEdges edges = buildMeshEdges(sphere);
  EXPECT_EQ(edges.edgeCount(), 480);  // V - E + F = 2
  for (int e = 0; e < edges.edgeCount(); ++e) {
    EXPECT_LT(edges.vertices[e][0], edges.vertices[e][1]);
    if (e > 0) {
      EXPECT_LT(edges.vertices[e - 1], edges.vertices[e]);
    }
    ASSERT_EQ(edges.faceCount(e), 2);
    EXPECT_NE(edges.runsForward(sphere, edges.sides[edges.sideBegin[e]]),
              edges.runsForward(sphere, edges.sides[edges.sideBegin[e] + 1]));
  }
  EXPECT_FALSE(firstUnpairedEdge(sphere, edges).has_value());
}

TEST(MeshEdges, NamesTheFirstOpenOrMisorientedEdge) {
  TriangleMesh open = makeIcosphere(1);
  const Triangle removed = open.triangles.back();
  open.triangles.pop_back();
  const auto hole = firstUnpairedEdge(open, buildMeshEdges(open));
  ASSERT_TRUE(hole.has_value());
  EXPECT_EQ(hole->sideCount, 1);
  EXPECT_FALSE(hole->sameDirection);
  int cornersOfRemoved = 0;  // the hole's edge is a side of the removed triangle
  for (int v : removed) cornersOfRemoved += (v == hole->from || v == hole->to) ? 1 : 0;
  EXPECT_EQ(cornersOfRemoved, 2);

  TriangleMesh flipped = makeIcosphere(1);
  std::swap(flipped.triangles[5][1], flipped.triangles[5][2]);
  const auto misoriented = firstUnpairedEdge(flipped, buildMeshEdges(flipped));
  ASSERT_TRUE(misoriented.has_value());
  EXPECT_EQ(misoriented->sideCount, 2);
  EXPECT_TRUE(misoriented->sameDirection);
  // The reported direction is the one two faces share.
  int runs = 0;
  for (const Triangle& t : flipped.triangles)
    for (int k = 0; k < 3; ++k) runs += (t[k] == misoriented->from && t[(k + 1) % 3] == misoriented->to) ? 1 : 0;
  EXPECT_EQ(runs, 2);
}

}  // namespace
}  // namespace ms
