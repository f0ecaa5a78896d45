#pragma once
// The undirected edges of a triangle mesh and the face sides on each, built in O(n) by bucketing
// face sides on their smaller vertex. Faces with a repeated vertex index have no proper sides and
// are left out (they are reported as degenerate by the topology check).
#include <array>
#include <optional>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

// True when two corners of the triangle name the same vertex.
inline bool hasRepeatedVertex(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

struct MeshEdges {
  // Per edge its two vertices, first < second; edges sorted by (first, second).
  std::vector<std::array<int, 2>> vertices;
  // Compressed rows: edge e carries the face sides sides[sideBegin[e] .. sideBegin[e + 1]), in
  // increasing order. A side s = 3 * face + k runs from corner k to corner (k + 1) % 3.
  std::vector<int> sideBegin;
  std::vector<int> sides;
  // Per face the edge of each side, or -1 for all three when the face repeats a vertex.
  std::vector<std::array<int, 3>> faceEdges;

  int edgeCount() const { return static_cast<int>(vertices.size()); }
  int faceCount(int edge) const { return sideBegin[edge + 1] - sideBegin[edge]; }
  // True when side s runs from the edge's first vertex to its second.
  bool runsForward(const TriangleMesh& mesh, int side) const {
    const Triangle& t = mesh.triangles[side / 3];
    const int from = t[side % 3];
    const int to = t[(side % 3 + 1) % 3];
    return from < to;
  }
};

// Indices must be valid (checkTopology validates them first).
MeshEdges buildMeshEdges(const TriangleMesh& mesh);

// An edge that a closed, consistently oriented surface cannot have: not exactly two face sides on
// it, or two sides running it the same way.
struct UnpairedEdge {
  int from = 0, to = 0;        // the direction of the edge's first side
  int sideCount = 0;           // face sides on the edge
  bool sameDirection = false;  // two of them run from `from` to `to` (non-manifold or misoriented)
};

// The first such edge in edge order, or nullopt when every edge has one side each way (the surface
// is closed and consistently oriented; faces repeating a vertex are not looked at).
std::optional<UnpairedEdge> firstUnpairedEdge(const TriangleMesh& mesh, const MeshEdges& edges);

}  // namespace ms
