#include "core/mesh/triangle_bvh.h"

#include <algorithm>
#include <string>
#include <thread>

#include "core/common/errors.h"
#include "core/mesh/closest_point_on_triangle.h"
#include "core/mesh/ray_triangle.h"

namespace ms {
namespace {

constexpr int kLeafSize = 4;
constexpr int kMaxDepth = 128;  // the median split halves every range: depth ~ log2(n / kLeafSize) + 1

// The boxes are enlarged by this fraction of the largest corner coordinate: a point evaluated from
// barycentric weights (a few roundings) then still lies inside the box of its triangle, so the
// computed box distance never exceeds the computed triangle distance and pruning never drops a
// triangle that brute force would pick.
constexpr double kBoxSlack = 1e-12;

template <typename Node>
inline double squaredDistanceToBox(const Node& node, const Vec3& q) {
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double outside = q[axis] < node.lo[axis] ? node.lo[axis] - q[axis]
                                                   : (q[axis] > node.hi[axis] ? q[axis] - node.hi[axis] : 0.0);
    sum += outside * outside;
  }
  return sum;
}

template <typename Node>
inline void extendBox(Node& node, const Vec3& p) {
  for (int axis = 0; axis < 3; ++axis) {
    node.lo[axis] = std::min(node.lo[axis], p[axis]);
    node.hi[axis] = std::max(node.hi[axis], p[axis]);
  }
}

// Entry parameter of the ray into the box (slab test), or +infinity when it misses the box or the
// box lies wholly behind the origin.
template <typename Node>
inline double rayEntry(const Node& node, const Vec3& origin, const Vec3& inverseDirection) {
  double enter = 0.0;
  double leave = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    double t0 = (node.lo[axis] - origin[axis]) * inverseDirection[axis];
    double t1 = (node.hi[axis] - origin[axis]) * inverseDirection[axis];
    if (std::isnan(t0) || std::isnan(t1)) {  // direction 0 on this axis with the origin on a slab plane
      if (origin[axis] < node.lo[axis] || origin[axis] > node.hi[axis]) return std::numeric_limits<double>::infinity();
      continue;
    }
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  return enter <= leave ? enter : std::numeric_limits<double>::infinity();
}

}  // namespace

struct TriangleBvh::Best {
  double squaredDistance = std::numeric_limits<double>::infinity();
  int triangle = std::numeric_limits<int>::max();  // input index; the maximum so that any tie replaces it
  Eigen::Vector3d barycentric = Eigen::Vector3d(1.0, 0.0, 0.0);
  Vec3 point = Vec3::Zero();

  // The brute-force step for one triangle; the tree only decides which triangles get here.
  template <bool kLowestIndex>
  void consider(const std::array<Vec3, 3>& c, int index, const Vec3& q) {
    const Eigen::Vector3d w = closestPointOnTriangle(q, c[0], c[1], c[2]);
    const Vec3 p = w[0] * c[0] + w[1] * c[1] + w[2] * c[2];
    const double d2 = (p - q).squaredNorm();
    if (d2 < squaredDistance || (kLowestIndex && d2 == squaredDistance && index < triangle)) {
      squaredDistance = d2;
      triangle = index;
      barycentric = w;
      point = p;
    }
  }
};

// The split works on the centroids themselves, not on indices into them: the partitions touch
// memory in order.
struct TriangleBvh::BuildItem {
  Vec3 centroid;
  int triangle;
};

// items[begin, end) split at their median centroid along the axis of the centroids' largest extent
// (ties broken by triangle index: a strict total order, so the split is unique); returns the middle.
int TriangleBvh::splitAtMedian(std::vector<BuildItem>& items, int begin, int end) {
  Vec3 lo = items[begin].centroid, hi = lo;
  for (int i = begin + 1; i < end; ++i) {
    lo = lo.cwiseMin(items[i].centroid);
    hi = hi.cwiseMax(items[i].centroid);
  }
  const Vec3 extent = hi - lo;
  int axis = 0;
  if (extent[1] > extent[axis]) axis = 1;
  if (extent[2] > extent[axis]) axis = 2;
  const int middle = begin + (end - begin) / 2;
  std::nth_element(items.begin() + begin, items.begin() + middle, items.begin() + end,
                   [axis](const BuildItem& a, const BuildItem& b) {
                     const double ca = a.centroid[axis];
                     const double cb = b.centroid[axis];
                     return ca < cb || (ca == cb && a.triangle < b.triangle);
                   });
  return middle;
}

namespace {

// Below this many triangles a second thread costs more than it saves.
constexpr int kParallelBuildMinimum = 200000;

// How many nodes the tree of `count` triangles has: it depends on the count alone.
int nodeCount(int count) { return count <= kLeafSize ? 1 : 1 + nodeCount(count / 2) + nodeCount(count - count / 2); }

}  // namespace

TriangleBvh::TriangleBvh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles, int threads) {
  if (triangles.empty()) throw InvalidInputError("Closest-point search needs a surface with at least one triangle.");
  const int vertexCount = static_cast<int>(vertices.size());
  std::vector<BuildItem> items(triangles.size());
  double largestCoordinate = 0.0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int corner : triangles[t]) {
      if (corner < 0 || corner >= vertexCount) {
        throw InvalidInputError("Closest-point search: triangle " + std::to_string(t) + " names vertex " +
                                std::to_string(corner) + " but the surface has " + std::to_string(vertexCount) +
                                " vertices.");
      }
      if (!vertices[corner].allFinite()) {
        throw InvalidInputError("Closest-point search: vertex " + std::to_string(corner) + " of triangle " +
                                std::to_string(t) + " has a non-finite coordinate.");
      }
      largestCoordinate = std::max(largestCoordinate, vertices[corner].cwiseAbs().maxCoeff());
    }
    items[t] = {(vertices[triangles[t][0]] + vertices[triangles[t][1]] + vertices[triangles[t][2]]) / 3.0, static_cast<int>(t)};
  }
  const int count = static_cast<int>(items.size());
  nodes_.reserve(static_cast<std::size_t>(nodeCount(count)));
  build(nodes_, 0, items, 0, count, threads > 1 && count >= kParallelBuildMinimum);
  std::vector<int> order(items.size());
  for (std::size_t slot = 0; slot < items.size(); ++slot) order[slot] = items[slot].triangle;

  corners_.resize(order.size());
  originalIndex_ = order;
  slotOfTriangle_.resize(order.size());
  for (std::size_t slot = 0; slot < order.size(); ++slot) {
    const Triangle& t = triangles[order[slot]];
    corners_[slot] = {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
    slotOfTriangle_[order[slot]] = static_cast<int>(slot);
  }
  // Boxes bottom-up: children always come after their parent, so a reverse sweep suffices.
  const double slack = kBoxSlack * largestCoordinate;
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
      for (int axis = 0; axis < 3; ++axis) {
        node.lo[axis] -= slack;
        node.hi[axis] += slack;
      }
    } else {
      for (const Node* child : {&nodes_[node.first], &nodes_[node.right]}) {
        extendBox(node, Vec3(child->lo[0], child->lo[1], child->lo[2]));
        extendBox(node, Vec3(child->hi[0], child->hi[1], child->hi[2]));
      }
    }
  }
}

// Median split on the widest axis of the centroids; children get larger indices than their parent
// (pre-order). On two threads the right subtree is built beside the left into its own list, at the
// indices it will have after the left one, so the tree is the one-thread tree.
int TriangleBvh::build(std::vector<Node>& nodes, int offset, std::vector<BuildItem>& items, int begin, int end,
                       bool twoThreads) {
  const int local = static_cast<int>(nodes.size());
  nodes.emplace_back();
  if (end - begin <= kLeafSize) {
    nodes[local].first = begin;
    nodes[local].count = end - begin;
    return offset + local;
  }
  const int middle = splitAtMedian(items, begin, end);
  int left = 0, right = 0;
  if (twoThreads) {
    std::vector<Node> rightNodes;
    const int rightOffset = offset + local + 1 + nodeCount(middle - begin);
    std::thread rightBuilder([&] { right = build(rightNodes, rightOffset, items, middle, end, false); });
    left = build(nodes, offset, items, begin, middle, false);
    rightBuilder.join();
    nodes.insert(nodes.end(), rightNodes.begin(), rightNodes.end());
  } else {
    left = build(nodes, offset, items, begin, middle, false);
    right = build(nodes, offset, items, middle, end, false);
  }
  nodes[local].first = left;
  nodes[local].right = right;
  nodes[local].count = 0;
  return offset + local;
}

// Depth-first, nearer child first. A subtree is skipped when its box is farther than the best so far
// (kLowestIndex: it could still hold a tie with a lower index, so only strictly farther) or no nearer
// (distance only: a tie cannot change the distance).
template <bool kLowestIndex>
void TriangleBvh::search(const Vec3& q, int hintTriangle, Best& best) const {
  if (!q.allFinite()) throw InvalidInputError("Closest-point search: the query point has a non-finite coordinate.");
  const auto prunable = [&best](double boxDistance) {
    return kLowestIndex ? boxDistance > best.squaredDistance : boxDistance >= best.squaredDistance;
  };
  if (hintTriangle >= 0 && hintTriangle < triangleCount())
    best.consider<kLowestIndex>(corners_[slotOfTriangle_[hintTriangle]], hintTriangle, q);
  struct Entry {
    int node;
    double squaredDistance;
  };
  Entry stack[kMaxDepth];
  int top = 0;
  stack[top++] = {0, squaredDistanceToBox(nodes_[0], q)};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (prunable(entry.squaredDistance)) continue;
    const Node& node = nodes_[entry.node];
    if (node.count > 0) {
      for (int slot = node.first; slot < node.first + node.count; ++slot)
        best.consider<kLowestIndex>(corners_[slot], originalIndex_[slot], q);
      continue;
    }
    const Entry left{node.first, squaredDistanceToBox(nodes_[node.first], q)};
    const Entry right{node.right, squaredDistanceToBox(nodes_[node.right], q)};
    // Push the farther child first so the nearer one is searched first.
    const Entry& nearer = left.squaredDistance <= right.squaredDistance ? left : right;
    const Entry& farther = left.squaredDistance <= right.squaredDistance ? right : left;
    if (!prunable(farther.squaredDistance)) stack[top++] = farther;
    if (!prunable(nearer.squaredDistance)) stack[top++] = nearer;
  }
}

TriangleHit TriangleBvh::closest(const Vec3& q, int hintTriangle) const {
  Best best;
  search<true>(q, hintTriangle, best);
  TriangleHit hit;
  hit.triangle = best.triangle;
  hit.barycentric = best.barycentric;
  hit.point = best.point;
  hit.squaredDistance = best.squaredDistance;
  return hit;
}

double TriangleBvh::squaredDistance(const Vec3& q, int hintTriangle) const {
  Best best;
  search<false>(q, hintTriangle, best);
  return best.squaredDistance;
}

// Depth-first, the child the ray enters first searched first; a subtree whose box the ray enters
// beyond the best t so far cannot hold the answer (ties: entering exactly at the best t can, for a
// lower index). The boxes carry kBoxSlack, so a triangle's hit never lies outside its box.
std::optional<TriangleHit> TriangleBvh::firstHit(const Vec3& origin, const Vec3& direction) const {
  if (!origin.allFinite() || !direction.allFinite() || direction.squaredNorm() == 0.0) {
    throw InvalidInputError("Ray query: the ray's origin or direction is not finite, or the direction is zero.");
  }
  const Vec3 inverseDirection(1.0 / direction[0], 1.0 / direction[1], 1.0 / direction[2]);
  double bestT = std::numeric_limits<double>::infinity();
  int bestSlot = -1;
  int bestTriangle = std::numeric_limits<int>::max();
  Eigen::Vector3d bestWeights(1.0, 0.0, 0.0);
  struct Entry {
    int node;
    double enter;
  };
  Entry stack[kMaxDepth];
  int top = 0;
  stack[top++] = {0, rayEntry(nodes_[0], origin, inverseDirection)};
  // A box the ray misses has entry +infinity and is never searched, also before the first hit.
  const auto searchable = [&bestT](double enter) { return enter != std::numeric_limits<double>::infinity() && enter <= bestT; };
  while (top > 0) {
    const Entry entry = stack[--top];
    if (!searchable(entry.enter)) continue;
    const Node& node = nodes_[entry.node];
    if (node.count > 0) {
      for (int slot = node.first; slot < node.first + node.count; ++slot) {
        const auto& c = corners_[slot];
        const auto hit = intersectRayTriangle(origin, direction, c[0], c[1], c[2]);
        if (!hit) continue;
        const int index = originalIndex_[slot];
        if (hit->t < bestT || (hit->t == bestT && index < bestTriangle)) {
          bestT = hit->t;
          bestSlot = slot;
          bestTriangle = index;
          bestWeights = hit->barycentric;
        }
      }
      continue;
    }
    const Entry left{node.first, rayEntry(nodes_[node.first], origin, inverseDirection)};
    const Entry right{node.right, rayEntry(nodes_[node.right], origin, inverseDirection)};
    const Entry& nearer = left.enter <= right.enter ? left : right;
    const Entry& farther = left.enter <= right.enter ? right : left;
    if (searchable(farther.enter)) stack[top++] = farther;
    if (searchable(nearer.enter)) stack[top++] = nearer;
  }
  if (bestSlot < 0) return std::nullopt;
  const auto& c = corners_[bestSlot];
  TriangleHit hit;
  hit.triangle = bestTriangle;
  hit.barycentric = bestWeights;
  hit.point = bestWeights[0] * c[0] + bestWeights[1] * c[1] + bestWeights[2] * c[2];
  hit.squaredDistance = bestT * bestT * direction.squaredNorm();
  return hit;
}

}  // namespace ms
