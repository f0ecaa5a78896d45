#pragma once
// Small meshes built in code for the render tests (spheres: ms::makeIcosphere).
#include "core/mesh/triangle_mesh.h"

namespace ms::test {

// Two unit-height rectangles in the z = 0 plane, facing +z: the left one spans x in [-2, -0.25],
// the right one x in [0.25, 2]. Vertices 0-3 belong to the left, 4-7 to the right.
inline TriangleMesh twoPanels() {
  TriangleMesh mesh;
  for (double x0 : {-2.0, 0.25}) {
    const double x1 = x0 + 1.75;
    const int base = mesh.vertexCount();
    mesh.vertices.insert(mesh.vertices.end(), {Vec3(x0, -1, 0), Vec3(x1, -1, 0), Vec3(x1, 1, 0), Vec3(x0, 1, 0)});
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.triangles.push_back({base, base + 2, base + 3});
  }
  return mesh;
}

}  // namespace ms::test
