#include "core/analysis/triangle_bvh.h"

#include <algorithm>
#include <limits>

#include <Eigen/Geometry>
#include <string>

#include "core/analysis/point_triangle_distance.h"
#include "core/common/errors.h"

namespace ms {
namespace {

constexpr int kLeafSize = 4;

template <typename Node>
inline double squaredDistanceToBox(const Node& node, const Vec3& q) {
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double outside = q[axis] < node.lo[axis] ? node.lo[axis] - q[axis] : (q[axis] > node.hi[axis] ? q[axis] - node.hi[axis] : 0.0);
    sum += outside * outside;
  }
  return sum;
}

template <typename Node>
void extendBox(Node& node, const Vec3& p) {
  for (int axis = 0; axis < 3; ++axis) {
    node.lo[axis] = std::min(node.lo[axis], p[axis]);
    node.hi[axis] = std::max(node.hi[axis], p[axis]);
  }
}

}  // namespace

ClosestPointTree::ClosestPointTree(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles) {
  if (triangles.empty()) throw InvalidInputError("Closest-point search needs a surface with at least one triangle.");
  const int vertexCount = static_cast<int>(vertices.size());
  std::vector<Vec3> centroids(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int corner : triangles[t]) {
      if (corner < 0 || corner >= vertexCount) {
        throw InvalidInputError("Closest-point search: triangle " + std::to_string(t) + " names vertex " +
                                std::to_string(corner) + " but the surface has " + std::to_string(vertexCount) +
                                " vertices.");
      }
    }
    centroids[t] = (vertices[triangles[t][0]] + vertices[triangles[t][1]] + vertices[triangles[t][2]]) / 3.0;
  }
  std::vector<int> order(triangles.size());
  for (std::size_t t = 0; t < order.size(); ++t) order[t] = static_cast<int>(t);
  nodes_.reserve(2 * triangles.size() / kLeafSize + 2);
  build(order, 0, static_cast<int>(order.size()), centroids);

  corners_.resize(order.size());
  originalIndex_ = order;
  slotOfTriangle_.resize(order.size());
  for (std::size_t slot = 0; slot < order.size(); ++slot) {
    const Triangle& t = triangles[order[slot]];
    corners_[slot] = {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
    slotOfTriangle_[order[slot]] = static_cast<int>(slot);
  }
  // Boxes bottom-up: children always come after their parent, so a reverse sweep suffices.
  for (int i = static_cast<int>(nodes_.size()) - 1; i >= 0; --i) {
    Node& node = nodes_[i];
    for (int axis = 0; axis < 3; ++axis) {
      node.lo[axis] = std::numeric_limits<double>::infinity();
      node.hi[axis] = -std::numeric_limits<double>::infinity();
    }
    if (node.count > 0) {
      for (int slot = node.first; slot < node.first + node.count; ++slot) {
        for (const Vec3& corner : corners_[slot]) extendBox(node, corner);
      }
    } else {
      for (const Node* child : {&nodes_[node.first], &nodes_[node.right]}) {
        extendBox(node, Vec3(child->lo[0], child->lo[1], child->lo[2]));
        extendBox(node, Vec3(child->hi[0], child->hi[1], child->hi[2]));
      }
    }
  }
}

// Builds the subtree of order[begin, end) (median split on the widest axis of the centroids);
// children get larger indices than their parent.
int ClosestPointTree::build(std::vector<int>& order, int begin, int end, const std::vector<Vec3>& centroids) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  if (end - begin <= kLeafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  Eigen::AlignedBox3d centroidBox;
  centroidBox.setEmpty();
  for (int i = begin; i < end; ++i) centroidBox.extend(centroids[order[i]]);
  Eigen::Index axis = 0;
  centroidBox.sizes().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  // Ties are broken by triangle index: a strict total order, so the split is unique.
  std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end, [&](int a, int b) {
    const double ca = centroids[a][axis];
    const double cb = centroids[b][axis];
    return ca < cb || (ca == cb && a < b);
  });
  const int left = build(order, begin, middle, centroids);
  const int right = build(order, middle, end, centroids);
  nodes_[index].first = left;
  nodes_[index].right = right;
  nodes_[index].count = 0;
  return index;
}

void ClosestPointTree::testTriangle(const Vec3& q, int slot, ClosestPointHit& best) const {
  const auto& c = corners_[slot];
  const Vec3 point = nearestPointOnTriangle(q, c[0], c[1], c[2]);
  const double d2 = (point - q).squaredNorm();
  if (d2 < best.squaredDistance) {
    best.squaredDistance = d2;
    best.point = point;
    best.triangle = originalIndex_[slot];
  }
}

ClosestPointHit ClosestPointTree::closestPoint(const Vec3& q, int hintTriangle) const {
  ClosestPointHit best;
  if (hintTriangle >= 0 && hintTriangle < triangleCount()) testTriangle(q, slotOfTriangle_[hintTriangle], best);
  // Depth-first, nearer child first; a subtree is skipped when its box is no nearer than the best so far.
  struct Entry {
    int node;
    double squaredDistance;
  };
  Entry stack[128];
  int top = 0;
  stack[top++] = {0, squaredDistanceToBox(nodes_[0], q)};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.squaredDistance >= best.squaredDistance) continue;
    const Node& node = nodes_[entry.node];
    if (node.count > 0) {
      for (int slot = node.first; slot < node.first + node.count; ++slot) testTriangle(q, slot, best);
      continue;
    }
    const Entry left{node.first, squaredDistanceToBox(nodes_[node.first], q)};
    const Entry right{node.right, squaredDistanceToBox(nodes_[node.right], q)};
    // Push the farther child first so the nearer one is searched first.
    if (left.squaredDistance <= right.squaredDistance) {
      if (right.squaredDistance < best.squaredDistance) stack[top++] = right;
      if (left.squaredDistance < best.squaredDistance) stack[top++] = left;
    } else {
      if (left.squaredDistance < best.squaredDistance) stack[top++] = left;
      if (right.squaredDistance < best.squaredDistance) stack[top++] = right;
    }
  }
  return best;
}

}  // namespace ms
