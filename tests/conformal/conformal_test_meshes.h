#pragma once
// Closed test surfaces for the conformal-map tests, built in code (no files).
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "core/mesh/icosphere.h"
#include "core/mesh/triangle_mesh.h"

namespace ms::test {

// The icosphere with every vertex moved radially to radius(unit direction).
template <class Radius>
TriangleMesh radialSurface(int level, Radius radius) {
  TriangleMesh mesh = makeIcosphere(level);
  for (Vec3& v : mesh.vertices) v *= radius(v);
  return mesh;
}

inline TriangleMesh ellipsoid(int level, double a, double b, double c) {
  TriangleMesh mesh = makeIcosphere(level);
  for (Vec3& v : mesh.vertices) v = Vec3(a * v.x(), b * v.y(), c * v.z());
  return mesh;
}

// Star-shaped bumpy sphere: r = 1 + amplitude * sin(k1 x) sin(k2 y) sin(k3 z)-like ripples.
inline TriangleMesh bumpySphere(int level, double amplitude) {
  return radialSurface(level, [amplitude](const Vec3& d) {
    return 1.0 + amplitude * std::sin(4.0 * d.x() + 1.0) * std::sin(5.0 * d.y() + 0.5) * std::cos(3.0 * d.z());
  });
}

// A torus (genus 1), outward oriented.
inline TriangleMesh torus(int around, int tube, double major = 2.0, double minor = 0.7) {
  TriangleMesh mesh;
  const double twoPi = 2.0 * 3.14159265358979323846;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j) {
      const double u = twoPi * i / around, v = twoPi * j / tube;
      mesh.vertices.emplace_back((major + minor * std::cos(v)) * std::cos(u), (major + minor * std::cos(v)) * std::sin(u),
                                 minor * std::sin(v));
    }
  const auto id = [&](int i, int j) { return ((i + around) % around) * tube + (j + tube) % tube; };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

// The best rotation R (Kabsch) with R a_v ~ b_v, and the largest residual |R a_v - b_v|.
inline double rotationResidual(const std::vector<Vec3>& a, const std::vector<Vec3>& b, Eigen::Matrix3d* rotation = nullptr) {
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (size_t v = 0; v < a.size(); ++v) covariance += b[v] * a[v].transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixU() * d * svd.matrixV().transpose();
  double worst = 0.0;
  for (size_t v = 0; v < a.size(); ++v) worst = std::max(worst, (r * a[v] - b[v]).norm());
  if (rotation) *rotation = r;
  return worst;
}

// Splits triangle t = (a, b, c) at p = m + eps (c - m), m the midpoint of ab: (a, b, p) is a cap
// sliver (angles ~eps at a and b, ~pi at p). p is in the plane of abc: the surface is unchanged.
inline void insertCapSliver(TriangleMesh& mesh, int t, double eps) {
  const Triangle f = mesh.triangles[t];
  const Vec3 m = 0.5 * (mesh.vertices[f[0]] + mesh.vertices[f[1]]);
  mesh.vertices.push_back(m + eps * (mesh.vertices[f[2]] - m));
  const int p = mesh.vertexCount() - 1;
  mesh.triangles[t] = {f[0], f[1], p};
  mesh.triangles.push_back({f[1], f[2], p});
  mesh.triangles.push_back({f[2], f[0], p});
}

// Splits triangle t at q = a + eps (centroid - a): two needles with an angle ~eps at b and at c.
inline void insertNeedle(TriangleMesh& mesh, int t, double eps) {
  const Triangle f = mesh.triangles[t];
  const Vec3 centroid = (mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3.0;
  mesh.vertices.push_back(mesh.vertices[f[0]] + eps * (centroid - mesh.vertices[f[0]]));
  const int q = mesh.vertexCount() - 1;
  mesh.triangles[t] = {f[0], f[1], q};
  mesh.triangles.push_back({f[1], f[2], q});
  mesh.triangles.push_back({f[2], f[0], q});
}

}  // namespace ms::test
