// measureConformalQuality: the distortion figures of FLASH (Choi, Lam & Lui 2015, Sec. 5) plus
// folds and the mass centre.
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "core/conformal/mobius_centring.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/mesh/sphere_folds.h"

namespace ms {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Interior angles of the flat triangle (a, b, c), at a, b, c. The third is pi minus the other
// two (exact for a flat triangle, and within an ulp of pi of its own atan2): atan2 is most of
// the cost of this measurement.
std::array<double, 3> cornerAngles(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto angle = [](const Vec3& u, const Vec3& w) { return std::atan2(u.cross(w).norm(), u.dot(w)); };
  const double atA = angle(b - a, c - a), atB = angle(c - b, a - b);
  return {atA, atB, std::max(kPi - atA - atB, 0.0)};
}

}  // namespace

ConformalQualityReference conformalQualityReference(const TriangleMesh& surface) {
  ConformalQualityReference reference;
  const int triangles = surface.triangleCount();
  const int threads = hardwareThreadCount();
  reference.cornerAngles.resize(triangles);
  reference.triangleAreas.resize(triangles);
  parallelFor(triangles, threads, [&](std::int64_t t) {
    const Triangle& tri = surface.triangles[t];
    reference.cornerAngles[t] = cornerAngles(surface.vertices[tri[0]], surface.vertices[tri[1]], surface.vertices[tri[2]]);
    reference.triangleAreas[t] = triangleArea(surface, static_cast<int>(t));
  });
  reference.totalArea = parallelSum(triangles, threads, [&](std::int64_t t) { return reference.triangleAreas[t]; });
  reference.vertexAreas = vertexAreas(surface);
  return reference;
}

ConformalQuality measureConformalQuality(const TriangleMesh& surface, const TriangleMesh& sphere) {
  return measureConformalQuality(surface, conformalQualityReference(surface), sphere);
}

ConformalQuality measureConformalQuality(const TriangleMesh& surface, const ConformalQualityReference& reference,
                                         const TriangleMesh& sphere) {
  if (surface.vertexCount() != sphere.vertexCount() || surface.triangleCount() != sphere.triangleCount())
    throw InvalidInputError("Conformal quality: the sphere has " + std::to_string(sphere.vertexCount()) +
                            " vertices and " + std::to_string(sphere.triangleCount()) + " triangles, the surface " +
                            std::to_string(surface.vertexCount()) + " and " + std::to_string(surface.triangleCount()) +
                            "; they must match.");
  if (reference.cornerAngles.size() != surface.triangles.size() ||
      reference.vertexAreas.size() != surface.vertices.size())
    throw InvalidInputError("Conformal quality: the reference measures are for another mesh.");
  ConformalQuality quality;
  const int triangles = surface.triangleCount();
  if (triangles == 0) return quality;
  const int threads = hardwareThreadCount();
  const double surfaceTotal = reference.totalArea;
  const double sphereTotal = parallelSum(triangles, threads, [&](std::int64_t t) { return triangleArea(sphere, static_cast<int>(t)); });
  struct Sums {
    double abs = 0.0, squares = 0.0, logArea = 0.0, max = 0.0;
    int folds = 0;
  };
  constexpr double kDegrees = 180.0 / kPi;
  const Sums sums = parallelReduce(
      triangles, threads, Sums{},
      [&](std::int64_t begin, std::int64_t end) {
        Sums partial;
        for (std::int64_t t = begin; t < end; ++t) {
          const Triangle& tri = surface.triangles[t];
          const Vec3& a = sphere.vertices[tri[0]];
          const Vec3& b = sphere.vertices[tri[1]];
          const Vec3& c = sphere.vertices[tri[2]];
          const auto& onSurface = reference.cornerAngles[t];
          const auto onSphere = cornerAngles(a, b, c);
          for (int k = 0; k < 3; ++k) {
            const double difference = std::abs(onSphere[k] - onSurface[k]) * kDegrees;
            partial.abs += difference;
            partial.squares += difference * difference;
            partial.max = std::max(partial.max, difference);
          }
          const double sphereShare = triangleArea(sphere, static_cast<int>(t)) / sphereTotal;
          const double surfaceShare = reference.triangleAreas[t] / surfaceTotal;
          partial.logArea += std::abs(std::log(sphereShare / surfaceShare));
          if (isFoldedOnSphere(a, b, c)) ++partial.folds;
        }
        return partial;
      },
      [](Sums total, const Sums& part) {
        total.abs += part.abs;
        total.squares += part.squares;
        total.logArea += part.logArea;
        total.max = std::max(total.max, part.max);
        total.folds += part.folds;
        return total;
      });
  const double sumAbs = sums.abs, sumSquares = sums.squares, sumLogArea = sums.logArea;
  quality.angleDistortionMaxDeg = sums.max;
  quality.foldedTriangles = sums.folds;
  const double corners = 3.0 * triangles;
  quality.angleDistortionMeanDeg = sumAbs / corners;
  const double variance = std::max(sumSquares / corners - quality.angleDistortionMeanDeg * quality.angleDistortionMeanDeg, 0.0);
  quality.angleDistortionSdDeg = std::sqrt(variance * corners / std::max(corners - 1.0, 1.0));
  quality.areaDistortion = sumLogArea / triangles;
  quality.massCentreNorm = weightedCentre(sphere.vertices, reference.vertexAreas).norm();
  return quality;
}

}  // namespace ms
