#pragma once
// Point location on a triangulated sphere: for a direction q, the triangle of a closed spherical
// mesh whose cone {sum_i mu_i v_i, mu >= 0} contains q, with the barycentric coordinates of the
// point where the ray through q meets the flat triangle (mu / sum mu). These are the coordinates
// that interpolate positions on the original surface, the inverse of sending a surface point with
// barycentric b to normalize(sum_i b_i f(v_i)).
//
// Index: a bounding-volume hierarchy (median split on the longest axis) over the triangles' boxes,
// each grown by the sagitta 1 - dist(origin, plane) so the spherical cap lies inside. Only
// positively oriented triangles (counter-clockwise seen from outside, after the mesh's overall
// orientation) are indexed: with folds the positive ones still cover the sphere. Points on edges and
// vertices are accepted with a barycentric tolerance; the search stops at the first triangle that
// holds q with every coordinate above 1e-9 (in a fold-free triangulation the only one), otherwise the
// candidate with the largest smallest coordinate wins (ties: lowest triangle index). The traversal
// order is fixed, so the answer is deterministic. A point inside no indexed triangle (rounding at cracks or degenerate slivers) goes
// to a counted fallback: the nearest triangle by angle, accepted only within `fallbackTolerance`.
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct SphereLocation {
  int triangle = -1;
  Vec3 barycentric = Vec3::Zero();  // >= 0, sums to 1, in the input triangle's corner order
  bool fallback = false;            // found by the nearest-triangle search
  double distance = 0.0;            // fallback only: angle (rad) from q to the triangle
};

struct SpherePointLocatorOptions {
  double barycentricTolerance = 1e-12;  // a point this far outside an edge still counts as inside
  double fallbackTolerance = 1e-9;      // rad: largest accepted fallback distance
  int leafSize = 4;
};

class SpherePointLocator {
public:
  // `vertices` are the unit sphere positions (h(M)), `triangles` the mesh's triangles.
  // Throws InvalidInputError for an empty mesh or out-of-range indices.
  SpherePointLocator(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles,
                     const SpherePointLocatorOptions& options = {});

  // Throws NumericalError when no triangle lies within fallbackTolerance of q.
  SphereLocation locate(const Vec3& q) const;

  int indexedTriangles() const { return static_cast<int>(order_.size()); }
  int skippedTriangles() const { return static_cast<int>(triangles_.size()) - indexedTriangles(); }

private:
  struct Node {
    Vec3 min = Vec3::Zero(), max = Vec3::Zero();
    int first = 0;   // leaf: first entry of order_; inner: index of the right child
    int count = 0;   // leaf: number of triangles; inner: 0
  };
  struct Corners {
    Vec3 edgeNormal[3];  // (v1 x v2), (v2 x v0), (v0 x v1), oriented
  };
  int build(int begin, int end, std::vector<Vec3>& boxMin, std::vector<Vec3>& boxMax, std::vector<Vec3>& centroid);
  SphereLocation nearestFallback(const Vec3& q) const;

  SpherePointLocatorOptions options_;
  std::vector<Vec3> vertices_;
  std::vector<Triangle> triangles_;  // oriented counter-clockwise seen from outside
  bool flipped_ = false;             // the input was oriented inward: corners 1 and 2 swapped
  std::vector<Corners> corners_;     // per triangle
  std::vector<int> order_;           // indexed triangles in leaf order
  std::vector<Node> nodes_;
};

}  // namespace ms
