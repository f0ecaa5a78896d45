#include "core/conformal/closed_surface_graph.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>

#include "core/common/errors.h"
#include "core/mesh/disjoint_sets.h"

namespace ms {
namespace {

std::string edgeName(int a, int b) { return "(" + std::to_string(a) + ", " + std::to_string(b) + ")"; }

}  // namespace


VertexGraphPattern vertexGraphPattern(const TriangleMesh& mesh) {
  const int n = mesh.vertexCount();
  VertexGraphPattern pattern;
  pattern.vertexCount = n;
  // Each edge under its smaller vertex (counting sort), then each column sorted and deduplicated.
  std::vector<int> bucketStart(n + 2, 0);
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      if (a < 0 || a >= n || b < 0 || b >= n)
        throw InvalidInputError("Triangle " + std::to_string(t) + " refers to a vertex that does not exist.");
      ++bucketStart[std::min(a, b) + 2];
    }
  std::partial_sum(bucketStart.begin(), bucketStart.end(), bucketStart.begin());
  std::vector<int> larger(bucketStart[n + 1]);
  for (const Triangle& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      larger[bucketStart[std::min(a, b) + 1]++] = std::max(a, b);
    }
  pattern.columnStart.resize(n + 1);
  pattern.rowIndex.reserve(n + larger.size() / 2);
  for (int v = 0; v < n; ++v) {  // bucket v is now [bucketStart[v], bucketStart[v + 1])
    pattern.columnStart[v] = static_cast<int>(pattern.rowIndex.size());
    pattern.rowIndex.push_back(v);
    const auto begin = larger.begin() + bucketStart[v], end = larger.begin() + bucketStart[v + 1];
    std::sort(begin, end);
    for (auto it = begin; it != end; ++it)
      if (*it != v && (it == begin || *it != *(it - 1))) pattern.rowIndex.push_back(*it);
  }
  pattern.columnStart[n] = static_cast<int>(pattern.rowIndex.size());
  return pattern;
}

namespace {

// At least a tetrahedron, and every triangle names three distinct existing vertices.
void requireValidTriangles(const TriangleMesh& mesh) {
  const int vertexCount = mesh.vertexCount();
  const int triangleCount = mesh.triangleCount();
  if (vertexCount < 4 || triangleCount < 4)
    throw InvalidInputError("The mesh is not a closed genus-0 surface: it has " + std::to_string(vertexCount) +
                            " vertices and " + std::to_string(triangleCount) +
                            " triangles, fewer than a tetrahedron.");
  for (int t = 0; t < triangleCount; ++t) {
    const Triangle& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (tri[k] < 0 || tri[k] >= vertexCount)
        throw InvalidInputError("Triangle " + std::to_string(t) + " refers to vertex " + std::to_string(tri[k]) +
                                ", which does not exist.");
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0])
      throw InvalidInputError("Triangle " + std::to_string(t) + " repeats a vertex; the mesh is not a valid surface.");
  }
}

// Half-edge record: the larger vertex of the edge and the corner id 3t+k opposite to it.
struct HalfEdge {
  int other;
  int corner;
};

// The 3F half-edges bucketed by their smaller vertex (counting sort): bucket v is
// [bucketStart[v], bucketStart[v + 1]). Linear work, a deterministic order.
struct HalfEdgeBuckets {
  std::vector<int> bucketStart;
  std::vector<HalfEdge> halfEdges;
};

HalfEdgeBuckets bucketHalfEdges(const TriangleMesh& mesh) {
  const int vertexCount = mesh.vertexCount();
  const int triangleCount = mesh.triangleCount();
  HalfEdgeBuckets buckets;
  std::vector<int>& bucketStart = buckets.bucketStart;
  bucketStart.assign(vertexCount + 1, 0);
  for (const Triangle& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++bucketStart[std::min(tri[(k + 1) % 3], tri[(k + 2) % 3]) + 1];
  std::partial_sum(bucketStart.begin(), bucketStart.end(), bucketStart.begin());
  buckets.halfEdges.resize(3 * static_cast<size_t>(triangleCount));
  std::vector<int> fill(bucketStart.begin(), bucketStart.end() - 1);
  for (int t = 0; t < triangleCount; ++t) {
    const Triangle& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
      buckets.halfEdges[fill[std::min(a, b)]++] = {std::max(a, b), 3 * t + k};
    }
  }
  return buckets;
}

// Sorts each bucket by the larger vertex and makes one column slot per edge, after checking that
// every edge has exactly two triangles that traverse it in opposite directions. Joins the edge's
// vertices in `components` and marks them used.
ClosedSurfaceGraph assembleEdgeSlots(const TriangleMesh& mesh, HalfEdgeBuckets& buckets, DisjointSets& components,
                                     std::vector<char>& used) {
  const int vertexCount = mesh.vertexCount();
  ClosedSurfaceGraph graph;
  graph.vertexCount = vertexCount;
  graph.columnStart.assign(vertexCount + 1, 0);
  graph.rowIndex.reserve(vertexCount + 3 * static_cast<size_t>(mesh.triangleCount()) / 2);
  graph.edgeSlot.resize(mesh.triangleCount());
  used.assign(vertexCount, 0);
  for (int v = 0; v < vertexCount; ++v) {
    graph.columnStart[v] = static_cast<int>(graph.rowIndex.size());
    graph.rowIndex.push_back(v);
    auto begin = buckets.halfEdges.begin() + buckets.bucketStart[v];
    auto end = buckets.halfEdges.begin() + buckets.bucketStart[v + 1];
    std::sort(begin, end, [](const HalfEdge& x, const HalfEdge& y) {
      return x.other != y.other ? x.other < y.other : x.corner < y.corner;
    });
    for (auto it = begin; it != end;) {
      auto next = it;
      while (next != end && next->other == it->other) ++next;
      const int other = it->other;
      const long count = next - it;
      if (count == 1)
        throw InvalidInputError("The mesh is not closed: edge " + edgeName(v, other) +
                                " belongs to only one triangle (" + std::to_string(it->corner / 3) +
                                "), so the surface has a boundary.");
      if (count > 2)
        throw InvalidInputError("The mesh is not manifold: edge " + edgeName(v, other) + " is shared by " +
                                std::to_string(count) + " triangles.");
      const auto runsUp = [&](const HalfEdge& h) {
        const Triangle& tri = mesh.triangles[h.corner / 3];
        return tri[(h.corner % 3 + 1) % 3] == v;
      };
      if (runsUp(*it) == runsUp(*(it + 1)))
        throw InvalidInputError("The mesh is not consistently oriented: triangles " +
                                std::to_string(it->corner / 3) + " and " + std::to_string((it + 1)->corner / 3) +
                                " traverse edge " + edgeName(v, other) + " in the same direction.");
      const int slot = static_cast<int>(graph.rowIndex.size());
      graph.rowIndex.push_back(other);
      for (auto h = it; h != next; ++h) graph.edgeSlot[h->corner / 3][h->corner % 3] = slot;
      used[v] = used[other] = 1;
      components.unite(v, other);
      ++graph.edgeCount;
      it = next;
    }
  }
  graph.columnStart[vertexCount] = static_cast<int>(graph.rowIndex.size());
  return graph;
}

// Every vertex is used, the edges connect them into one component, and V - E + F = 2.
void requireOneGenusZeroComponent(const ClosedSurfaceGraph& graph, int triangleCount, DisjointSets& components,
                                  const std::vector<char>& used) {
  const int vertexCount = graph.vertexCount;
  for (int v = 0; v < vertexCount; ++v)
    if (!used[v])
      throw InvalidInputError("Vertex " + std::to_string(v) +
                              " is used by no triangle; remove unreferenced vertices before mapping.");
  int componentCount = 0;
  for (int v = 0; v < vertexCount; ++v)
    if (components.find(v) == v) ++componentCount;
  if (componentCount != 1)
    throw InvalidInputError("The mesh has " + std::to_string(componentCount) +
                            " connected components; a spherical map needs exactly one.");
  const int euler = vertexCount - graph.edgeCount + triangleCount;
  if (euler != 2) {
    const int genus = (2 - euler) / 2;
    throw InvalidInputError("The mesh is closed but not genus 0: V - E + F = " + std::to_string(vertexCount) +
                            " - " + std::to_string(graph.edgeCount) + " + " + std::to_string(triangleCount) +
                            " = " + std::to_string(euler) + ", i.e. genus " + std::to_string(genus) +
                            " (handles must be removed before a spherical map exists).");
  }
}

// A pinched vertex (two fans sharing it) can still give chi = 2 (two spheres glued at two
// points), so walk the fan of every vertex and compare with its number of triangles.
void requireSingleFans(const TriangleMesh& mesh, const ClosedSurfaceGraph& graph) {
  const int vertexCount = mesh.vertexCount();
  const int triangleCount = mesh.triangleCount();
  std::vector<std::array<int, 2>> slotTriangles(graph.rowIndex.size(), {-1, -1});
  for (int t = 0; t < triangleCount; ++t)
    for (int k = 0; k < 3; ++k) {
      auto& pair = slotTriangles[graph.edgeSlot[t][k]];
      pair[pair[0] < 0 ? 0 : 1] = t;
    }
  std::vector<int> incident(vertexCount, 0), firstTriangle(vertexCount, -1);
  for (int t = 0; t < triangleCount; ++t)
    for (int corner : mesh.triangles[t]) {
      ++incident[corner];
      if (firstTriangle[corner] < 0) firstTriangle[corner] = t;
    }
  for (int v = 0; v < vertexCount; ++v) {
    int t = firstTriangle[v], fan = 0;
    do {
      const Triangle& tri = mesh.triangles[t];
      const int k = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
      const auto& pair = slotTriangles[graph.edgeSlot[t][(k + 1) % 3]];
      t = pair[0] == t ? pair[1] : pair[0];
      ++fan;
    } while (t != firstTriangle[v] && fan <= incident[v]);
    if (fan != incident[v])
      throw InvalidInputError("The mesh is not manifold at vertex " + std::to_string(v) + ": its " +
                              std::to_string(incident[v]) + " triangles form more than one fan.");
  }
}

}  // namespace

ClosedSurfaceGraph buildClosedSurfaceGraph(const TriangleMesh& mesh) {
  requireValidTriangles(mesh);
  HalfEdgeBuckets buckets = bucketHalfEdges(mesh);
  DisjointSets components(mesh.vertexCount());
  std::vector<char> used;
  ClosedSurfaceGraph graph = assembleEdgeSlots(mesh, buckets, components, used);
  requireOneGenusZeroComponent(graph, mesh.triangleCount(), components, used);
  requireSingleFans(mesh, graph);
  return graph;
}

}  // namespace ms
