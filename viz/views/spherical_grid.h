#pragma once
// The spherical coordinate grid of the consistent parameterization carried onto a surface
// (Specht, Lebrun & Zollikofer 2007, sec. 4: the 3D analogue of a deformation grid).
//
// Grid coordinates of a sphere point s: q = frame · s / |s|, θ = angle between q and +y (the poles on
// the y axis), φ = atan2(q_x, q_z) in [0, 2π) (the 0-meridian through (0, 0, 1), φ = 90° at +x).
//
// Lines are extracted exactly per triangle of the surface, on its sphere image (marching triangles):
// - iso-φ = c is the half-plane {n_c · q = 0, d_c · q > 0} with n_c = (cos c, 0, −sin c) and
//   d_c = (sin c, 0, cos c): linear in q, so the crossing on a chord is exact, no φ value is ever
//   unwrapped and the φ = 0/2π seam does not exist for the lines; in the triangle that holds the pole
//   the segment is clipped where d_c · q = 0, so every meridian ends at the pole.
// - iso-θ = c is {q_y = cos c · |q|}; solved on each crossed chord by bisection to 1e-12.
// No iso-θ line at the poles (c = 0° or 180° are not drawn).
//
// Every line point is stored as a surface point (triangle + barycentric weights of the surface's own
// triangles), so the grid follows the surface through any morph with the same connectivity.
#include <Eigen/Core>
#include <vector>

#include "core/mesh/surface_point.h"
#include "core/mesh/triangle_mesh.h"

namespace ms::viz {

struct GridCoordinates {
  double theta = 0.0;  // [0, π]
  double phi = 0.0;    // [0, 2π)
};

// θ, φ of a sphere point (any nonzero vector) in the grid frame (rows: grid axes in sphere coordinates).
GridCoordinates gridCoordinates(const Eigen::Matrix3d& frame, const Vec3& spherePoint);

enum class GridFamilies { Theta, Phi, Both };

struct SphericalGridOptions {
  double spacingDegrees = 10.0;  // between neighbouring lines of each family; must divide neither 0 nor be ≤ 0
  GridFamilies families = GridFamilies::Both;
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // sphere → grid coordinates (a rotation)
};

// Polylines of surface points. lineValueDegrees[i] is the θ (family Theta) or φ (family Phi) of
// polyline i; a closed loop repeats its first point at the end.
struct SurfacePolylines {
  std::vector<SurfacePoint> points;
  std::vector<std::vector<int>> polylines;
  std::vector<GridFamilies> family;      // Theta or Phi, per polyline
  std::vector<double> lineValueDegrees;  // per polyline
};

// The iso-θ / iso-φ lines of `spherePositions` (one per vertex of `triangles`, the surface's sphere
// image, e.g. the icosphere for a remesh). Throws InvalidInputError for a spacing outside (0, 90],
// an index out of range or a zero sphere position.
SurfacePolylines extractSphericalGrid(const std::vector<Triangle>& triangles, const std::vector<Vec3>& spherePositions,
                                      const SphericalGridOptions& options = {});

// 3D positions of the line points on a surface with these vertex positions, lifted along the
// interpolated unit vertex normal by `lift` (world units) so the lines sit just above the surface.
std::vector<Vec3> evaluatePolylinePoints(const SurfacePolylines& lines, const std::vector<Triangle>& triangles,
                                         const std::vector<Vec3>& vertices, const std::vector<Vec3>& vertexNormals,
                                         double lift);

// The edges of icosphere level `coarseLevel` as paths of edges of the surface's own level
// (the remesh connectivity is the level-L icosphere's: level-l vertices are its first vertices, face f
// of level l is faces 4f..4f+3 of level l+1, core/mesh/icosphere.h). Each polyline is one coarse edge
// (2^(L − l) + 1 vertex indices). Throws InvalidInputError when the triangles are not an icosphere
// connectivity or coarseLevel is not below it.
std::vector<std::vector<int>> icosphereCoarseEdges(const std::vector<Triangle>& triangles, int coarseLevel);

// The icosphere level whose triangle count is triangles.size(), or −1.
int icosphereLevelOf(std::size_t triangleCount);

}  // namespace ms::viz
