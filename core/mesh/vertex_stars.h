#pragma once
// The corners around every vertex of a triangle mesh (its star), as one compressed table: the
// corners of vertex v are corners[start[v]] .. corners[start[v + 1] - 1], each 3 t + k for corner k
// of triangle t, in increasing triangle order (a counting sort: linear time, deterministic).
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct VertexStars {
  std::vector<int> start;    // vertexCount + 1 offsets
  std::vector<int> corners;  // 3 t + k

  int triangle(int slot) const { return corners[slot] / 3; }
  int corner(int slot) const { return corners[slot] % 3; }
};

inline VertexStars vertexStars(const std::vector<Triangle>& triangles, int vertexCount) {
  VertexStars stars;
  stars.start.assign(vertexCount + 1, 0);
  for (const Triangle& tri : triangles)
    for (int v : tri) ++stars.start[v + 1];
  for (int v = 0; v < vertexCount; ++v) stars.start[v + 1] += stars.start[v];
  stars.corners.resize(stars.start[vertexCount]);
  std::vector<int> fill(stars.start.begin(), stars.start.end() - 1);
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) stars.corners[fill[triangles[t][k]]++] = static_cast<int>(3 * t + k);
  return stars;
}

}  // namespace ms
