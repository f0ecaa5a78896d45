#pragma once
// A point on a triangle mesh stored intrinsically: triangle index + barycentric coordinates.
// Landmarks are kept this way (never snapped to a vertex), so they follow the surface through
// any map that is defined per triangle (e.g. the spherical parameterization).
#include <Eigen/Core>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct SurfacePoint {
  int triangle = -1;
  // Weights of the triangle's corners 0, 1, 2; each in [0, 1], summing to 1.
  Eigen::Vector3d barycentric = Eigen::Vector3d(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
};

// Position of the surface point: sum of barycentric weights times corner positions.
// Throws InvalidInputError when the triangle index is out of range.
Vec3 evaluateSurfacePoint(const TriangleMesh& mesh, const SurfacePoint& point);

// Same weights applied to any per-vertex vector field (e.g. the spherical image of the vertices).
Vec3 evaluateSurfacePoint(const TriangleMesh& mesh, const std::vector<Vec3>& perVertex, const SurfacePoint& point);

// True when the triangle index is valid and the barycentric weights are in [-tol, 1 + tol] and sum to 1 +- tol.
bool isValidSurfacePoint(const TriangleMesh& mesh, const SurfacePoint& point, double tolerance = 1e-9);

}  // namespace ms
