#pragma once
// Fill-reducing ordering for the sparse Cholesky factorizations of the conformal map: automatic
// nested dissection with breadth-first level-set separators (George, "Nested dissection of a
// regular finite element mesh", SIAM J. Numer. Anal. 10(2), 1973; George & Liu 1978). On surface
// graphs BFS levels are rings of O(sqrt n) vertices, so the factor costs about as much as with
// METIS, while the ordering itself takes a few linear passes (CHOLMOD's METIS call costs more than
// the factorization it saves on these meshes; AMD gives about twice the flops).
#include <vector>

#include "core/conformal/closed_surface_graph.h"

namespace ms {

struct NestedDissectionOptions {
  int leafSize = 96;  // parts at most this large are ordered breadth-first, not dissected further
};

// Returns the elimination order: order[k] is the vertex eliminated k-th. Deterministic.
std::vector<int> nestedDissectionOrder(const ClosedSurfaceGraph& graph, const NestedDissectionOptions& options = {});

}  // namespace ms
