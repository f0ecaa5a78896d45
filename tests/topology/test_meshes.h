#pragma once
// Meshes with known topology, built in code for the topology tests and benchmarks.
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "core/mesh/triangle_mesh.h"

namespace ms::testing {

// Subdivided icosahedron on a sphere, faces outward: V = 10 * 4^level + 2, genus 0.
inline TriangleMesh icosphere(int level, double radius = 1.0, const Vec3& center = Vec3::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  m.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& v : m.vertices) v.normalize();
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      const int index = m.vertexCount() - 1;
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<Triangle> finer;
    finer.reserve(4 * m.triangles.size());
    for (const Triangle& f : m.triangles) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    m.triangles = std::move(finer);
  }
  for (Vec3& v : m.vertices) v = center + radius * v;
  return m;
}

// Grid over (u, v) in [0, 2pi) x [0, 2pi) (wrapV) or x [0, 1] (open), two triangles per cell,
// ordered counter-clockwise about d/du x d/dv.
template <class Surface>
TriangleMesh parametricGrid(int nu, int nv, bool wrapV, Surface surface) {
  TriangleMesh m;
  const int rows = wrapV ? nv : nv + 1;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < nu; ++i) {
      const double u = 2.0 * M_PI * i / nu;
      const double v = wrapV ? 2.0 * M_PI * j / nv : static_cast<double>(j) / nv;
      m.vertices.push_back(surface(u, v));
    }
  }
  auto index = [&](int i, int j) { return (j % rows) * nu + (i % nu); };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const int a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  }
  return m;
}

// Ring torus, faces outward: genus 1, χ = 0.
inline TriangleMesh torus(int nu = 24, int nv = 12, double major = 2.0, double minor = 0.6,
                          const Vec3& center = Vec3::Zero()) {
  return parametricGrid(nu, nv, true, [&](double u, double v) {
    return Vec3(center.x() + (major + minor * std::cos(v)) * std::cos(u),
                center.y() + (major + minor * std::cos(v)) * std::sin(u), center.z() + minor * std::sin(v));
  });
}

// Open tube of height 1: two boundary loops of nu edges each, χ = 0.
inline TriangleMesh openCylinder(int nu = 16, int nv = 4) {
  return parametricGrid(nu, nv, false, [](double u, double v) { return Vec3(std::cos(u), std::sin(u), v); });
}

// Disjoint union (indices of b shifted).
inline TriangleMesh disjointUnion(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const int offset = a.vertexCount();
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (Triangle t : b.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return m;
}

// Connected sum: removes face faceA of a and faceB of b and joins the two triangular holes with
// a tube of six faces. Orientations stay consistent; genus adds up (χ = χa + χb - 2).
inline TriangleMesh connectedSum(const TriangleMesh& a, int faceA, const TriangleMesh& b, int faceB) {
  TriangleMesh m;
  const int offset = a.vertexCount();
  m.vertices = a.vertices;
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (int f = 0; f < a.triangleCount(); ++f) {
    if (f != faceA) m.triangles.push_back(a.triangles[f]);
  }
  for (int f = 0; f < b.triangleCount(); ++f) {
    const Triangle& t = b.triangles[f];
    if (f != faceB) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  const Triangle& ta = a.triangles[faceA];
  const Triangle& tb = b.triangles[faceB];
  for (int i = 0; i < 3; ++i) {
    // Tube quad (a_i, a_i+1, b_j, b_j+1) with j = 2 - i: each side runs opposite to its neighbour.
    const int a0 = ta[i], a1 = ta[(i + 1) % 3];
    const int j = (2 - i + 3) % 3;
    const int b0 = tb[j] + offset, b1 = tb[(j + 1) % 3] + offset;
    m.triangles.push_back({a0, a1, b0});
    m.triangles.push_back({a0, b0, b1});
  }
  return m;
}

inline void flipFace(TriangleMesh& m, int f) { std::swap(m.triangles[f][1], m.triangles[f][2]); }
inline TriangleMesh flippedAll(TriangleMesh m) {
  for (int f = 0; f < m.triangleCount(); ++f) flipFace(m, f);
  return m;
}

}  // namespace ms::testing
