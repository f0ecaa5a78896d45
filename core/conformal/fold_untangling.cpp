#include "core/conformal/fold_untangling.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <utility>

namespace ms {
namespace {

bool folded(const Triangle& tri, const std::vector<Vec3>& f) { return isFoldedOnSphere(f[tri[0]], f[tri[1]], f[tri[2]]); }

// 2 area / (longest edge)^2 of the chordal triangle, negative when it is folded.
double signedShapeQuality(const Triangle& tri, const std::vector<Vec3>& f) {
  const Vec3& a = f[tri[0]];
  const Vec3& b = f[tri[1]];
  const Vec3& c = f[tri[2]];
  const double longest = std::max({(b - c).squaredNorm(), (c - a).squaredNorm(), (a - b).squaredNorm()});
  const double quality = longest > 0.0 ? (b - a).cross(c - a).norm() / longest : 0.0;
  return folded(tri, f) ? -quality : quality;
}

}  // namespace

int countBadSphericalTriangles(const std::vector<Triangle>& triangles, const std::vector<Vec3>& sphere,
                               double minShapeQuality) {
  int bad = 0;
  for (const Triangle& tri : triangles)
    if (!(signedShapeQuality(tri, sphere) >= minShapeQuality)) ++bad;
  return bad;
}

FoldUntanglingResult untangleSphericalMap(const std::vector<Triangle>& triangles, std::vector<Vec3>& sphere,
                                          const FoldUntanglingOptions& options) {
  FoldUntanglingResult result;
  const auto isBad = [&](const Triangle& tri) { return !(signedShapeQuality(tri, sphere) >= options.minShapeQuality); };
  const auto tally = [&](int& folds, int& degenerate) {
    folds = countSphericalFolds(triangles, sphere);
    degenerate = countBadSphericalTriangles(triangles, sphere, options.minShapeQuality) - folds;
  };
  tally(result.initialFolds, result.initialDegenerate);
  result.finalFolds = result.initialFolds;
  result.finalDegenerate = result.initialDegenerate;
  if (result.initialFolds + result.initialDegenerate == 0) return result;

  // Incident triangles per vertex (CSR).
  const int n = static_cast<int>(sphere.size());
  std::vector<int> start(n + 1, 0);
  for (const Triangle& tri : triangles)
    for (int v : tri) ++start[v + 1];
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<int> incident(start[n]), fill(start.begin(), start.end() - 1);
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int v : triangles[t]) incident[fill[v]++] = static_cast<int>(t);

  // Folded incident triangles, then the worst signed shape quality around v.
  const auto localState = [&](int v) {
    std::pair<int, double> state{0, std::numeric_limits<double>::infinity()};
    for (int s = start[v]; s < start[v + 1]; ++s) {
      const Triangle& tri = triangles[incident[s]];
      if (folded(tri, sphere)) ++state.first;
      state.second = std::min(state.second, signedShapeQuality(tri, sphere));
    }
    return state;
  };
  std::vector<int> candidates;
  for (result.sweeps = 0; result.sweeps < options.maxSweeps && result.finalFolds + result.finalDegenerate > 0;
       ++result.sweeps) {
    candidates.clear();
    for (const Triangle& tri : triangles)
      if (isBad(tri)) candidates.insert(candidates.end(), tri.begin(), tri.end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    int accepted = 0;
    for (int v : candidates) {
      const std::pair<int, double> before = localState(v);
      if (before.first == 0 && before.second >= options.minShapeQuality) continue;  // fixed earlier this sweep
      Vec3 mean = Vec3::Zero();
      for (int s = start[v]; s < start[v + 1]; ++s)
        for (int u : triangles[incident[s]])
          if (u != v) mean += sphere[u];  // each one-ring neighbour twice (two incident triangles)
      if (!(mean.norm() > 0.0)) continue;
      const Vec3 previous = sphere[v];
      sphere[v] = mean.normalized();
      const std::pair<int, double> after = localState(v);
      if (after.first < before.first || (after.first == before.first && after.second > before.second)) {
        ++accepted;
      } else {
        sphere[v] = previous;
      }
    }
    result.movedVertices += accepted;
    tally(result.finalFolds, result.finalDegenerate);
    if (accepted == 0) break;
  }
  return result;
}

}  // namespace ms
