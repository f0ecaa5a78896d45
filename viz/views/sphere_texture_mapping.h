#pragma once
// Texture coordinates of the spherical parameterization (Specht et al. 2007, sec. 4):
// u = φ / 2π, v = θ / π with θ, φ as in spherical_grid.h (θ from the +y pole, φ from +z towards +x).
// v = 0 is the image's TOP row (the north pole θ = 0 at the top of the picture, as a map is drawn).
//
// A triangle whose corners straddle the seam φ = 0/2π would interpolate u across the whole image
// (a smeared band); its corners with u < 1/2 are duplicated with u + 1 (the texture repeats).
// A corner at a pole (φ undefined) takes the mean u of the triangle's other corners.
#include <Eigen/Core>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms::viz {

// The surface with seam vertices split: sourceVertex[k] is the original vertex of vertex k (the first
// vertices are the originals, in order), uv[k] its texture coordinate (u may exceed 1 on the seam).
struct SeamSplitSurface {
  std::vector<Triangle> triangles;
  std::vector<int> sourceVertex;
  std::vector<Vec2> uv;
  int splitVertexCount() const { return static_cast<int>(sourceVertex.size()); }
};

// Throws InvalidInputError when a corner index is out of range or a sphere position is zero.
SeamSplitSurface splitAtSeam(const std::vector<Triangle>& triangles, const std::vector<Vec3>& spherePositions,
                             const Eigen::Matrix3d& frame);

// Positions of the split vertices from the original vertex positions (for a morph frame).
std::vector<Vec3> splitPositions(const SeamSplitSurface& split, const std::vector<Vec3>& positions);

// The camera-fixed grid (the paper's "slide projector"): the grid frame changes every frame, so the
// seam moves. The surface is drawn unshared (triangle t owns vertices 3t, 3t+1, 3t+2) and every
// frame each triangle's u is unwrapped on its own, so no triangle ever interpolates across the seam.
class CameraFixedTextureCoordinates {
public:
  // Throws InvalidInputError as splitAtSeam.
  CameraFixedTextureCoordinates(const std::vector<Triangle>& triangles, const std::vector<Vec3>& spherePositions);

  // The unshared triangles (t -> 3t, 3t+1, 3t+2) and their positions from the shared ones.
  std::vector<Triangle> unsharedTriangles() const;
  std::vector<Vec3> unsharedPositions(const std::vector<Vec3>& positions) const;

  // uv (3 per triangle) for grid frame `frame` (sphere -> grid coordinates). θ and φ come from a
  // polynomial arctangent (Abramowitz & Stegun 4.4.49, |error| <= 1e-5 rad): the whole update of a
  // level-7 surface stays within a frame budget of a few milliseconds. `uv` is resized as needed.
  void update(const Eigen::Matrix3d& frame, std::vector<Vec2>& uv) const;

private:
  std::vector<Triangle> triangles_;
  std::vector<Eigen::Vector3f> unitSphere_;
  mutable std::vector<Eigen::Vector2f> vertexUv_;  // scratch, one per shared vertex
};

}  // namespace ms::viz
