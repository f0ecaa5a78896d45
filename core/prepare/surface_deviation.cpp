// CGAL AABB-tree closest-point queries; kept in its own translation unit (CGAL compiles slowly).
#include "core/prepare/surface_deviation.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/common/errors.h"

namespace ms {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle3 = Kernel::Triangle_3;
using TriangleList = std::vector<Triangle3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleList::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point toPoint(const Vec3& p) { return Point(p.x(), p.y(), p.z()); }

TriangleList trianglesOf(const TriangleMesh& mesh) {
  TriangleList list;
  list.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    const Point a = toPoint(mesh.vertices[t[0]]), b = toPoint(mesh.vertices[t[1]]), c = toPoint(mesh.vertices[t[2]]);
    if (CGAL::collinear(a, b, c)) continue;  // degenerate faces have no closest point of their own
    list.emplace_back(a, b, c);
  }
  return list;
}

// Distances from the referenced vertices and the triangle centroids of `from` to the surface `to`.
std::vector<double> distancesToSurface(const TriangleMesh& from, const TriangleMesh& to, const Progress& progress,
                                       const char* stage) {
  const TriangleList triangles = trianglesOf(to);
  if (triangles.empty()) throw InvalidInputError("Cannot measure a deviation to a mesh without non-degenerate triangles.");
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();
  std::vector<char> referenced(from.vertices.size(), 0);
  for (const Triangle& t : from.triangles)
    for (int v : t) referenced[v] = 1;
  std::vector<double> distances;
  distances.reserve(from.vertices.size() + from.triangles.size());
  const double total = static_cast<double>(from.vertices.size() + from.triangles.size());
  for (size_t v = 0; v < from.vertices.size(); ++v) {
    if (!referenced[v]) continue;
    if ((v & 4095) == 0) progress.step(static_cast<double>(v) / total, stage);
    distances.push_back(std::sqrt(tree.squared_distance(toPoint(from.vertices[v]))));
  }
  // Triangle centroids too: they see what vertices miss (a long thin tube, a large flat cap).
  for (size_t f = 0; f < from.triangles.size(); ++f) {
    if ((f & 4095) == 0) progress.step(static_cast<double>(from.vertices.size() + f) / total, stage);
    const Triangle& t = from.triangles[f];
    const Vec3 centroid = (from.vertices[t[0]] + from.vertices[t[1]] + from.vertices[t[2]]) / 3.0;
    distances.push_back(std::sqrt(tree.squared_distance(toPoint(centroid))));
  }
  return distances;
}

}  // namespace

SurfaceDeviation measureSurfaceDeviation(const TriangleMesh& reference, const TriangleMesh& result,
                                         const Progress& progress) {
  if (reference.triangles.empty() || result.triangles.empty())
    throw InvalidInputError("Cannot measure the deviation between surfaces when one has no triangles.");
  SurfaceDeviation deviation;
  deviation.referenceDiagonal = boundingBox(reference).diagonal();
  std::vector<double> forward = distancesToSurface(reference, result, progress.sub(0.0, 0.5), "measuring deviation");
  std::vector<double> backward = distancesToSurface(result, reference, progress.sub(0.5, 1.0), "measuring deviation");
  std::vector<double> pooled = forward;
  pooled.insert(pooled.end(), backward.begin(), backward.end());
  deviation.referenceToResult = summarizeDistances(forward);
  deviation.resultToReference = summarizeDistances(backward);
  deviation.twoSided = summarizeDistances(pooled);
  return deviation;
}

}  // namespace ms
