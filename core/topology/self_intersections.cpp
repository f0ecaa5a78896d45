// The only translation unit of the module that includes CGAL (it is heavy to compile).
#include "core/topology/self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <vector>

namespace ms {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Segment = Kernel::Segment_3;
using CgalTriangle = Kernel::Triangle_3;
using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, const int*,
                                                        CGAL::Box_intersection_d::ID_FROM_HANDLE>;

// Mirrors CGAL's do_faces_intersect: faces sharing an edge intersect only when they fold onto
// each other (coplanar, third corners on the same side); faces sharing a vertex intersect when
// an opposite side crosses the other face; otherwise any contact counts.
bool facesIntersect(const std::vector<Point>& points, const Triangle& a, const Triangle& b) {
  int sharedA[3] = {-1, -1, -1};  // sharedA[i] = j when a[i] == b[j]
  int shared = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (a[i] == b[j]) {
        sharedA[i] = j;
        ++shared;
      }
    }
  }
  if (shared == 3) return true;  // the same face twice: they cover each other
  if (shared == 2) {
    int third = 0;
    while (sharedA[third] != -1) ++third;
    const int p = a[(third + 1) % 3];
    const int q = a[(third + 2) % 3];
    int otherThird = 0;
    while (b[otherThird] == p || b[otherThird] == q) ++otherThird;
    const Point& r = points[a[third]];
    const Point& s = points[b[otherThird]];
    return CGAL::coplanar(points[p], points[q], r, s) &&
           CGAL::coplanar_orientation(points[p], points[q], r, s) == CGAL::POSITIVE;
  }
  const CgalTriangle ta(points[a[0]], points[a[1]], points[a[2]]);
  const CgalTriangle tb(points[b[0]], points[b[1]], points[b[2]]);
  if (shared == 1) {
    int i = 0;
    while (sharedA[i] == -1) ++i;
    const int j = sharedA[i];
    const Segment oppositeA(points[a[(i + 1) % 3]], points[a[(i + 2) % 3]]);
    const Segment oppositeB(points[b[(j + 1) % 3]], points[b[(j + 2) % 3]]);
    return CGAL::do_intersect(ta, oppositeB) || CGAL::do_intersect(tb, oppositeA);
  }
  return CGAL::do_intersect(ta, tb);
}

}  // namespace

SelfIntersectionResult findSelfIntersections(const TriangleMesh& mesh, const Progress& progress) {
  progress.step(0.0, "finding self-intersections");
  std::vector<Point> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());

  SelfIntersectionResult result;
  std::vector<int> faceIds(mesh.triangles.size());
  std::vector<Box> boxes;
  boxes.reserve(mesh.triangles.size());
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangles[f];
    faceIds[f] = f;
    if (CGAL::collinear(points[t[0]], points[t[1]], points[t[2]])) {
      ++result.skippedDegenerateFaces;  // includes faces with a repeated vertex
      continue;
    }
    const CGAL::Bbox_3 box = points[t[0]].bbox() + points[t[1]].bbox() + points[t[2]].bbox();
    boxes.emplace_back(box, &faceIds[f]);
  }

  std::vector<char> intersecting(mesh.triangles.size(), 0);
  long candidates = 0;
  auto onOverlap = [&](const Box& x, const Box& y) {
    if ((++candidates & 0xFFFF) == 0) progress.throwIfCancelled();
    const int f = *x.handle();
    const int g = *y.handle();
    if (!facesIntersect(points, mesh.triangles[f], mesh.triangles[g])) return;
    ++result.intersectingPairs;
    intersecting[f] = 1;
    intersecting[g] = 1;
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), onOverlap);
  for (char c : intersecting) result.intersectingFaces += c;
  progress.step(1.0, "finding self-intersections");
  return result;
}

}  // namespace ms
