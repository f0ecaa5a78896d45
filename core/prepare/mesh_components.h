#pragma once
// Connected components of a triangle mesh (through shared vertices) and keeping the largest one.
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

// Component id per triangle, numbered 0.. in order of each component's first triangle.
std::vector<int> triangleComponents(const TriangleMesh& mesh, int* componentCount = nullptr);

struct LargestComponentResult {
  TriangleMesh mesh;           // the kept component, its vertices renumbered in original order
  int componentsBefore = 0;
  int removedComponents = 0;
  int removedTriangles = 0;
  double removedArea = 0.0;
};

// Keeps the component of largest area (ties: the earliest). Unreferenced vertices are dropped.
LargestComponentResult keepLargestComponent(const TriangleMesh& mesh);

}  // namespace ms
