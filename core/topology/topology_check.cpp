// Topology of a triangle mesh from its edge table: Euler characteristic χ = V - E + F and, for a
// closed orientable manifold component, genus g = (2 - χ) / 2 (Euler-Poincaré formula).
#include "core/topology/topology_check.h"

#include <string>

#include "core/common/errors.h"
#include "core/mesh/disjoint_sets.h"
#include "core/topology/face_defects.h"
#include "core/topology/face_orientation.h"
#include "core/topology/mesh_edges.h"
#include "core/topology/self_intersections.h"
#include "core/topology/topology_problems.h"

namespace ms {
namespace {

void validateIndices(const TriangleMesh& mesh) {
  const int vertexCount = mesh.vertexCount();
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    for (int v : mesh.triangles[f]) {
      if (v < 0 || v >= vertexCount) {
        throw InvalidInputError("Face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                ", but the mesh has " + std::to_string(vertexCount) + " vertices.");
      }
    }
  }
}

// Number of fans of faces around each vertex: corners are joined when their faces share an edge
// at that vertex. The root of a set is its smallest corner, so counting roots counts fans.
std::vector<int> fansPerVertex(const TriangleMesh& mesh, const MeshEdges& edges) {
  DisjointSets corners(3 * mesh.triangleCount());
  for (int e = 0; e < edges.edgeCount(); ++e) {
    const int begin = edges.sideBegin[e];
    for (int i = begin + 1; i < edges.sideBegin[e + 1]; ++i) {
      // Side s runs from corner s%3 to corner (s%3+1)%3 of face s/3; match corners by vertex.
      const int s0 = edges.sides[begin];
      const int s1 = edges.sides[i];
      const int f0 = s0 / 3, f1 = s1 / 3;
      const int a0 = 3 * f0 + s0 % 3, b0 = 3 * f0 + (s0 % 3 + 1) % 3;
      const int a1 = 3 * f1 + s1 % 3, b1 = 3 * f1 + (s1 % 3 + 1) % 3;
      if (mesh.triangles[f0][s0 % 3] == mesh.triangles[f1][s1 % 3]) {
        corners.unite(a0, a1);
        corners.unite(b0, b1);
      } else {
        corners.unite(a0, b1);
        corners.unite(b0, a1);
      }
    }
  }
  std::vector<int> fans(mesh.vertices.size(), 0);
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    if (edges.faceEdges[f][0] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      if (corners.find(3 * f + k) == 3 * f + k) ++fans[mesh.triangles[f][k]];
    }
  }
  return fans;
}

// Components through shared vertices, labelled in the order of their lowest face; fills each
// component's face and vertex counts. Returns the component of every vertex (-1: unreferenced).
std::vector<int> labelComponents(const TriangleMesh& mesh, TopologyReport& report) {
  DisjointSets vertexSets(mesh.vertexCount());
  for (const Triangle& t : mesh.triangles) {
    if (hasRepeatedVertex(t)) continue;
    vertexSets.unite(t[0], t[1]);
    vertexSets.unite(t[0], t[2]);
  }
  std::vector<int> componentOfRoot(mesh.vertices.size(), -1);
  std::vector<int> componentOfVertex(mesh.vertices.size(), -1);
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (hasRepeatedVertex(t)) continue;
    int& component = componentOfRoot[vertexSets.find(t[0])];
    if (component == -1) {
      component = static_cast<int>(report.componentDetails.size());
      report.componentDetails.push_back({});
      report.componentDetails.back().firstFace = f;
    }
    ComponentTopology& c = report.componentDetails[component];
    ++c.faces;
    for (int v : t) {
      if (componentOfVertex[v] == -1) {
        componentOfVertex[v] = component;
        ++c.vertices;
      }
    }
  }
  report.components = static_cast<int>(report.componentDetails.size());
  return componentOfVertex;
}

// Edges: boundary (one face), non-manifold (more than two); boundary loops as connected sets of
// boundary edges.
void classifyEdges(const TriangleMesh& mesh, const MeshEdges& edges, const std::vector<int>& componentOfVertex,
                   TopologyReport& report) {
  DisjointSets boundarySets(mesh.vertexCount());
  for (int e = 0; e < edges.edgeCount(); ++e) {
    ComponentTopology& c = report.componentDetails[componentOfVertex[edges.vertices[e][0]]];
    ++c.edges;
    const int incident = edges.faceCount(e);
    if (incident == 1) {
      ++c.boundaryEdges;
      ++report.boundaryEdges;
      boundarySets.unite(edges.vertices[e][0], edges.vertices[e][1]);
    } else if (incident > 2) {
      ++c.nonManifoldEdges;
      ++report.nonManifoldEdges;
    }
  }
  std::vector<char> counted(mesh.vertices.size(), 0);
  for (int e = 0; e < edges.edgeCount(); ++e) {
    if (edges.faceCount(e) != 1) continue;
    const int root = boundarySets.find(edges.vertices[e][0]);
    if (!counted[root]) {
      counted[root] = 1;
      ++report.boundaryLoops;
    }
  }
}

// Vertices whose faces form more than one fan.
void countNonManifoldVertices(const TriangleMesh& mesh, const MeshEdges& edges,
                              const std::vector<int>& componentOfVertex, TopologyReport& report) {
  const std::vector<int> fans = fansPerVertex(mesh, edges);
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    if (fans[v] > 1) {
      ++report.nonManifoldVertices;
      ++report.componentDetails[componentOfVertex[v]].nonManifoldVertices;
    }
  }
}

// Consistent orientation across edges, and orientability of every patch.
void checkOrientation(const TriangleMesh& mesh, const MeshEdges& edges, const std::vector<int>& componentOfVertex,
                      TopologyReport& report) {
  const FaceOrientation orientation = orientFaces(mesh, edges);
  report.inconsistentEdges = orientation.inconsistentEdges;
  report.consistentlyOriented = orientation.inconsistentEdges == 0;
  for (int f = 0; f < mesh.triangleCount(); ++f) report.facesAgainstNeighbours += orientation.flip[f];
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const int patch = orientation.patchOfFace[f];
    if (patch < 0 || orientation.patchOrientable[patch]) continue;
    report.orientable = false;
    report.componentDetails[componentOfVertex[mesh.triangles[f][0]]].orientable = false;
  }
}

// Euler characteristic of every component and, for a closed orientable manifold one, its genus
// g = (2 - chi) / 2.
void computeEulerAndGenus(TopologyReport& report) {
  for (ComponentTopology& c : report.componentDetails) {
    c.closed = c.boundaryEdges == 0;
    c.manifold = c.nonManifoldEdges == 0 && c.nonManifoldVertices == 0;
    c.eulerCharacteristic = c.vertices - c.edges + c.faces;
    report.eulerCharacteristic += c.eulerCharacteristic;
    if (c.closed && c.manifold && c.orientable) {
      c.genus = (2 - c.eulerCharacteristic) / 2;
      report.genus = report.genus.value_or(0) + *c.genus;
    }
  }
}

// Per-face and per-vertex defects, and the global measures (area, volume, bounds).
void countDefectsAndMeasure(const TriangleMesh& mesh, const TopologyCheckOptions& options, TopologyReport& report) {
  for (char d : findDegenerateFaces(mesh, options.degenerateAreaRelative)) report.degenerateFaces += d;
  for (char d : findDuplicateFaces(mesh)) report.duplicateFaces += d;
  for (char u : findUnreferencedVertices(mesh)) report.unreferencedVertices += u;
  for (char n : findNonFiniteVertices(mesh)) report.nonFiniteVertices += n;
  for (char c : findCoincidentVertices(mesh)) report.coincidentVertices += c;
  report.area = surfaceArea(mesh);
  report.signedVolume = signedVolume(mesh);
  report.outwardOriented = report.signedVolume > 0.0;
  report.bounds = boundingBox(mesh);
}

}  // namespace

TopologyReport checkTopology(const TriangleMesh& mesh, const TopologyCheckOptions& options,
                             const Progress& progress) {
  progress.step(0.0, "checking topology");
  validateIndices(mesh);
  TopologyReport report;
  report.vertices = mesh.vertexCount();
  report.faces = mesh.triangleCount();
  const MeshEdges edges = buildMeshEdges(mesh);
  report.edges = edges.edgeCount();
  progress.step(0.3, "checking topology");

  const std::vector<int> componentOfVertex = labelComponents(mesh, report);
  classifyEdges(mesh, edges, componentOfVertex, report);
  progress.step(0.5, "checking topology");
  countNonManifoldVertices(mesh, edges, componentOfVertex, report);
  checkOrientation(mesh, edges, componentOfVertex, report);
  progress.step(0.7, "checking topology");
  computeEulerAndGenus(report);
  countDefectsAndMeasure(mesh, options, report);
  progress.step(0.8, "checking topology");
  if (options.findSelfIntersections)
    report.selfIntersectingFaces = findSelfIntersections(mesh, progress.sub(0.8, 1.0)).intersectingFaces;

  report.problems = describeTopologyProblems(report);
  report.validGenus0 = report.problems.empty();
  progress.step(1.0, "checking topology");
  return report;
}

}  // namespace ms
