// CGAL isotropic remeshing; kept in its own translation unit (CGAL compiles slowly).
#include "core/prepare/remesh_surface.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <sstream>
#include <vector>

#include "core/common/errors.h"

namespace ms {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

}  // namespace

RemeshResult remeshSurface(const TriangleMesh& mesh, const RemeshOptions& options, const Progress& progress) {
  if (!(options.targetEdgeLength > 0.0))
    throw InvalidInputError("Isotropic remeshing needs a positive target edge length.");
  if (options.iterations < 1) throw InvalidInputError("Isotropic remeshing needs at least one iteration.");
  // An equilateral triangle of side L has area sqrt(3)/4 L^2: estimate the result's size first.
  const double expectedTriangles = surfaceArea(mesh) / (0.4330127 * options.targetEdgeLength * options.targetEdgeLength);
  if (expectedTriangles > 2.0e7) {
    std::ostringstream message;
    message << "An edge length of " << options.targetEdgeLength << " would give about " << expectedTriangles
            << " triangles; choose a longer one.";
    throw InvalidInputError(message.str());
  }
  progress.step(0.0, "remeshing");

  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> handles;
  handles.reserve(mesh.vertices.size());
  for (const Vec3& p : mesh.vertices) handles.push_back(sm.add_vertex(Point(p.x(), p.y(), p.z())));
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (sm.add_face(handles[t[0]], handles[t[1]], handles[t[2]]) == SurfaceMesh::null_face())
      throw InvalidInputError("Cannot remesh: triangle " + std::to_string(f) +
                              " makes the mesh non-manifold (repair it first).");
  }
  if (!CGAL::is_closed(sm)) throw InvalidInputError("Cannot remesh: the surface has holes (repair it first).");

  RemeshResult result;
  result.verticesBefore = mesh.vertexCount();
  // All iterations in one call: each call projects onto its own input, so separate calls would drift.
  PMP::isotropic_remeshing(faces(sm), options.targetEdgeLength, sm,
                           CGAL::parameters::number_of_iterations(options.iterations));
  progress.step(0.9, "remeshing");
  sm.collect_garbage();

  std::vector<int> index(sm.number_of_vertices(), -1);
  for (SurfaceMesh::Vertex_index v : sm.vertices()) {
    index[v.idx()] = result.mesh.vertexCount();
    const Point& p = sm.point(v);
    result.mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  double edgeSum = 0.0;
  for (SurfaceMesh::Edge_index e : sm.edges())
    edgeSum += std::sqrt(CGAL::squared_distance(sm.point(sm.vertex(e, 0)), sm.point(sm.vertex(e, 1))));
  result.meanEdgeLengthAfter = sm.number_of_edges() > 0 ? edgeSum / static_cast<double>(sm.number_of_edges()) : 0.0;
  for (SurfaceMesh::Face_index f : sm.faces()) {
    Triangle t{};
    int k = 0;
    for (SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[k++] = index[v.idx()];
    result.mesh.triangles.push_back(t);
  }
  result.verticesAfter = result.mesh.vertexCount();
  progress.step(1.0, "remeshing");
  return result;
}

}  // namespace ms
