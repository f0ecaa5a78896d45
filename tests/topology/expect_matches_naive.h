#pragma once
// Test helper: checkTopology's counts must equal those of the independent naive computation.
#include <gtest/gtest.h>

#include "core/topology/topology_check.h"
#include "tests/topology/naive_topology.h"

namespace ms {

// The counts that an independent naive computation must reproduce.
inline void expectMatchesNaive(const TriangleMesh& mesh) {
  const TopologyReport r = checkTopology(mesh);
  const testing::NaiveTopology n = testing::naiveTopology(mesh);
  EXPECT_EQ(r.edges, n.edges);
  EXPECT_EQ(r.boundaryEdges, n.boundaryEdges);
  EXPECT_EQ(r.nonManifoldEdges, n.nonManifoldEdges);
  EXPECT_EQ(r.nonManifoldVertices, n.nonManifoldVertices);
  EXPECT_EQ(r.components, n.components);
  EXPECT_EQ(r.eulerCharacteristic, n.eulerCharacteristic);
  EXPECT_EQ(r.duplicateFaces, n.duplicateFaces);
  EXPECT_EQ(r.unreferencedVertices, n.unreferencedVertices);
  EXPECT_EQ(r.inconsistentEdges, n.inconsistentEdges);
  EXPECT_EQ(r.validGenus0, r.problems.empty());
}

}  // namespace ms
