#pragma once
// Per-face defects shared by the topology check and the repairs.
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

// 1 for faces with a repeated vertex index or an area at most
// areaRelative * (bounding-box diagonal)^2.
std::vector<char> findDegenerateFaces(const TriangleMesh& mesh, double areaRelative);

// 1 for every face whose vertex set (in any order or orientation) equals that of an earlier face;
// the first face of each group is not marked. Linear (bucketed on the smallest vertex).
std::vector<char> findDuplicateFaces(const TriangleMesh& mesh);

// 1 for vertices that no face refers to.
std::vector<char> findUnreferencedVertices(const TriangleMesh& mesh);

// 1 for vertices with a coordinate that is NaN or infinite.
std::vector<char> findNonFiniteVertices(const TriangleMesh& mesh);

// 1 for every referenced, finite vertex at exactly the position of a referenced vertex with a lower
// index (separate indices, one point: an unwelded seam or a surface touching itself). Sorts the
// positions: O(V log V).
std::vector<char> findCoincidentVertices(const TriangleMesh& mesh);

}  // namespace ms
