#pragma once
// Meshes generated in code for the benchmarks.
#include <cmath>

#include "core/mesh/triangle_mesh.h"

namespace ms::bench {

// A latitude-longitude sphere: (rings - 1) * segments quads plus two caps, all triangles.
inline ms::TriangleMesh latLongSphere(int rings, int segments) {
  ms::TriangleMesh mesh;
  const double pi = std::acos(-1.0);
  mesh.vertices.emplace_back(0, 0, 1);
  for (int r = 1; r < rings; ++r) {
    const double theta = pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * pi * s / segments;
      mesh.vertices.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  mesh.vertices.emplace_back(0, 0, -1);
  const int south = mesh.vertexCount() - 1;
  auto at = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) mesh.triangles.push_back({0, at(1, s), at(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      mesh.triangles.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
      mesh.triangles.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
    }
  }
  for (int s = 0; s < segments; ++s) mesh.triangles.push_back({south, at(rings - 1, s + 1), at(rings - 1, s)});
  return mesh;
}

}  // namespace ms::bench
