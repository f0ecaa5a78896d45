#pragma once
// An independent, deliberately naive O(n^2) count of the topology of small meshes, to check
// checkTopology against: no sorting, no union-find, only linear searches and flood fills.
#include <algorithm>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms::testing {

struct NaiveTopology {
  int edges = 0;
  int boundaryEdges = 0;
  int nonManifoldEdges = 0;
  int nonManifoldVertices = 0;
  int components = 0;
  int eulerCharacteristic = 0;
  int duplicateFaces = 0;
  int unreferencedVertices = 0;
  int inconsistentEdges = 0;
};

inline NaiveTopology naiveTopology(const TriangleMesh& m) {
  struct Edge {
    int a, b;
    int faces;
    int forward;  // sides that run a -> b
  };
  auto proper = [](const Triangle& t) { return t[0] != t[1] && t[1] != t[2] && t[0] != t[2]; };
  std::vector<Edge> edges;
  for (const Triangle& t : m.triangles) {
    if (!proper(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const int from = t[k], to = t[(k + 1) % 3];
      bool found = false;
      for (Edge& e : edges) {
        if ((e.a == from && e.b == to) || (e.a == to && e.b == from)) {
          ++e.faces;
          if (e.a == from) ++e.forward;
          found = true;
          break;
        }
      }
      if (!found) edges.push_back({from, to, 1, 1});
    }
  }
  NaiveTopology r;
  r.edges = static_cast<int>(edges.size());
  for (const Edge& e : edges) {
    if (e.faces == 1) ++r.boundaryEdges;
    if (e.faces > 2) ++r.nonManifoldEdges;
    if (e.faces == 2 && e.forward != 1) ++r.inconsistentEdges;
  }

  // Components: flood fill over faces that share a vertex.
  const int n = m.triangleCount();
  std::vector<int> label(static_cast<size_t>(n), -1);
  auto sharesVertex = [&](int f, int g) {
    for (int v : m.triangles[f]) {
      for (int w : m.triangles[g]) {
        if (v == w) return true;
      }
    }
    return false;
  };
  for (int seed = 0; seed < n; ++seed) {
    if (label[seed] != -1 || !proper(m.triangles[seed])) continue;
    std::vector<int> stack = {seed};
    label[seed] = r.components;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int g = 0; g < n; ++g) {
        if (label[g] == -1 && proper(m.triangles[g]) && sharesVertex(f, g)) {
          label[g] = r.components;
          stack.push_back(g);
        }
      }
    }
    ++r.components;
  }

  int referencedByProper = 0;
  for (int v = 0; v < m.vertexCount(); ++v) {
    bool used = false, usedByProper = false;
    std::vector<int> around;  // proper faces at v
    for (int f = 0; f < n; ++f) {
      const Triangle& t = m.triangles[f];
      if (std::find(t.begin(), t.end(), v) == t.end()) continue;
      used = true;
      if (proper(t)) {
        usedByProper = true;
        around.push_back(f);
      }
    }
    if (!used) ++r.unreferencedVertices;
    if (usedByProper) ++referencedByProper;
    // Fans at v: flood fill over faces at v that share a second vertex (an edge through v).
    std::vector<char> seen(around.size(), 0);
    int fans = 0;
    for (size_t s = 0; s < around.size(); ++s) {
      if (seen[s]) continue;
      ++fans;
      std::vector<size_t> stack = {s};
      seen[s] = 1;
      while (!stack.empty()) {
        const size_t i = stack.back();
        stack.pop_back();
        for (size_t j = 0; j < around.size(); ++j) {
          if (seen[j]) continue;
          int common = 0;
          for (int x : m.triangles[around[i]]) {
            for (int y : m.triangles[around[j]]) common += (x == y && x != v) ? 1 : 0;
          }
          if (common > 0) {
            seen[j] = 1;
            stack.push_back(j);
          }
        }
      }
    }
    if (fans > 1) ++r.nonManifoldVertices;
  }
  int properFaces = 0;
  for (const Triangle& t : m.triangles) properFaces += proper(t) ? 1 : 0;
  r.eulerCharacteristic = referencedByProper - r.edges + properFaces;

  for (int f = 0; f < n; ++f) {
    Triangle a = m.triangles[f];
    std::sort(a.begin(), a.end());
    for (int g = 0; g < f; ++g) {
      Triangle b = m.triangles[g];
      std::sort(b.begin(), b.end());
      if (a == b) {
        ++r.duplicateFaces;
        break;
      }
    }
  }
  return r;
}

}  // namespace ms::testing
