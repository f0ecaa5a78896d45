#pragma once
// Meshes with known topology and geometry for the preparation tests.
#include <array>
#include <cmath>
#include <limits>

#include "core/mesh/icosphere.h"
#include "core/mesh/triangle_mesh.h"

namespace ms::test {

inline void orientOutward(TriangleMesh& mesh) {
  if (signedVolume(mesh) < 0.0)
    for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
}

// Torus around the z axis: tube radius r at distance R; volume 2 pi^2 R r^2.
inline TriangleMesh makeTorus(double R, double r, int around = 48, int tube = 24) {
  TriangleMesh mesh;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j) {
      const double u = 2 * M_PI * i / around, v = 2 * M_PI * j / tube;
      mesh.vertices.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto id = [&](int i, int j) { return (i % around) * tube + (j % tube); };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  orientOutward(mesh);
  return mesh;
}

// Axis-aligned cube [-h, h]^3, 8 vertices, 12 outward triangles.
inline TriangleMesh makeCube(double h) {
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k) mesh.vertices.emplace_back(k & 1 ? h : -h, k & 2 ? h : -h, k & 4 ? h : -h);
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  orientOutward(mesh);
  return mesh;
}

inline TriangleMesh scaled(TriangleMesh mesh, double factor, const Vec3& shift = Vec3::Zero()) {
  for (Vec3& p : mesh.vertices) p = p * factor + shift;
  return mesh;
}

inline TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  for (const Vec3& p : b.vertices) m.vertices.push_back(p);
  for (const Triangle& t : b.triangles) m.triangles.push_back({t[0] + a.vertexCount(), t[1] + a.vertexCount(), t[2] + a.vertexCount()});
  return m;
}

// A unit icosphere with a thin handle: the faces nearest two directions are removed and their
// rims joined by a tube of triangular cross-section arching `lift` above the sphere (genus 1).
inline TriangleMesh makeSphereWithHandle(int level, const Vec3& dirA, const Vec3& dirB, double lift, int rings = 8) {
  TriangleMesh mesh = makeIcosphere(level);
  auto nearestFace = [&](const Vec3& dir) {
    int best = 0;
    double bestDot = -std::numeric_limits<double>::infinity();
    for (int f = 0; f < mesh.triangleCount(); ++f) {
      const Triangle& t = mesh.triangles[f];
      const double d = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]).normalized().dot(dir.normalized());
      if (d > bestDot) {
        bestDot = d;
        best = f;
      }
    }
    return best;
  };
  const int fa = nearestFace(dirA), fb = nearestFace(dirB);
  const Triangle a = mesh.triangles[fa], b = mesh.triangles[fb];
  const std::array<int, 3> q{b[0], b[2], b[1]};  // reversed, so the tube carries the orientation across
  auto centre = [&](const std::array<int, 3>& t) {
    return Vec3((mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0);
  };
  const Vec3 ca = centre({a[0], a[1], a[2]}), cb = centre(q);
  int rotation = 0;
  double bestCost = std::numeric_limits<double>::infinity();
  for (int r = 0; r < 3; ++r) {
    double cost = 0;
    for (int j = 0; j < 3; ++j) cost += ((mesh.vertices[a[j]] - ca) - (mesh.vertices[q[(j + r) % 3]] - cb)).squaredNorm();
    if (cost < bestCost) bestCost = cost, rotation = r;
  }
  std::vector<std::array<int, 3>> ringIds;
  ringIds.push_back({a[0], a[1], a[2]});
  for (int k = 1; k < rings; ++k) {
    const double s = static_cast<double>(k) / rings;
    std::array<int, 3> ids{};
    for (int j = 0; j < 3; ++j) {
      const Vec3 p = (1 - s) * mesh.vertices[a[j]] + s * mesh.vertices[q[(j + rotation) % 3]];
      const double height = 1.0 + 4.0 * lift * s * (1 - s);  // parabolic arch over the sphere
      ids[j] = mesh.vertexCount();
      mesh.vertices.push_back(p.normalized() * height);
    }
    ringIds.push_back(ids);
  }
  ringIds.push_back({q[rotation % 3], q[(1 + rotation) % 3], q[(2 + rotation) % 3]});
  std::vector<Triangle> kept;
  for (int f = 0; f < mesh.triangleCount(); ++f)
    if (f != fa && f != fb) kept.push_back(mesh.triangles[f]);
  for (size_t k = 0; k + 1 < ringIds.size(); ++k)
    for (int j = 0; j < 3; ++j) {
      const int p0 = ringIds[k][j], p1 = ringIds[k][(j + 1) % 3];
      const int q0 = ringIds[k + 1][j], q1 = ringIds[k + 1][(j + 1) % 3];
      kept.push_back({p0, p1, q1});
      kept.push_back({p0, q1, q0});
    }
  mesh.triangles = std::move(kept);
  return mesh;
}

}  // namespace ms::test
