// measureConformalQuality: the distortion figures of FLASH (Choi, Lam & Lui 2015, Sec. 5) plus
// folds and the mass centre.
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/common/errors.h"
#include "core/conformal/mobius_centring.h"
#include "core/conformal/spherical_conformal_map.h"

namespace ms {
namespace {

// Interior angles of the flat triangle (a, b, c), at a, b, c.
std::array<double, 3> cornerAngles(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto angle = [](const Vec3& u, const Vec3& w) { return std::atan2(u.cross(w).norm(), u.dot(w)); };
  return {angle(b - a, c - a), angle(c - b, a - b), angle(a - c, b - c)};
}

}  // namespace

ConformalQuality measureConformalQuality(const TriangleMesh& surface, const TriangleMesh& sphere) {
  if (surface.vertexCount() != sphere.vertexCount() || surface.triangleCount() != sphere.triangleCount())
    throw InvalidInputError("Conformal quality: the sphere has " + std::to_string(sphere.vertexCount()) +
                            " vertices and " + std::to_string(sphere.triangleCount()) + " triangles, the surface " +
                            std::to_string(surface.vertexCount()) + " and " + std::to_string(surface.triangleCount()) +
                            "; they must match.");
  ConformalQuality quality;
  const int triangles = surface.triangleCount();
  if (triangles == 0) return quality;
  const double surfaceTotal = surfaceArea(surface), sphereTotal = surfaceArea(sphere);
  double sumAbs = 0.0, sumSquares = 0.0, sumLogArea = 0.0;
  constexpr double kDegrees = 180.0 / 3.14159265358979323846;
  for (int t = 0; t < triangles; ++t) {
    const Triangle& tri = surface.triangles[t];
    const Vec3& a = sphere.vertices[tri[0]];
    const Vec3& b = sphere.vertices[tri[1]];
    const Vec3& c = sphere.vertices[tri[2]];
    const auto onSurface = cornerAngles(surface.vertices[tri[0]], surface.vertices[tri[1]], surface.vertices[tri[2]]);
    const auto onSphere = cornerAngles(a, b, c);
    for (int k = 0; k < 3; ++k) {
      const double difference = std::abs(onSphere[k] - onSurface[k]) * kDegrees;
      sumAbs += difference;
      sumSquares += difference * difference;
      if (difference > quality.angleDistortionMaxDeg) quality.angleDistortionMaxDeg = difference;
    }
    const double sphereShare = triangleArea(sphere, t) / sphereTotal;
    const double surfaceShare = triangleArea(surface, t) / surfaceTotal;
    sumLogArea += std::abs(std::log(sphereShare / surfaceShare));
    if (a.dot(b.cross(c)) <= 0.0) ++quality.foldedTriangles;
  }
  const double corners = 3.0 * triangles;
  quality.angleDistortionMeanDeg = sumAbs / corners;
  const double variance = std::max(sumSquares / corners - quality.angleDistortionMeanDeg * quality.angleDistortionMeanDeg, 0.0);
  quality.angleDistortionSdDeg = std::sqrt(variance * corners / std::max(corners - 1.0, 1.0));
  quality.areaDistortion = sumLogArea / triangles;
  quality.massCentreNorm = weightedCentre(sphere.vertices, vertexAreas(surface)).norm();
  return quality;
}

}  // namespace ms
