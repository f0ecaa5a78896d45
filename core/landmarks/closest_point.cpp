#include "core/landmarks/closest_point.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "core/common/errors.h"
#include "core/mesh/closest_point_on_triangle.h"

namespace ms {
namespace {

constexpr int kLeafSize = 4;

double boxDistanceSquared(const Vec3& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double below = lo[k] - p[k], above = p[k] - hi[k];
    if (below > 0.0) d2 += below * below;
    else if (above > 0.0) d2 += above * above;
  }
  return d2;
}

}  // namespace

TriangleBvh::TriangleBvh(const TriangleMesh& mesh) : mesh_(mesh) {
  if (mesh.triangles.empty()) throw InvalidInputError("Cannot find closest points on a mesh without triangles.");
  const int n = mesh.triangleCount();
  std::vector<Vec3> centroids(static_cast<size_t>(n));
  for (int t = 0; t < n; ++t) {
    const Triangle& tri = mesh.triangles[static_cast<size_t>(t)];
    for (int corner : tri)
      if (corner < 0 || corner >= mesh.vertexCount())
        throw InvalidInputError("Triangle " + std::to_string(t) + " refers to vertex " + std::to_string(corner) +
                                " of a mesh with " + std::to_string(mesh.vertexCount()) + " vertices.");
    centroids[static_cast<size_t>(t)] =
        (mesh.vertices[static_cast<size_t>(tri[0])] + mesh.vertices[static_cast<size_t>(tri[1])] +
         mesh.vertices[static_cast<size_t>(tri[2])]) / 3.0;
  }
  order_.resize(static_cast<size_t>(n));
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(static_cast<size_t>(2 * (n / kLeafSize + 1)));
  nodes_.emplace_back();
  build(0, 0, n, centroids);
}

void TriangleBvh::build(int nodeIndex, int first, int count, const std::vector<Vec3>& centroids) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  Eigen::Vector3d centroidLo = lo, centroidHi = hi;
  for (int i = first; i < first + count; ++i) {
    const int t = order_[static_cast<size_t>(i)];
    for (int corner : mesh_.triangles[static_cast<size_t>(t)]) {
      lo = lo.cwiseMin(mesh_.vertices[static_cast<size_t>(corner)]);
      hi = hi.cwiseMax(mesh_.vertices[static_cast<size_t>(corner)]);
    }
    centroidLo = centroidLo.cwiseMin(centroids[static_cast<size_t>(t)]);
    centroidHi = centroidHi.cwiseMax(centroids[static_cast<size_t>(t)]);
  }
  Node& node = nodes_[static_cast<size_t>(nodeIndex)];
  node.boxMin = lo;
  node.boxMax = hi;
  if (count <= kLeafSize) {
    node.first = first;
    node.count = count;
    return;
  }
  int axis = 0;
  const Eigen::Vector3d extent = centroidHi - centroidLo;
  if (extent[1] > extent[axis]) axis = 1;
  if (extent[2] > extent[axis]) axis = 2;
  // Median split under a total order (coordinate, then index): the same sets on every platform.
  const int half = count / 2;
  auto begin = order_.begin() + first;
  std::nth_element(begin, begin + half, begin + count, [&](int x, int y) {
    const double cx = centroids[static_cast<size_t>(x)][axis], cy = centroids[static_cast<size_t>(y)][axis];
    return cx < cy || (cx == cy && x < y);
  });
  const int left = static_cast<int>(nodes_.size());
  node.first = left;
  node.count = 0;
  nodes_.emplace_back();  // invalidates `node`
  nodes_.emplace_back();
  build(left, first, half, centroids);
  build(left + 1, first + half, count - half, centroids);
}

ClosestPointResult TriangleBvh::closest(const Vec3& query) const {
  double bestD2 = std::numeric_limits<double>::infinity();
  int bestTriangle = -1;
  Eigen::Vector3d bestWeights(1.0, 0.0, 0.0);
  std::vector<int> stack;
  stack.reserve(64);
  stack.push_back(0);
  while (!stack.empty()) {
    const Node& node = nodes_[static_cast<size_t>(stack.back())];
    stack.pop_back();
    if (boxDistanceSquared(query, node.boxMin, node.boxMax) > bestD2) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int t = order_[static_cast<size_t>(i)];
        const Triangle& tri = mesh_.triangles[static_cast<size_t>(t)];
        const Vec3& a = mesh_.vertices[static_cast<size_t>(tri[0])];
        const Vec3& b = mesh_.vertices[static_cast<size_t>(tri[1])];
        const Vec3& c = mesh_.vertices[static_cast<size_t>(tri[2])];
        const Eigen::Vector3d weights = closestPointOnTriangle(query, a, b, c);
        const double d2 = (weights[0] * a + weights[1] * b + weights[2] * c - query).squaredNorm();
        if (d2 < bestD2 || (d2 == bestD2 && t < bestTriangle)) {
          bestD2 = d2;
          bestTriangle = t;
          bestWeights = weights;
        }
      }
      continue;
    }
    const Node& left = nodes_[static_cast<size_t>(node.first)];
    const Node& right = nodes_[static_cast<size_t>(node.first + 1)];
    const double dl = boxDistanceSquared(query, left.boxMin, left.boxMax);
    const double dr = boxDistanceSquared(query, right.boxMin, right.boxMax);
    // Push the farther child first so the nearer one is visited first.
    if (dl <= dr) {
      stack.push_back(node.first + 1);
      stack.push_back(node.first);
    } else {
      stack.push_back(node.first);
      stack.push_back(node.first + 1);
    }
  }
  ClosestPointResult result;
  result.surface.triangle = bestTriangle;
  result.surface.barycentric = bestWeights;
  result.position = evaluateSurfacePoint(mesh_, result.surface);
  result.distance = (result.position - query).norm();
  return result;
}

ClosestPointResult closestSurfacePoint(const TriangleMesh& mesh, const Vec3& point) {
  return TriangleBvh(mesh).closest(point);
}

}  // namespace ms
