// CGAL AABB closest-point queries; kept in its own translation unit (CGAL compiles slowly).
#include "core/prepare/component_bridging.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "core/common/errors.h"
#include "core/prepare/mesh_components.h"
#include "core/topology/mesh_edges.h"

namespace ms {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
// Triangles paired with their face id, so a closest-point query tells which face it hit.
struct FaceTriangle {
  Kernel::Triangle_3 triangle;
  int face;
};
struct FacePrimitive {
  using Id = std::vector<FaceTriangle>::const_iterator;
  using Datum = Kernel::Triangle_3;
  using Point = Kernel::Point_3;
  Id id_;
  FacePrimitive() = default;
  explicit FacePrimitive(Id it) : id_(it) {}
  Id id() const { return id_; }
  Datum datum() const { return id_->triangle; }
  Point reference_point() const { return id_->triangle.vertex(0); }
};
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, FacePrimitive>>;

Point toPoint(const Vec3& p) { return Point(p.x(), p.y(), p.z()); }

void requireClosedOriented(const TriangleMesh& mesh) {
  const std::optional<UnpairedEdge> problem = firstUnpairedEdge(mesh, buildMeshEdges(mesh));
  if (problem)
    throw InvalidInputError("Cannot bridge components: the edge " + std::to_string(problem->from) + "-" +
                            std::to_string(problem->to) + " is not shared by exactly two consistently oriented faces.");
}

Vec3 centreOf(const TriangleMesh& mesh, int face) {
  const Triangle& t = mesh.triangles[face];
  return (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
}

}  // namespace

ComponentBridgingResult bridgeComponents(const TriangleMesh& mesh, const Progress& progress) {
  if (mesh.triangles.empty()) throw InvalidInputError("Cannot bridge the components of a mesh without triangles.");
  requireClosedOriented(mesh);
  int count = 0;
  const std::vector<int> component = triangleComponents(mesh, &count);
  std::vector<double> area(count, 0.0);
  for (int f = 0; f < mesh.triangleCount(); ++f) area[component[f]] += triangleArea(mesh, f);
  int main = 0;
  for (int c = 1; c < count; ++c)
    if (area[c] > area[main]) main = c;

  ComponentBridgingResult result;
  result.mesh = mesh;
  std::vector<char> removed(mesh.triangles.size(), 0);
  std::vector<FaceTriangle> mainTriangles;
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    if (component[f] != main) continue;
    const Triangle& t = mesh.triangles[f];
    const Point a = toPoint(mesh.vertices[t[0]]), b = toPoint(mesh.vertices[t[1]]), c = toPoint(mesh.vertices[t[2]]);
    if (!CGAL::collinear(a, b, c)) mainTriangles.push_back({Kernel::Triangle_3(a, b, c), f});
  }
  if (mainTriangles.empty()) throw InvalidInputError("Cannot bridge components: the main component is degenerate.");
  Tree tree(mainTriangles.begin(), mainTriangles.end());
  tree.accelerate_distance_queries();

  for (int c = 0; c < count; ++c) {
    if (c == main) continue;
    progress.step(static_cast<double>(c) / count, "bridging components");
    // The face of this component whose centre is closest to the main component.
    double best = std::numeric_limits<double>::infinity();
    int bestFace = -1, bestMainFace = -1;
    for (int f = 0; f < mesh.triangleCount(); ++f) {
      if (component[f] != c || triangleArea(mesh, f) <= 0.0) continue;
      const auto hit = tree.closest_point_and_primitive(toPoint(centreOf(mesh, f)));
      const double d = CGAL::squared_distance(hit.first, toPoint(centreOf(mesh, f)));
      if (d < best && !removed[hit.second->face]) {
        best = d;
        bestFace = f;
        bestMainFace = hit.second->face;
      }
    }
    if (bestFace < 0) throw InvalidInputError("Cannot bridge component " + std::to_string(c) + ": it is degenerate.");
    removed[bestFace] = removed[bestMainFace] = 1;
    // Tube: ring p = main face corners in order, ring q = the other face reversed, rotated to
    // match p best; faces (p_j, p_j+1, q_j+1) and (p_j, q_j+1, q_j) carry the orientation across.
    const Triangle& a = mesh.triangles[bestMainFace];
    const Triangle& b = mesh.triangles[bestFace];
    const std::array<int, 3> reversed{b[0], b[2], b[1]};
    const Vec3 shift = centreOf(mesh, bestMainFace) - centreOf(mesh, bestFace);
    int bestRotation = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    for (int r = 0; r < 3; ++r) {
      double cost = 0.0;
      for (int j = 0; j < 3; ++j)
        cost += (mesh.vertices[a[j]] - mesh.vertices[reversed[(j + r) % 3]] - shift).squaredNorm();
      if (cost < bestCost) {
        bestCost = cost;
        bestRotation = r;
      }
    }
    for (int j = 0; j < 3; ++j) {
      const int p0 = a[j], p1 = a[(j + 1) % 3];
      const int q0 = reversed[(j + bestRotation) % 3], q1 = reversed[(j + 1 + bestRotation) % 3];
      result.mesh.triangles.push_back({p0, p1, q1});
      result.mesh.triangles.push_back({p0, q1, q0});
    }
    result.bridges.push_back({c, centreOf(mesh, bestFace), centreOf(mesh, bestMainFace),
                              (centreOf(mesh, bestMainFace) - centreOf(mesh, bestFace)).norm()});
  }
  // Drop the faces the tubes replaced, keeping the order of the others.
  std::vector<Triangle> kept;
  kept.reserve(result.mesh.triangles.size());
  for (size_t f = 0; f < result.mesh.triangles.size(); ++f)
    if (f >= removed.size() || !removed[f]) kept.push_back(result.mesh.triangles[f]);
  result.mesh.triangles = std::move(kept);
  progress.step(1.0, "bridging components");
  return result;
}

}  // namespace ms
