#pragma once
// Vertex-wise comparison of a surface M_i with a reference M_R of the same connectivity
// (Specht et al. 2007, sec. 2.6): displacement d_k = p_ik − p_Rk split along the outward unit normal
// n_k of M_R at p_Rk into the signed normal part d_k·n_k (> 0: M_i lies outside M_R) and the
// tangential part d_k − (d_k·n_k) n_k; local growth b_k = log(A_ik / A_Rk) with A the area of the
// vertex's 1-ring (sum of the incident triangles' areas).
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct SurfaceComparison {
  std::vector<double> normalDisplacement;    // d·n (signed)
  std::vector<Vec3> tangentialDisplacement;  // d − (d·n) n
  std::vector<double> logAreaRatio;          // log(A_i / A_R)
};

// Sum of the areas of the triangles incident to each vertex.
std::vector<double> oneRingAreas(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles);

// Unit outward normals of a closed outward-oriented surface: area-weighted mean of incident face normals.
std::vector<Vec3> outwardVertexNormals(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles);

// Throws InvalidInputError when the vertex counts differ, or a 1-ring area or normal is degenerate
// (naming the vertex).
SurfaceComparison compareSurfaces(const std::vector<Vec3>& surface, const std::vector<Vec3>& reference,
                                  const std::vector<Triangle>& triangles);

}  // namespace ms
