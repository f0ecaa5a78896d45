// CGAL 3D alpha wrapping; kept in its own translation unit (CGAL compiles slowly).
#include "core/prepare/alpha_wrap.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>

#include <array>
#include <sstream>
#include <vector>

#include "core/common/errors.h"
#include "core/prepare/mesh_components.h"

namespace ms {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

TriangleMesh fromSurfaceMesh(const SurfaceMesh& sm) {
  TriangleMesh mesh;
  std::vector<int> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  for (SurfaceMesh::Vertex_index v : sm.vertices()) {
    index[v.idx()] = mesh.vertexCount();
    const Point& p = sm.point(v);
    mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (SurfaceMesh::Face_index f : sm.faces()) {
    Triangle t{};
    int k = 0;
    for (SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (k < 3) t[k] = index[v.idx()];
      ++k;
    }
    if (k != 3) throw NumericalError("The alpha wrap produced a face with " + std::to_string(k) + " corners.");
    mesh.triangles.push_back(t);
  }
  return mesh;
}

}  // namespace

AlphaWrapResult alphaWrapSurface(const TriangleMesh& mesh, const AlphaWrapOptions& options, const Progress& progress) {
  if (mesh.triangles.empty()) throw InvalidInputError("Cannot wrap a mesh without triangles.");
  if (!(options.alphaRelative > 0.0) || !(options.offsetRelative > 0.0)) {
    std::ostringstream message;
    message << "Alpha wrapping needs a positive alpha and offset (got alpha " << options.alphaRelative
            << " and offset " << options.offsetRelative << " of the diagonal).";
    throw InvalidInputError(message.str());
  }
  const double diagonal = boundingBox(mesh).diagonal();
  if (!(diagonal > 0.0)) throw InvalidInputError("Cannot wrap a mesh whose bounding box is a single point.");
  progress.step(0.0, "alpha wrapping");

  AlphaWrapResult result;
  result.alpha = options.alphaRelative * diagonal;
  result.offset = options.offsetRelative * diagonal;

  std::vector<Point> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3& p : mesh.vertices) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles)
    faces.push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2])});

  SurfaceMesh wrap;
  CGAL::alpha_wrap_3(points, faces, result.alpha, result.offset, wrap);
  progress.step(0.9, "alpha wrapping");

  TriangleMesh wrapped = fromSurfaceMesh(wrap);
  if (wrapped.triangles.empty()) throw NumericalError("The alpha wrap of the surface came out empty.");
  int components = 0;
  triangleComponents(wrapped, &components);
  result.wrapComponents = components;
  if (options.keepLargestComponent && components > 1) {
    LargestComponentResult largest = keepLargestComponent(wrapped);
    result.removedComponents = largest.removedComponents;
    wrapped = std::move(largest.mesh);
  }
  if (signedVolume(wrapped) < 0.0) {
    for (Triangle& t : wrapped.triangles) std::swap(t[1], t[2]);
    result.reoriented = true;
  }
  result.mesh = std::move(wrapped);
  progress.step(1.0, "alpha wrapping");
  return result;
}

}  // namespace ms
