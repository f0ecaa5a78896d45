#pragma once
// Vertex-by-vertex descent of the squared corner-angle differences between a spherical map and its
// surface, fold-free by construction: the final step of the conformal map.
//
//     E = sum_T sum_k (theta_k(f) - theta_k(surface))^2
//
// with theta_k(f) the angles of the flat (chordal) spherical triangle, as the quality report
// measures them (FLASH's mean |angle difference|, Choi, Lam & Lui 2015, Sec. 5). The refinement's
// cotangent energy weights each triangle by its image area and MIPS by a ratio of singular
// values, so neither lowers that measure where it counts most: on S1_pial_lh the refinement raises
// it (2.025 -> 2.031 degrees) and MIPS sweeps stall at 2.000. Here each vertex takes one
// Gauss-Newton step on E restricted to its star, in its tangent plane (a 2x2 system from the
// angles' exact gradients: moving a corner across the opposite edge's direction turns the angle at
// a neighbour b by 1 / |f_v - f_b| per unit length), halved until E falls, no star triangle is
// folded (the exact test of sphere_folds.h) and none gets thinner than the widening's floor
// (fold_untangling.h) unless it already was, and then not thinner than before.
//
// Vertices are visited colour class by colour class of a greedy colouring in vertex order
// (vertices of one class share no triangle), each class on all threads: the result is the same
// for any number of threads and between runs.
#include <array>
#include <vector>

#include "core/conformal/fold_untangling.h"
#include "core/mesh/triangle_mesh.h"
#include "core/mesh/vertex_stars.h"

namespace ms {

struct AnglePolishOptions {
  int sweeps = 1;
  int halvings = 4;               // step halvings before a vertex is left in place
  // 2 area / longest edge^2 of the chordal triangle: the widening's floor, which no step undercuts.
  double minShapeQuality = FoldUntanglingOptions{}.minShapeQuality;
  int threads = 0;                // 0: the hardware's; the result does not depend on it
};

struct AnglePolishResult {
  int movedVertices = 0;  // vertices that took at least one step
};

// No two vertices of a class share a triangle: a greedy colouring in vertex order, from the vertex
// stars (vertex_stars.h). The same for every map of one connectivity.
std::vector<std::vector<int>> polishColourClasses(const std::vector<Triangle>& triangles, const VertexStars& stars);

// `stars` and `colourClasses`: vertexStars and polishColourClasses of `triangles`.
// `surfaceAngles`: the surface's corner angles in radians (ConformalQualityReference::cornerAngles).
// `sphere`: unit vectors, updated in place; a vertex moves only to where its star is fold-free.
AnglePolishResult polishCornerAngles(const std::vector<Triangle>& triangles, const VertexStars& stars,
                                     const std::vector<std::vector<int>>& colourClasses,
                                     const std::vector<std::array<double, 3>>& surfaceAngles, std::vector<Vec3>& sphere,
                                     const AnglePolishOptions& options = {});
// The same, preparing the stars and colour classes first.
AnglePolishResult polishCornerAngles(const std::vector<Triangle>& triangles,
                                     const std::vector<std::array<double, 3>>& surfaceAngles, std::vector<Vec3>& sphere,
                                     const AnglePolishOptions& options = {});

}  // namespace ms
