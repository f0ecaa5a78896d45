#include "core/prepare/handle_cutting.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>
#include <string>
#include <unordered_map>

#include "core/common/errors.h"
#include "core/mesh/disjoint_sets.h"
#include "core/prepare/mesh_components.h"

namespace ms {
namespace {

struct Edge {
  int a, b;          // a < b
  int faceAB = -1;   // face holding the directed edge a->b
  int faceBA = -1;   // face holding the directed edge b->a
  double length = 0.0;
};

struct Connectivity {
  std::vector<Edge> edges;
  std::vector<std::vector<std::pair<int, int>>> neighbours;  // per vertex: (other vertex, edge id)
  std::unordered_map<std::int64_t, int> faceOfDirected;      // key a * n + b -> face (lookups only)
  int vertexCount = 0;

  int faceWith(int from, int to) const {
    auto it = faceOfDirected.find(static_cast<std::int64_t>(from) * vertexCount + to);
    return it == faceOfDirected.end() ? -1 : it->second;
  }
};

// Builds the edge structure; throws unless every edge has exactly one face on each side.
Connectivity buildConnectivity(const TriangleMesh& mesh) {
  Connectivity c;
  c.vertexCount = mesh.vertexCount();
  c.neighbours.assign(mesh.vertices.size(), {});
  std::unordered_map<std::int64_t, int> edgeOf;
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int from = t[k], to = t[(k + 1) % 3];
      const std::int64_t key = static_cast<std::int64_t>(from) * c.vertexCount + to;
      if (!c.faceOfDirected.emplace(key, f).second)
        throw InvalidInputError("Cannot cut handles: the edge " + std::to_string(from) + "-" + std::to_string(to) +
                                " is used twice in the same direction (non-manifold or inconsistently oriented).");
      const int a = std::min(from, to), b = std::max(from, to);
      const std::int64_t undirected = static_cast<std::int64_t>(a) * c.vertexCount + b;
      auto [it, inserted] = edgeOf.emplace(undirected, static_cast<int>(c.edges.size()));
      if (inserted) {
        c.edges.push_back({a, b, -1, -1, (mesh.vertices[a] - mesh.vertices[b]).norm()});
        c.neighbours[a].push_back({b, it->second});
        c.neighbours[b].push_back({a, it->second});
      }
      (from == a ? c.edges[it->second].faceAB : c.edges[it->second].faceBA) = f;
    }
  }
  for (const Edge& e : c.edges)
    if (e.faceAB < 0 || e.faceBA < 0)
      throw InvalidInputError("Cannot cut handles: the edge " + std::to_string(e.a) + "-" + std::to_string(e.b) +
                              " lies on a hole (the surface is not closed).");
  return c;
}

struct Loop {
  double length = std::numeric_limits<double>::infinity();
  std::vector<int> vertices;  // a simple cycle; consecutive vertices share an edge, last to first too
};

// The shortest non-separating loop through `root` (greedy homology generator), or an empty loop.
Loop shortestLoopThrough(const TriangleMesh& mesh, const Connectivity& c, int root) {
  const int n = mesh.vertexCount();
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1), parentEdge(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  distance[root] = 0.0;
  queue.push({0.0, root});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    for (const auto& [w, e] : c.neighbours[v]) {
      const double candidate = d + c.edges[e].length;
      if (candidate < distance[w]) {
        distance[w] = candidate;
        parent[w] = v;
        parentEdge[w] = e;
        queue.push({candidate, w});
      }
    }
  }
  std::vector<char> inTree(c.edges.size(), 0);
  for (int v = 0; v < n; ++v)
    if (parentEdge[v] >= 0) inTree[parentEdge[v]] = 1;
  std::vector<int> others;
  std::vector<double> loopLength(c.edges.size(), 0.0);
  for (int e = 0; e < static_cast<int>(c.edges.size()); ++e) {
    if (inTree[e]) continue;
    loopLength[e] = distance[c.edges[e].a] + distance[c.edges[e].b] + c.edges[e].length;
    others.push_back(e);
  }
  // Maximum spanning tree of the dual graph (Kruskal, longest loops first; ties by edge id).
  std::stable_sort(others.begin(), others.end(), [&](int x, int y) { return loopLength[x] > loopLength[y]; });
  DisjointSets faceSets(mesh.triangleCount());
  Loop best;
  int bestEdge = -1;
  for (int e : others) {
    const bool joinsTwoDualTrees = faceSets.unite(c.edges[e].faceAB, c.edges[e].faceBA);
    if (!joinsTwoDualTrees && loopLength[e] < best.length) {  // a generator: in neither tree nor cotree
      best.length = loopLength[e];
      bestEdge = e;
    }
  }
  if (bestEdge < 0) return {};
  // Tree paths a -> lca and b -> lca form the loop with the edge ab.
  const int a = c.edges[bestEdge].a, b = c.edges[bestEdge].b;
  std::vector<char> isAncestorOfA(n, 0);
  for (int v = a; v >= 0; v = parent[v]) isAncestorOfA[v] = 1;
  int lca = b;
  while (!isAncestorOfA[lca]) lca = parent[lca];
  for (int v = a; v != lca; v = parent[v]) best.vertices.push_back(v);
  best.vertices.push_back(lca);
  std::vector<int> fromB;
  for (int v = b; v != lca; v = parent[v]) fromB.push_back(v);
  best.vertices.insert(best.vertices.end(), fromB.rbegin(), fromB.rend());
  best.length = distance[a] - distance[lca] + distance[b] - distance[lca] + c.edges[bestEdge].length;
  return best;
}

// Cuts along the loop and caps both sides (Euler characteristic +2, so genus -1).
HandleCut cutAlong(TriangleMesh& mesh, const Connectivity& c, const Loop& loop, double rimInset) {
  const int k = static_cast<int>(loop.vertices.size());
  HandleCut cut;
  cut.loopVertices = k;
  cut.loopLength = loop.length;
  for (int v : loop.vertices) cut.loopCentre += mesh.vertices[v];
  cut.loopCentre /= k;

  // Faces left of the oriented loop get a copy of each loop vertex.
  const int firstCopy = mesh.vertexCount();
  std::vector<std::vector<int>> leftFaces(k), rightFaces(k);
  for (int i = 0; i < k; ++i) {
    const int v = loop.vertices[i], next = loop.vertices[(i + 1) % k], previous = loop.vertices[(i + k - 1) % k];
    int face = c.faceWith(v, next);
    for (int guard = 0; guard <= static_cast<int>(c.neighbours[v].size()); ++guard) {
      leftFaces[i].push_back(face);
      const Triangle& t = mesh.triangles[face];
      const int corner = static_cast<int>(std::find(t.begin(), t.end(), v) - t.begin());
      const int third = t[(corner + 2) % 3];
      if (third == previous) break;
      face = c.faceWith(v, third);
    }
    int rightFace = c.faceWith(next, v);
    for (int guard = 0; guard <= static_cast<int>(c.neighbours[v].size()); ++guard) {
      rightFaces[i].push_back(rightFace);
      const Triangle& t = mesh.triangles[rightFace];
      const int corner = static_cast<int>(std::find(t.begin(), t.end(), v) - t.begin());
      const int second = t[(corner + 1) % 3];
      if (second == previous) break;
      rightFace = c.faceWith(second, v);
    }
  }
  // Move each rim a little into its own side so the caps are separate surfaces.
  auto insetPosition = [&](int v, const std::vector<int>& faces) {
    Vec3 mean = Vec3::Zero();
    int count = 0;
    for (int f : faces)
      for (int w : mesh.triangles[f])
        if (w != v) {
          mean += mesh.vertices[w];
          ++count;
        }
    return Vec3(mesh.vertices[v] + rimInset * (mean / count - mesh.vertices[v]));
  };
  std::vector<Vec3> leftPositions(k), rightPositions(k);
  for (int i = 0; i < k; ++i) {
    leftPositions[i] = insetPosition(loop.vertices[i], leftFaces[i]);
    rightPositions[i] = insetPosition(loop.vertices[i], rightFaces[i]);
  }
  for (int i = 0; i < k; ++i) {
    mesh.vertices.push_back(leftPositions[i]);
    mesh.vertices[loop.vertices[i]] = rightPositions[i];
    for (int f : leftFaces[i])
      for (int& w : mesh.triangles[f])
        if (w == loop.vertices[i]) w = firstCopy + i;
  }
  Vec3 leftCentre = Vec3::Zero(), rightCentre = Vec3::Zero();
  for (int i = 0; i < k; ++i) {
    leftCentre += leftPositions[i];
    rightCentre += rightPositions[i];
  }
  const int leftCap = mesh.vertexCount();
  mesh.vertices.push_back(leftCentre / k);
  const int rightCap = mesh.vertexCount();
  mesh.vertices.push_back(rightCentre / k);
  for (int i = 0; i < k; ++i) {
    const int j = (i + 1) % k;
    mesh.triangles.push_back({leftCap, firstCopy + j, firstCopy + i});
    mesh.triangles.push_back({rightCap, loop.vertices[i], loop.vertices[j]});
  }
  return cut;
}

int genusOf(const TriangleMesh& mesh, const Connectivity& c) {
  const int euler = mesh.vertexCount() - static_cast<int>(c.edges.size()) + mesh.triangleCount();
  return (2 - euler) / 2;
}

}  // namespace

HandleCuttingResult cutHandles(const TriangleMesh& mesh, const HandleCuttingOptions& options, const Progress& progress) {
  if (mesh.triangles.empty()) throw InvalidInputError("Cannot cut handles of a mesh without triangles.");
  int components = 0;
  triangleComponents(mesh, &components);
  if (components != 1)
    throw InvalidInputError("Cannot cut handles: the mesh has " + std::to_string(components) +
                            " components, not one.");
  HandleCuttingResult result;
  result.mesh = mesh;
  Connectivity connectivity = buildConnectivity(result.mesh);
  std::vector<char> referenced(mesh.vertices.size(), 0);
  for (const Triangle& t : mesh.triangles)
    for (int v : t) referenced[v] = 1;
  if (std::count(referenced.begin(), referenced.end(), 0) > 0)
    throw InvalidInputError("Cannot cut handles: the mesh has vertices that no triangle uses.");
  const int handles = genusOf(result.mesh, connectivity);
  if (handles > options.maxHandles)
    throw InvalidInputError("Cannot cut handles: the surface has " + std::to_string(handles) +
                            " handles, more than the limit of " + std::to_string(options.maxHandles) + ".");
  for (int h = 0; h < handles; ++h) {
    const int n = result.mesh.vertexCount();
    // Each root costs a Dijkstra and a sort over all edges: on big meshes fewer roots are tried
    // (at most ~2e7 edge visits per handle, at least 8 roots).
    const int affordable = static_cast<int>(std::max<std::int64_t>(8, 20000000 / std::max<std::int64_t>(1, static_cast<std::int64_t>(connectivity.edges.size()))));
    const int roots = std::min({n, std::max(1, options.rootSamples), affordable});
    Loop best;
    for (int r = 0; r < roots; ++r) {
      progress.step((h + static_cast<double>(r) / roots) / handles, "cutting handles");
      const int root = static_cast<int>(static_cast<std::int64_t>(r) * n / roots);
      Loop loop = shortestLoopThrough(result.mesh, connectivity, root);
      if (loop.vertices.size() >= 3 && loop.length < best.length) best = std::move(loop);
    }
    if (best.vertices.size() < 3)
      throw NumericalError("Found no non-separating loop although the surface has genus " +
                           std::to_string(handles - h) + ".");
    result.cuts.push_back(cutAlong(result.mesh, connectivity, best, options.rimInset));
    connectivity = buildConnectivity(result.mesh);
  }
  progress.step(1.0, "cutting handles");
  return result;
}

}  // namespace ms
