#pragma once
// Topology repair by cutting handles: on a closed, oriented, manifold surface of genus g, find the
// shortest non-separating loop (on a thin bar: around the bar; at a small tunnel: around its rim),
// cut the surface open along it and close both sides with a cap, lowering the genus by one.
// Repeated until genus 0. The loop search is the greedy homology basis of Erickson & Whittlesey
// 2005 ("Greedy optimal homotopy and homology generators", SODA): for a root r, with T the
// shortest-path tree from r and C a maximum spanning tree of the dual graph over the edges not in
// T (weight = length of the loop path(r,a) + ab + path(b,r)), the 2g edges in neither T nor C give
// non-separating loops, the shortest of which is the shortest non-separating loop through r.
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct HandleCuttingOptions {
  int maxHandles = 16;   // refuse surfaces with more handles than this
  // Roots tried per cut (evenly spaced vertex ids; fewer on meshes above 100k edges, see .cpp).
  int rootSamples = 200;
  // Each rim of the cut moves this fraction of the way towards its own side, so the two caps do
  // not touch.
  double rimInset = 0.3;
};

struct HandleCut {
  int loopVertices = 0;
  double loopLength = 0.0;  // mesh units
  Vec3 loopCentre = Vec3::Zero();
};

struct HandleCuttingResult {
  TriangleMesh mesh;
  std::vector<HandleCut> cuts;  // one per handle removed, in order
};

// Requires one closed, consistently oriented, manifold component; throws InvalidInputError
// otherwise or when there are more than maxHandles handles.
HandleCuttingResult cutHandles(const TriangleMesh& mesh, const HandleCuttingOptions& options = {},
                               const Progress& progress = {});

}  // namespace ms
