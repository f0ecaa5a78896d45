#pragma once
// Exact closest point on a triangle mesh, through a bounding-volume hierarchy built once per mesh.
// Closest point on a triangle: Ericson, Real-Time Collision Detection (2005), section 5.1.5.
#include <vector>

#include "core/landmarks/surface_point.h"
#include "core/mesh/closest_point_on_triangle.h"  // closestPointOnTriangle
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct ClosestPointResult {
  SurfacePoint surface;           // triangle + barycentric weights of the closest point
  Vec3 position = Vec3::Zero();   // the closest point itself
  double distance = 0.0;          // from the query point
};

// Axis-aligned bounding-box tree over the triangles. Holds a reference to the mesh: the mesh must
// outlive the tree and stay unchanged. Deterministic: ties are broken by the lower triangle index.
class TriangleBvh {
public:
  // Throws InvalidInputError on an empty mesh or an out-of-range vertex index.
  explicit TriangleBvh(const TriangleMesh& mesh);

  ClosestPointResult closest(const Vec3& query) const;

private:
  struct Node {
    Eigen::Vector3d boxMin, boxMax;
    int first = 0;   // leaf: range in order_; inner: index of the left child (right = left + 1)
    int count = 0;   // > 0 for a leaf
  };
  void build(int nodeIndex, int first, int count, const std::vector<Vec3>& centroids);

  const TriangleMesh& mesh_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

// One-off query (builds a tree each call; use TriangleBvh for many queries on the same mesh).
ClosestPointResult closestSurfacePoint(const TriangleMesh& mesh, const Vec3& point);


}  // namespace ms
