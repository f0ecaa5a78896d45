#include "core/sample/braincase_shape.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"

namespace ms {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double SplitMix64::uniform(double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
}

namespace {

// A smooth bump around the unit direction `centre`: 1 at the centre, e^-2 at ~35 degrees away.
double bump(const Vec3& u, const Vec3& centre, double width) { return std::exp((u.dot(centre) - 1.0) / width); }

}  // namespace

double braincaseRadius(const BraincaseParameters& p, const Vec3& u) {
  // Vault and base differ in height, blended smoothly across the equator.
  const double height = 0.5 * (p.vaultHeight + p.baseDepth) + 0.5 * (p.vaultHeight - p.baseDepth) * std::tanh(3.0 * u.z());
  const double ellipsoid = 1.0 / std::sqrt(u.x() * u.x() / (p.halfLength * p.halfLength) +
                                           u.y() * u.y() / (p.halfWidth * p.halfWidth) + u.z() * u.z() / (height * height));
  const Vec3 frontal = Vec3(1.0, 0.0, 0.25).normalized();
  const Vec3 occipital = Vec3(-1.0, 0.0, 0.1).normalized();
  const double terms[8] = {u.x(), u.y(), u.z(), u.x() * u.y(), u.y() * u.z(), u.x() * u.z(),
                           u.x() * u.x() - u.y() * u.y(), 3.0 * u.z() * u.z() - 1.0};
  double variation = 0.0;
  for (int k = 0; k < 8; ++k) variation += p.variation[static_cast<size_t>(k)] * terms[k];
  return ellipsoid * (1.0 - p.frontalFlattening * bump(u, frontal, 0.15) +
                      p.occipitalProjection * bump(u, occipital, 0.2) + variation);
}

TriangleMesh makeBraincase(const BraincaseParameters& parameters, int level) {
  TriangleMesh mesh = makeIcosphere(level);
  for (Vec3& v : mesh.vertices) {
    const double radius = braincaseRadius(parameters, v);
    if (!(radius > 0.0) || !std::isfinite(radius))
      throw InvalidInputError("The braincase parameters give a non-positive radius.");
    v *= radius;
  }
  return mesh;
}

SurfacePoint radialSurfacePoint(const TriangleMesh& mesh, const Vec3& direction) {
  // Weights w with w0 p0 + w1 p1 + w2 p2 parallel to the direction: w ~ [p0 p1 p2]^-1 d, scaled to sum 1.
  // The first triangle (lowest index) whose weights are all >= 0 and whose plane lies ahead is the hit.
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Triangle& tri = mesh.triangles[static_cast<size_t>(t)];
    Eigen::Matrix3d corners;
    for (int k = 0; k < 3; ++k) corners.col(k) = mesh.vertices[static_cast<size_t>(tri[static_cast<size_t>(k)])];
    const Eigen::Vector3d raw = corners.partialPivLu().solve(direction);
    const double sum = raw.sum();
    if (!(sum > 0.0) || raw.minCoeff() < 0.0) continue;
    return SurfacePoint{t, raw / sum};
  }
  throw InvalidInputError("No triangle of the mesh is crossed by the ray from the origin: the mesh is not star-shaped.");
}

std::vector<NamedDirection> braincaseLandmarkDirections() {
  return {{"frontal_pole", Vec3(1.0, 0.0, 0.15).normalized()},
          {"occipital_pole", Vec3(-1.0, 0.0, 0.1).normalized()},
          {"vertex", Vec3(-0.05, 0.0, 1.0).normalized()},
          {"left_euryon", Vec3(-0.05, 1.0, 0.1).normalized()},
          {"right_euryon", Vec3(-0.05, -1.0, 0.1).normalized()},
          {"left_temporal", Vec3(0.35, 0.8, -0.35).normalized()},
          {"right_temporal", Vec3(0.35, -0.8, -0.35).normalized()}};
}

}  // namespace ms
