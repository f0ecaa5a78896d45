#pragma once
// Exact closest point of a triangle mesh to a query point, through a bounding-volume hierarchy over
// the triangles (axis-aligned boxes, median split on the widest axis of the centroids, nearer child
// first with box-distance pruning). The per-triangle primitive is core/mesh/closest_point_on_triangle.h
// (Ericson, Real-Time Collision Detection, 2005, section 5.1.5). Built once, queried many times:
// a class because the tree is state. The one closest-point tree of the core.
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

// The nearest point found, on triangle `triangle` with barycentric weights of its corners 0, 1, 2.
struct TriangleHit {
  int triangle = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d(1.0, 0.0, 0.0);
  Vec3 point = Vec3::Zero();  // barycentric[0] * corner0 + barycentric[1] * corner1 + barycentric[2] * corner2
  double squaredDistance = std::numeric_limits<double>::infinity();  // |point - query|^2
  double distance() const { return std::sqrt(squaredDistance); }
};

class TriangleBvh {
public:
  // Copies the geometry (the inputs may change or go away afterwards). Throws InvalidInputError for
  // an empty triangle list, a corner index out of range or a non-finite corner, naming the triangle.
  // threads > 1 builds the two halves of a large tree at once (the same tree as on one).
  TriangleBvh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles, int threads = 1);
  explicit TriangleBvh(const TriangleMesh& mesh, int threads = 1) : TriangleBvh(mesh.vertices, mesh.triangles, threads) {}

  // The exact minimum over all triangles t of |p_t - q|^2, where p_t = sum_i w_i corner_i and
  // w = closestPointOnTriangle(q, corners of t): bit for bit what a brute-force loop computes.
  // Among triangles at that same distance the lowest index wins, so the result is independent of
  // the tree's layout and of the hint. hintTriangle (optional; negative or out of range: none) names
  // a triangle probably near q; it only speeds the search up. Throws InvalidInputError for a
  // non-finite q.
  TriangleHit closest(const Vec3& q, int hintTriangle = -1) const;

  // closest(q, hintTriangle).squaredDistance (the same value), faster when several triangles tie
  // (e.g. q on the surface), because no lowest index has to be found among them.
  double squaredDistance(const Vec3& q, int hintTriangle = -1) const;

  // The first triangle a ray meets: the smallest t >= 0 over all triangles of
  // intersectRayTriangle(origin, direction, corners) (core/mesh/ray_triangle.h), two-sided, the
  // lowest index among equal t: what a brute-force loop returns. hit.point = origin + t * direction
  // is replaced by the barycentric combination of the corners (the surface point itself);
  // hit.squaredDistance holds t^2 |direction|^2. nullopt when the ray misses. Throws
  // InvalidInputError for a non-finite origin or direction, or a zero direction.
  std::optional<TriangleHit> firstHit(const Vec3& origin, const Vec3& direction) const;

  int triangleCount() const { return static_cast<int>(corners_.size()); }

private:
  struct Node {
    double lo[3] = {0.0, 0.0, 0.0};  // axis-aligned bounding box of the subtree's corners, slightly enlarged
    double hi[3] = {0.0, 0.0, 0.0};
    int first = 0;   // leaf: first slot in corners_; inner: index of the left child
    int count = 0;   // leaf: number of triangles; 0 for an inner node
    int right = -1;  // inner: index of the right child
  };
  struct Best;
  struct BuildItem;
  // The subtree of items[begin, end) appended to `nodes`, whose first element has index `offset`
  // in the whole tree; returns the subtree root's index. twoThreads: its root's halves at once.
  static int build(std::vector<Node>& nodes, int offset, std::vector<BuildItem>& items, int begin, int end,
                   bool twoThreads);
  static int splitAtMedian(std::vector<BuildItem>& items, int begin, int end);
  template <bool kLowestIndex>
  void search(const Vec3& q, int hintTriangle, Best& best) const;

  std::vector<Node> nodes_;
  std::vector<std::array<Vec3, 3>> corners_;  // triangle corners, in tree order (slots)
  std::vector<int> originalIndex_;            // slot -> input triangle index
  std::vector<int> slotOfTriangle_;           // input triangle index -> slot
};

}  // namespace ms
