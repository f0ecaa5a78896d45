#include "core/correspondence/sphere_point_locator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/common/errors.h"

namespace ms {
namespace {

// Barycentric margin beyond which a point is taken as interior and the search stops.
constexpr double kInteriorMargin = 1e-9;

// Closest point of triangle (a, b, c) to p as barycentric coordinates (Ericson, Real-Time
// Collision Detection, 2005, Sec. 5.1.5).
Vec3 closestBarycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

}  // namespace

SpherePointLocator::SpherePointLocator(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles,
                                       const SpherePointLocatorOptions& options)
    : options_(options), vertices_(vertices), triangles_(triangles) {
  if (vertices_.empty() || triangles_.empty()) throw InvalidInputError("Sphere point location needs a non-empty mesh.");
  const int n = static_cast<int>(vertices_.size());
  double orientation = 0.0;
  for (size_t t = 0; t < triangles_.size(); ++t) {
    for (int i : triangles_[t])
      if (i < 0 || i >= n)
        throw InvalidInputError("Sphere point location: triangle " + std::to_string(t) + " refers to vertex " +
                                std::to_string(i) + " of " + std::to_string(n) + ".");
    const Triangle& f = triangles_[t];
    orientation += vertices_[f[0]].cross(vertices_[f[1]]).dot(vertices_[f[2]]);
  }
  // The whole mesh may be oriented inward: then every triangle is read the other way round.
  flipped_ = orientation < 0.0;
  if (flipped_)
    for (Triangle& f : triangles_) std::swap(f[1], f[2]);

  corners_.resize(triangles_.size());
  std::vector<Vec3> boxMin, boxMax, centroid;
  for (size_t t = 0; t < triangles_.size(); ++t) {
    const Vec3& a = vertices_[triangles_[t][0]];
    const Vec3& b = vertices_[triangles_[t][1]];
    const Vec3& c = vertices_[triangles_[t][2]];
    Corners& k = corners_[t];
    k.edgeNormal[0] = b.cross(c);
    k.edgeNormal[1] = c.cross(a);
    k.edgeNormal[2] = a.cross(b);
    const double det = k.edgeNormal[0].dot(a);
    if (!(det > 0.0)) continue;  // degenerate or folded: covered by the positive triangles
    const double twiceArea = (b - a).cross(c - a).norm();
    const double sagitta = std::clamp(1.0 - det / twiceArea, 0.0, 1.0) + 1e-9;
    order_.push_back(static_cast<int>(t));
    boxMin.push_back(a.cwiseMin(b).cwiseMin(c) - Vec3::Constant(sagitta));
    boxMax.push_back(a.cwiseMax(b).cwiseMax(c) + Vec3::Constant(sagitta));
    centroid.push_back((a + b + c) / 3.0);
  }
  if (order_.empty()) throw InvalidInputError("Sphere point location: no triangle is positively oriented.");
  // Boxes are addressed by position in order_ while building; keep them aligned with it.
  std::vector<int> slot(order_.size());
  for (size_t i = 0; i < slot.size(); ++i) slot[i] = static_cast<int>(i);
  std::vector<int> triangleOfSlot = order_;
  order_ = slot;
  nodes_.reserve(2 * order_.size() / std::max(1, options_.leafSize) + 2);
  build(0, static_cast<int>(order_.size()), boxMin, boxMax, centroid);
  for (int& entry : order_) entry = triangleOfSlot[entry];
}

int SpherePointLocator::build(int begin, int end, std::vector<Vec3>& boxMin, std::vector<Vec3>& boxMax,
                              std::vector<Vec3>& centroid) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  Vec3 clo = lo, chi = hi;
  for (int i = begin; i < end; ++i) {
    lo = lo.cwiseMin(boxMin[order_[i]]);
    hi = hi.cwiseMax(boxMax[order_[i]]);
    clo = clo.cwiseMin(centroid[order_[i]]);
    chi = chi.cwiseMax(centroid[order_[i]]);
  }
  nodes_[index].min = lo;
  nodes_[index].max = hi;
  if (end - begin <= options_.leafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  int axis = 0;
  const Vec3 extent = chi - clo;
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  const int mid = begin + (end - begin) / 2;
  // Ties broken by slot so the split (and hence the tree) is fully determined by the input.
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
    const double ca = centroid[a][axis], cb = centroid[b][axis];
    return ca < cb || (ca == cb && a < b);
  });
  build(begin, mid, boxMin, boxMax, centroid);
  nodes_[index].first = build(mid, end, boxMin, boxMax, centroid);
  nodes_[index].count = 0;
  return index;
}

SphereLocation SpherePointLocator::locate(const Vec3& direction) const {
  const Vec3 q = direction.normalized();
  SphereLocation best;
  double bestMin = -options_.barycentricTolerance;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if ((q.array() < node.min.array()).any() || (q.array() > node.max.array()).any()) continue;
    if (node.count == 0) {
      const int self = static_cast<int>(&node - nodes_.data());
      stack[top++] = node.first;
      stack[top++] = self + 1;
      continue;
    }
    for (int i = node.first; i < node.first + node.count; ++i) {
      const int t = order_[i];
      const Corners& k = corners_[t];
      const Vec3 d(k.edgeNormal[0].dot(q), k.edgeNormal[1].dot(q), k.edgeNormal[2].dot(q));
      const double total = d.sum();
      if (!(total > 0.0)) continue;
      const Vec3 lambda = d / total;
      const double smallest = lambda.minCoeff();
      if (smallest > bestMin || (smallest == bestMin && best.triangle >= 0 && t < best.triangle)) {
        bestMin = smallest;
        best.triangle = t;
        best.barycentric = lambda;
      }
      // Clearly inside: in a fold-free triangulation no other positive triangle can contain q.
      if (smallest > kInteriorMargin) {
        top = 0;
        break;
      }
    }
  }
  if (best.triangle < 0) best = nearestFallback(q);
  best.barycentric = best.barycentric.cwiseMax(0.0);
  best.barycentric /= best.barycentric.sum();
  if (flipped_) std::swap(best.barycentric[1], best.barycentric[2]);
  return best;
}

SphereLocation SpherePointLocator::nearestFallback(const Vec3& q) const {
  SphereLocation best;
  best.fallback = true;
  best.distance = std::numeric_limits<double>::infinity();
  for (const int t : order_) {
    const Triangle& f = triangles_[t];
    const Vec3& a = vertices_[f[0]];
    const Vec3& b = vertices_[f[1]];
    const Vec3& c = vertices_[f[2]];
    const Vec3 lambda = closestBarycentric(q, a, b, c);
    const Vec3 p = lambda[0] * a + lambda[1] * b + lambda[2] * c;
    const double angle = std::atan2(p.cross(q).norm(), p.dot(q));
    if (angle < best.distance) {
      best.distance = angle;
      best.triangle = t;
      best.barycentric = lambda;
    }
  }
  if (!(best.distance <= options_.fallbackTolerance)) {
    std::ostringstream message;
    message << "Sphere point location: the direction (" << q.x() << ", " << q.y() << ", " << q.z()
            << ") lies in no triangle; the nearest is " << best.distance << " rad away (tolerance "
            << options_.fallbackTolerance << "). The spherical mesh has a hole or an overlap.";
    throw NumericalError(message.str());
  }
  return best;
}

}  // namespace ms
