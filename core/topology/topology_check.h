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
  int nonManifoldEdges = 0;
  int nonManifoldVertices = 0;
  bool orientable = true;
  int firstFace = 0;  // lowest face index: components are listed in this order
};

struct TopologyReport {
  int vertices = 0;
  int faces = 0;
  int edges = 0;
  int boundaryEdges = 0;
  int boundaryLoops = 0;        // connected sets of boundary edges (holes touching at a vertex count once)
  int nonManifoldEdges = 0;     // edges with more than two incident faces
  // Vertices whose incident faces form more than one fan (pinch points). Fans are joined through
  // any shared edge, so the ends of a non-manifold edge are not counted again here.
  int nonManifoldVertices = 0;
  int components = 0;           // connected through shared vertices
  int eulerCharacteristic = 0;  // V - E + F over the referenced vertices
  // Faces with a repeated vertex index are counted in `faces` and `degenerateFaces` but have no
  // edges and take no part in edges, components, fans, orientation or the Euler characteristic.
  // One closed manifold component: its genus. Otherwise the sum over the closed, manifold,
  // orientable components (genus = (2 - χ) / 2 each); none when there is no such component.
  std::optional<int> genus;
  std::vector<ComponentTopology> componentDetails;
  int degenerateFaces = 0;
  int duplicateFaces = 0;
  int unreferencedVertices = 0;
  int nonFiniteVertices = 0;     // a coordinate is NaN or infinite (area, volume, orientation unknown)
  // Referenced vertices at exactly the position of another one (separate indices). Named in the
  // problems when the surface is open or in several components (an unwelded seam is the usual
  // cause); on an otherwise valid surface it is a self-contact, left to the self-intersection search.
  int coincidentVertices = 0;
  bool consistentlyOriented = false;  // every two-face edge is run over in opposite directions
  int inconsistentEdges = 0;     // two-face edges run over twice in the same direction
  int facesAgainstNeighbours = 0;  // fewest faces whose flip makes the orientation consistent
  bool orientable = true;        // every patch of faces joined through two-face edges is orientable
  bool outwardOriented = false;  // signed volume > 0
  double area = 0.0;
  double signedVolume = 0.0;
  BoundingBox bounds;
  std::optional<int> selfIntersectingFaces;  // set when findSelfIntersections was asked
  // One closed, manifold, consistently and outward oriented genus-0 component (χ = 2) without
  // degenerate or duplicate faces, unreferenced or non-finite vertices or (when searched)
  // self-intersections.
  bool validGenus0 = false;
  std::vector<std::string> problems;  // readable sentences; empty exactly when validGenus0
};

// Linear in the mesh size (bucket sorts, union-find); self-intersections add CGAL's box search.
// Throws InvalidInputError when a face refers to a vertex that does not exist.
TopologyReport checkTopology(const TriangleMesh& mesh, const TopologyCheckOptions& options = {},
                             const Progress& progress = {});

}  // namespace ms
