#pragma once
// Shapes and transforms shared by the analysis tests: icosphere-based ellipsoids, seeded random
// rotations. Everything is deterministic (fixed seeds).
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "core/mesh/icosphere.h"
#include "core/mesh/triangle_mesh.h"

namespace ms::test {

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  return q.toRotationMatrix();
}

inline Vec3 randomVector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> uniform(-scale, scale);
  return Vec3(uniform(rng), uniform(rng), uniform(rng));
}

// The unit icosphere of `level` stretched to semi-axes (a, b, c).
inline TriangleMesh ellipsoid(int level, double a, double b, double c) {
  TriangleMesh mesh = makeIcosphere(level);
  for (Vec3& p : mesh.vertices) p = Vec3(a * p.x(), b * p.y(), c * p.z());
  return mesh;
}

inline void transform(TriangleMesh& mesh, double scale, const Eigen::Matrix3d& rotation, const Vec3& translation) {
  for (Vec3& p : mesh.vertices) p = rotation * (scale * p) + translation;
}

inline double maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, (a[k] - b[k]).norm());
  return d;
}

}  // namespace ms::test
