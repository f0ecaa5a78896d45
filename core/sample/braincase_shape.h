#pragma once
// Synthetic braincase-like surfaces for the bundled sample: a radial graph r(u) u over the unit
// sphere (so every surface is star-shaped, closed, genus 0 and free of self-intersections), built on
// an icosphere. Axes: +x anterior (frontal), +y left, +z superior (vertex).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/surface_point.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

// Portable pseudo-random numbers (splitmix64, Steele, Lea & Flood 2014): the same sequence on every
// platform, unlike the std:: distributions.
class SplitMix64 {
public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform(double lo, double hi);  // 53-bit uniform in [lo, hi)

private:
  std::uint64_t state_;
};

struct BraincaseParameters {
  double halfLength = 80.0;          // mm, anterior-posterior semi-axis
  double halfWidth = 65.0;           // mm, lateral semi-axis
  double vaultHeight = 55.0;         // mm, superior semi-axis (vault)
  double baseDepth = 38.0;           // mm, inferior semi-axis (flatter cranial base)
  double frontalFlattening = 0.05;   // relative radius reduction around the frontal pole
  double occipitalProjection = 0.04; // relative radius increase of the occipital bulge
  // Individual variation: relative weights of 8 smooth low-order terms (degree 1 and 2 polynomials).
  std::array<double, 8> variation{};
};

// The radius of the surface in the unit direction `direction` (> 0 for sane parameters).
double braincaseRadius(const BraincaseParameters& parameters, const Vec3& direction);

// Icosphere of `level` with every vertex u moved to braincaseRadius(u) * u.
TriangleMesh makeBraincase(const BraincaseParameters& parameters, int level);

// Where the ray from the origin along `direction` crosses a mesh that is a radial graph over the
// origin (the exact surface point, not the nearest vertex). Throws InvalidInputError when no
// triangle is hit (the mesh is not star-shaped around the origin).
SurfacePoint radialSurfacePoint(const TriangleMesh& mesh, const Vec3& direction);

struct NamedDirection {
  std::string name;
  Vec3 direction;  // unit
};
// The seven sample landmarks at fixed directions of the braincase frame.
std::vector<NamedDirection> braincaseLandmarkDirections();

}  // namespace ms
