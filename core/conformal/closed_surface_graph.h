#pragma once
// Edge structure of a closed genus-0 triangle mesh, built once and shared by every sparse system
// of the conformal map: the lower-triangular CSC pattern of the vertex graph plus, for every
// triangle corner, where its opposite edge's entry lives in that pattern.
#include <array>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct ClosedSurfaceGraph {
  int vertexCount = 0;
  int edgeCount = 0;
  // Lower-triangular CSC pattern of (vertex graph + diagonal): column j holds row j first, then
  // its neighbours i > j in increasing order. Sizes: vertexCount + 1 and vertexCount + edgeCount.
  std::vector<int> columnStart;
  std::vector<int> rowIndex;
  // edgeSlot[t][k]: index into rowIndex of the edge opposite corner k of triangle t,
  // i.e. of edge (t[(k+1)%3], t[(k+2)%3]).
  std::vector<std::array<int, 3>> edgeSlot;
  int diagonalSlot(int vertex) const { return columnStart[vertex]; }
};

// The pattern alone (columnStart, rowIndex as in ClosedSurfaceGraph), with no check beyond vertex
// indices: cheap, so the solver's ordering can start while buildClosedSurfaceGraph checks the
// surface. For a mesh that passes those checks the two patterns are identical. Throws
// InvalidInputError for a corner that names no vertex.
struct VertexGraphPattern {
  int vertexCount = 0;
  std::vector<int> columnStart;
  std::vector<int> rowIndex;
};
VertexGraphPattern vertexGraphPattern(const TriangleMesh& mesh);

// Builds the graph and checks, cheaply, that the mesh is one closed, manifold, consistently
// oriented genus-0 surface (every edge in exactly two triangles with opposite directions,
// V - E + F = 2, one connected component, every vertex used, no repeated corner). Throws
// InvalidInputError naming the first offending element otherwise.
ClosedSurfaceGraph buildClosedSurfaceGraph(const TriangleMesh& mesh);

}  // namespace ms
