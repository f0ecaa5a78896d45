#include "core/conformal/sphere_crowding.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "core/mesh/disjoint_sets.h"
#include "core/mesh/sphere_folds.h"

namespace ms {

SphereCrowding measureSphereCrowding(const TriangleMesh& surface, const std::vector<Vec3>& sphere, int samplingLevel) {
  constexpr double kPi = 3.14159265358979323846;
  SphereCrowding crowding;
  crowding.samplingLevel = samplingLevel;
  crowding.cellArea = 4.0 * kPi / (20.0 * std::pow(4.0, samplingLevel));
  const double sampleCount = 10.0 * std::pow(4.0, samplingLevel) + 2.0;
  const int triangleCount = surface.triangleCount();
  std::vector<double> imageArea(triangleCount);
  double surfaceTotal = 0.0;
  crowding.smallestTriangleArea = std::numeric_limits<double>::infinity();
  for (int t = 0; t < triangleCount; ++t) {
    const Triangle& tri = surface.triangles[t];
    imageArea[t] = std::abs(sphericalTriangleArea(sphere[tri[0]], sphere[tri[1]], sphere[tri[2]]));
    crowding.smallestTriangleArea = std::min(crowding.smallestTriangleArea, imageArea[t]);
    surfaceTotal += triangleArea(surface, t);
    if (imageArea[t] < crowding.cellArea) ++crowding.trianglesBelowCell;
  }
  if (triangleCount == 0) crowding.smallestTriangleArea = 0.0;
  // Small image triangles sharing an edge form one set. Each small triangle's edge (a, b) is looked
  // up among the small triangles around a (a counting sort by vertex, linear time: sorting the
  // edges took a 1.2M-triangle map a third of a second).
  const auto small = [&](int t) { return imageArea[t] < crowding.cellArea; };
  const int vertexCount = surface.vertexCount();
  std::vector<int> start(vertexCount + 1, 0);
  for (int t = 0; t < triangleCount; ++t)
    if (small(t))
      for (int v : surface.triangles[t]) ++start[v + 1];
  for (int v = 0; v < vertexCount; ++v) start[v + 1] += start[v];
  std::vector<int> around(start[vertexCount]), fill(start.begin(), start.end() - 1);
  for (int t = 0; t < triangleCount; ++t)
    if (small(t))
      for (int v : surface.triangles[t]) around[fill[v]++] = t;
  DisjointSets sets(triangleCount);
  for (int t = 0; t < triangleCount; ++t) {
    if (!small(t)) continue;
    const Triangle& tri = surface.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      for (int s = start[a]; s < start[a + 1]; ++s) {
        const int u = around[s];
        const Triangle& other = surface.triangles[u];
        if (u != t && (other[0] == b || other[1] == b || other[2] == b)) sets.unite(t, u);
      }
    }
  }
  std::vector<int> label(triangleCount, -1);
  std::vector<CrowdedRegion> regions;
  std::vector<std::vector<int>> regionVertices;
  for (int t = 0; t < triangleCount; ++t) {
    if (imageArea[t] >= crowding.cellArea) continue;
    const int root = sets.find(t);
    if (label[root] < 0) {
      label[root] = static_cast<int>(regions.size());
      regions.emplace_back();
      regionVertices.emplace_back();
      regions.back().boxMin = regions.back().boxMax = surface.vertices[surface.triangles[t][0]];
    }
    CrowdedRegion& region = regions[label[root]];
    const Triangle& tri = surface.triangles[t];
    ++region.triangles;
    region.sphereArea += imageArea[t];
    region.surfaceAreaShare += triangleArea(surface, t) / surfaceTotal;
    for (int v : tri) {
      region.boxMin = region.boxMin.cwiseMin(surface.vertices[v]);
      region.boxMax = region.boxMax.cwiseMax(surface.vertices[v]);
      regionVertices[label[root]].push_back(v);
    }
  }
  for (size_t r = 0; r < regions.size(); ++r) {
    CrowdedRegion& region = regions[r];
    // Missed: its whole image is smaller than one cell, but its surface would get at least four
    // of the 10 4^L + 2 semilandmarks at uniform density (not a lone small triangle).
    if (region.sphereArea >= crowding.cellArea || region.surfaceAreaShare * sampleCount < 4.0) continue;
    std::vector<int>& vertices = regionVertices[r];
    std::sort(vertices.begin(), vertices.end());
    region.vertices = static_cast<int>(std::unique(vertices.begin(), vertices.end()) - vertices.begin());
    crowding.unresolvedAreaShare += region.surfaceAreaShare;
    crowding.unresolvedRegions.push_back(region);
  }
  std::stable_sort(crowding.unresolvedRegions.begin(), crowding.unresolvedRegions.end(),
                   [](const CrowdedRegion& a, const CrowdedRegion& b) { return a.surfaceAreaShare > b.surfaceAreaShare; });
  return crowding;
}

std::string crowdingWarning(const SphereCrowding& crowding) {
  if (crowding.unresolvedRegions.empty()) return {};
  const CrowdedRegion& largest = crowding.unresolvedRegions.front();
  char text[512];
  std::snprintf(text, sizeof text,
                "%.2f %% of the surface maps to parts of the sphere smaller than one level-%d sampling cell (%zu "
                "regions; the largest, %d vertices within (%.4g, %.4g, %.4g)-(%.4g, %.4g, %.4g), %.2f %% of the "
                "surface), so semilandmarks would miss it. Remesh or shorten those protrusions "
                "(morphosphere-cli prepare).",
                100.0 * crowding.unresolvedAreaShare, crowding.samplingLevel, crowding.unresolvedRegions.size(),
                largest.vertices, largest.boxMin.x(), largest.boxMin.y(), largest.boxMin.z(), largest.boxMax.x(),
                largest.boxMax.y(), largest.boxMax.z(), 100.0 * largest.surfaceAreaShare);
  return text;
}

}  // namespace ms
