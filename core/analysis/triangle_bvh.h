#pragma once
// Bounding-volume hierarchy over the triangles of a mesh for exact closest-point queries
// (axis-aligned boxes, median split on the widest axis of the triangle centroids, nearest-child-first
// descent with box-distance pruning). Built once, queried many times: a class because the tree is state.
#include <array>
#include <limits>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct ClosestPointHit {
  Vec3 point = Vec3::Zero();
  double squaredDistance = std::numeric_limits<double>::infinity();
  int triangle = -1;
};

class ClosestPointTree {
public:
  // Copies the geometry. Throws InvalidInputError for an empty triangle list or bad indices.
  ClosestPointTree(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles);

  // The exact nearest point of the surface to q. hintTriangle (optional, ≥ 0) names a triangle that is
  // probably near q: its distance seeds the pruning bound, which only makes the search faster; the
  // distance found is the same exact minimum.
  ClosestPointHit closestPoint(const Vec3& q, int hintTriangle = -1) const;

  int triangleCount() const { return static_cast<int>(corners_.size()); }

private:
  struct Node {
    double lo[3] = {0.0, 0.0, 0.0};  // axis-aligned bounding box
    double hi[3] = {0.0, 0.0, 0.0};
    int first = 0;   // leaf: first entry in corners_; inner: index of the left child
    int count = 0;   // leaf: number of triangles; 0 for an inner node
    int right = -1;  // inner: index of the right child
  };
  int build(std::vector<int>& order, int begin, int end, const std::vector<Vec3>& centroids);  // returns the node index
  void testTriangle(const Vec3& q, int slot, ClosestPointHit& best) const;

  std::vector<Node> nodes_;
  std::vector<std::array<Vec3, 3>> corners_;  // triangle corners, in tree order
  std::vector<int> originalIndex_;            // tree order -> input triangle index
  std::vector<int> slotOfTriangle_;           // input triangle index -> tree order
};

}  // namespace ms
