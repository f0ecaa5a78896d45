#include "core/conformal/convex_embedding.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <string>
#include <utility>

#include "core/common/errors.h"
#include "core/mesh/sphere_folds.h"

namespace ms {
namespace {

using Point = Eigen::Vector2d;

// The surface's edges as the closed-surface graph numbers them (one slot of its sparse pattern per
// edge, ClosedSurfaceGraph::edgeSlot): each edge's two triangles and its Tutte weight, the same
// both ways: the cotangent weights raised to a floor of 1e-3 of their mean magnitude (Floater
// 2003), or 1 each.
class SurfaceEdges {
public:
  SurfaceEdges(const TriangleMesh& surface, const ClosedSurfaceGraph& graph,
               const std::vector<std::array<double, 3>>* cornerWeights)
      : graph_(graph),
        weight_(graph.rowIndex.size(), cornerWeights == nullptr ? 1.0 : 0.0),
        faces_(graph.rowIndex.size(), {-1, -1}) {
    double magnitude = 0.0;
    for (int t = 0; t < surface.triangleCount(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int edge = slot(t, k);
        faces_[edge][faces_[edge][0] < 0 ? 0 : 1] = t;
        if (cornerWeights == nullptr) continue;
        const double w = (*cornerWeights)[t][(k + 2) % 3];  // the corner opposite the edge
        weight_[edge] += w;
        magnitude += std::abs(w);
      }
    if (cornerWeights == nullptr) return;
    const double floor = 1e-3 * magnitude / std::max(graph.edgeCount, 1);
    for (double& w : weight_) w = std::max(w, floor);
  }
  // The edge from corner k to corner k + 1 of triangle t (opposite corner k + 2).
  int slot(int t, int k) const { return graph_.edgeSlot[t][(k + 2) % 3]; }
  double weight(int edge) const { return weight_[edge]; }
  int otherFace(int edge, int face) const { return faces_[edge][0] == face ? faces_[edge][1] : faces_[edge][0]; }

private:
  const ClosedSurfaceGraph& graph_;
  std::vector<double> weight_;
  std::vector<std::array<int, 2>> faces_;
};

// Tutte's embedding: the outer triangle's corners on a triangle traversed clockwise (the rest of
// the closed surface lies inside it, so seen from outside its boundary runs the other way), every
// other vertex at the weighted mean of its neighbours.
std::vector<Point> tutteEmbedding(const TriangleMesh& surface, const Triangle& outer, const SurfaceEdges& edges) {
  const int n = surface.vertexCount();
  std::vector<Point> planar(n, Point::Zero());
  std::vector<int> unknown(n, -1);
  for (int k = 0; k < 3; ++k) {
    const double angle = -2.0 * 3.14159265358979323846 * k / 3.0;
    planar[outer[k]] = Point(std::cos(angle), std::sin(angle));
  }
  int unknowns = 0;
  for (int v = 0; v < n; ++v)
    if (v != outer[0] && v != outer[1] && v != outer[2]) unknown[v] = unknowns++;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(unknowns, 2);
  // Each undirected edge is the directed edge i -> j of exactly one of its two triangles and
  // j -> i of the other, so visiting directed edges adds each neighbour to each row once.
  for (int t = 0; t < surface.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int i = surface.triangles[t][k], j = surface.triangles[t][(k + 1) % 3];
      if (unknown[i] < 0) continue;
      const double w = edges.weight(edges.slot(t, k));
      entries.emplace_back(unknown[i], unknown[i], w);
      if (unknown[j] >= 0) entries.emplace_back(unknown[i], unknown[j], -w);
      else rhs.row(unknown[i]) += w * planar[j].transpose();
    }
  Eigen::SparseMatrix<double> laplacian(unknowns, unknowns);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success)
    throw NumericalError("The Tutte embedding's system could not be factorized (" + std::to_string(unknowns) +
                         " unknowns).");
  const Eigen::MatrixX2d solution = solver.solve(rhs);
  if (!solution.allFinite()) throw NumericalError("The Tutte embedding is not finite.");
  for (int v = 0; v < n; ++v)
    if (unknown[v] >= 0) planar[v] = solution.row(unknown[v]).transpose();
  return planar;
}

// Maxwell-Cremona: each inner face f carries the plane h_f(p) = <g_f, p> + b_f. Across the directed
// edge i -> j of f the neighbour's gradient is g_f + w_ij J (p_j - p_i) (the edge's stress is its
// Tutte weight; J turns by 90 degrees), and its offset keeps the height continuous along the edge. The
// jumps around an inner vertex sum to J times its Tutte balance, zero, so the heights agree.
std::vector<double> maxwellCremonaHeights(const TriangleMesh& surface, int outerTriangle,
                                          const std::vector<Point>& planar, const SurfaceEdges& edges) {
  const int triangleCount = surface.triangleCount();
  std::vector<Point> gradient(triangleCount, Point::Zero());
  std::vector<double> offset(triangleCount, 0.0);
  std::vector<char> placed(triangleCount, 0);
  std::vector<double> height(surface.vertexCount(), 0.0);
  std::vector<char> heightKnown(surface.vertexCount(), 0);
  const int first = outerTriangle == 0 ? 1 : 0;
  std::queue<int> frontier;
  frontier.push(first);
  placed[first] = 1;
  placed[outerTriangle] = 1;  // never crossed into: the lifting lives on the inner faces
  while (!frontier.empty()) {
    const int f = frontier.front();
    frontier.pop();
    const Triangle& tri = surface.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int i = tri[k], j = tri[(k + 1) % 3];
      if (!heightKnown[i]) {
        height[i] = gradient[f].dot(planar[i]) + offset[f];
        heightKnown[i] = 1;
      }
      const int edge = edges.slot(f, k);
      const int g = edges.otherFace(edge, f);
      if (placed[g]) continue;
      const Point along = planar[j] - planar[i];
      gradient[g] = gradient[f] + edges.weight(edge) * Point(-along.y(), along.x());
      offset[g] = offset[f] + (gradient[f] - gradient[g]).dot(planar[i]);
      placed[g] = 1;
      frontier.push(g);
    }
  }
  return height;
}

}  // namespace

RadialCentringResult centreByRadialProjection(const std::vector<Triangle>& triangles, std::vector<Vec3>& points,
                                              const std::vector<double>& vertexAreas, double tolerance,
                                              int maxIterations) {
  if (points.size() != vertexAreas.size())
    throw InvalidInputError("Radial centring needs one area per vertex: got " + std::to_string(vertexAreas.size()) +
                            " areas for " + std::to_string(points.size()) + " vertices.");
  double total = 0.0;
  for (double area : vertexAreas) total += area;
  if (!(total > 0.0)) throw InvalidInputError("Radial centring: the vertex areas do not sum to a positive number.");
  const auto project = [&](const Vec3& origin, std::vector<Vec3>& unit) {
    for (size_t v = 0; v < points.size(); ++v) unit[v] = (points[v] - origin).normalized();
  };
  const auto centreOf = [&](const std::vector<Vec3>& unit) {
    Vec3 sum = Vec3::Zero();
    for (size_t v = 0; v < unit.size(); ++v) sum += vertexAreas[v] * unit[v];
    return Vec3(sum / total);
  };
  RadialCentringResult result;
  Vec3 origin = Vec3::Zero();
  std::vector<Vec3> unit(points.size()), trial(points.size());
  project(origin, unit);
  if (countSphericalFolds(triangles, unit) > 0)
    throw InvalidInputError("Radial centring: the surface is not star-shaped around the origin.");
  Vec3 centre = centreOf(unit);
  while (!(centre.norm() <= tolerance) && result.iterations < maxIterations) {
    // d f_v / d O = -(I - f_v f_v^T) / |p_v - O|.
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
    for (size_t v = 0; v < points.size(); ++v)
      jacobian -= vertexAreas[v] * (Eigen::Matrix3d::Identity() - unit[v] * unit[v].transpose()) /
                  (points[v] - origin).norm();
    const Vec3 step = -jacobian.fullPivLu().solve(Eigen::Vector3d(centre * total));
    if (!step.allFinite()) break;
    bool accepted = false;
    for (double t = 1.0; t > 1e-12 && !accepted; t *= 0.5) {
      const Vec3 candidate = origin + t * step;
      project(candidate, trial);
      const Vec3 trialCentre = centreOf(trial);
      if (trialCentre.norm() < centre.norm() && countSphericalFolds(triangles, trial) == 0) {
        origin = candidate;
        unit.swap(trial);
        centre = trialCentre;
        accepted = true;
      }
    }
    ++result.iterations;
    if (!accepted) break;
  }
  points = unit;
  result.finalCentreNorm = centre.norm();
  result.converged = centre.norm() <= tolerance;
  return result;
}

ConvexEmbedding convexSphericalEmbedding(const TriangleMesh& surface, const ClosedSurfaceGraph& graph, int outerTriangle,
                                         const std::vector<double>& vertexAreas, double centreTolerance,
                                         const std::vector<std::array<double, 3>>* cornerWeights) {
  const int n = surface.vertexCount();
  if (n < 4 || outerTriangle < 0 || outerTriangle >= surface.triangleCount())
    throw InvalidInputError("A convex embedding needs a closed surface of at least 4 vertices and one of its triangles.");
  const Triangle& outer = surface.triangles[outerTriangle];
  const SurfaceEdges edges(surface, graph, cornerWeights);
  const std::vector<Point> planar = tutteEmbedding(surface, outer, edges);
  // A convex or concave function, by the sign convention; either way its graph and the outer
  // triangle bound a convex polyhedron.
  const std::vector<double> height = maxwellCremonaHeights(surface, outerTriangle, planar, edges);

  // Heights scaled to the planar extent (an affine change that keeps the polyhedron convex),
  // then the radial projection from the vertices' centroid, inside the polyhedron.
  const auto [low, high] = std::minmax_element(height.begin(), height.end());
  const double scale = *high > *low ? 2.0 / (*high - *low) : 1.0;
  std::vector<Vec3> points(n);
  Vec3 centroid = Vec3::Zero();
  for (int v = 0; v < n; ++v) {
    points[v] = Vec3(planar[v].x(), planar[v].y(), scale * height[v]);
    centroid += points[v];
  }
  centroid /= n;
  for (Vec3& p : points) p -= centroid;
  // The faces are counter-clockwise seen from inside or from outside, depending on the lifting's
  // side; a mirror turns every one.
  double orientation = 0.0;
  for (const Triangle& tri : surface.triangles) orientation += points[tri[0]].dot(points[tri[1]].cross(points[tri[2]]));
  if (orientation < 0.0)
    for (Vec3& p : points) p.x() = -p.x();
  // The test on the unit vectors themselves (what the radial centring starts from): rounding in the
  // normalization could turn a triangle that the unnormalized points still orient.
  std::vector<Vec3> unit(points.size());
  for (size_t v = 0; v < points.size(); ++v) unit[v] = points[v].normalized();
  if (countSphericalFolds(surface.triangles, unit) > 0)
    throw NumericalError("The convex embedding is not convex in double precision (Tutte's embedding crowds " +
                         std::to_string(n) + " vertices too closely).");
  ConvexEmbedding embedding;
  embedding.centring = centreByRadialProjection(surface.triangles, points, vertexAreas, centreTolerance);
  embedding.sphere = std::move(points);
  return embedding;
}

}  // namespace ms
