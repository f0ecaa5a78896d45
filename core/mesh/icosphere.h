#pragma once
// Subdivided icosahedron on the unit sphere: the sampling grid of the spherical parameterization.
//
// Canonical orientation (documented, tests hold it):
//   vertex 0 = (0, 0, +1) (north pole), vertex 11 = (0, 0, -1) (south pole);
//   vertices 1..5 form the upper ring at z = +1/sqrt(5), longitudes 0, 72, ..., 288 degrees
//   (vertex 1 = (2/sqrt(5), 0, 1/sqrt(5)) lies in the xz half-plane x > 0);
//   vertices 6..10 form the lower ring at z = -1/sqrt(5), longitudes 36, 108, ..., 324 degrees.
// Level L+1 is level L split 1-to-4 (Loop connectivity): every edge gets a midpoint projected to the
// sphere. Level L+1 keeps the vertices of level L first and in the same order; a new vertex is
// numbered when the first face (in face order) with that edge is visited, edges visited (a,b),(b,c),(c,a).
// Face f of level L becomes faces 4f..4f+3 of level L+1: (a,ab,ca), (ab,b,bc), (ca,bc,c), (ab,bc,ca).
// Every triangle is counter-clockwise seen from outside (outward normals).
#include <optional>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

constexpr int kMaxIcosphereLevel = 8;

// 10 * 4^level + 2 (level 5: 10,242; level 7: 163,842). Throws InvalidInputError outside 0..8.
int icosphereVertexCount(int level);
// 20 * 4^level. Throws InvalidInputError outside 0..8.
int icosphereTriangleCount(int level);
// The level whose icosphere has `vertexCount` vertices. Throws InvalidInputError for any other count.
int icosphereLevelOfVertexCount(int vertexCount);

// Throws InvalidInputError when level is outside 0..kMaxIcosphereLevel.
TriangleMesh makeIcosphere(int level);

// The triangles one subdivision level coarser, on the same vertices, when `triangles` are a 1-to-4
// split in the numbering above (faces 4f..4f+3 = (a,ab,ca), (ab,b,bc), (ca,bc,c), (ab,bc,ca), coarse
// face f = (a,b,c)), as an icosphere and every remesh over it are; nullopt for any other triangles.
// Only the numbering is checked, not the positions.
std::optional<std::vector<Triangle>> coarserSubdivisionTriangles(const std::vector<Triangle>& triangles);

}  // namespace ms
