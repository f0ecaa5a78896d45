#pragma once
// Topology and validity report of a triangle mesh: can this surface be analysed (one closed,
// manifold, genus-0 component), and if not, exactly what is wrong.
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct TopologyCheckOptions {
  bool findSelfIntersections = false;  // CGAL; slow on large meshes, so only on request
  double degenerateAreaRelative = 1e-12;  // a face is degenerate below this area / bbox_diagonal^2
};

struct ComponentTopology {
  int vertices = 0;
  int faces = 0;
  int edges = 0;
  int boundaryEdges = 0;
  bool closed = false;
  bool manifold = false;
  int eulerCharacteristic = 0;
  std::optional<int> genus;  // defined for closed, manifold, orientable components
};

struct TopologyReport {
  int vertices = 0;
  int faces = 0;
  int edges = 0;
  int boundaryEdges = 0;
  int boundaryLoops = 0;
  int nonManifoldEdges = 0;     // edges with more than two incident faces
  int nonManifoldVertices = 0;  // vertices whose incident faces form more than one fan
  int components = 0;           // connected through shared vertices
  int eulerCharacteristic = 0;  // V - E + F over the referenced vertices
  std::optional<int> genus;     // one closed manifold component: its genus; several: the sum; else none
  std::vector<ComponentTopology> componentDetails;
  int degenerateFaces = 0;
  int duplicateFaces = 0;
  int unreferencedVertices = 0;
  bool consistentlyOriented = false;
  bool outwardOriented = false;  // signed volume > 0
  double area = 0.0;
  double signedVolume = 0.0;
  BoundingBox bounds;
  std::optional<int> selfIntersectingFaces;  // set when findSelfIntersections was asked
  bool validGenus0 = false;      // one closed, manifold, consistently oriented genus-0 component
  std::vector<std::string> problems;  // readable sentences; empty exactly when validGenus0
};

TopologyReport checkTopology(const TriangleMesh& mesh, const TopologyCheckOptions& options = {},
                             const Progress& progress = {});

}  // namespace ms
