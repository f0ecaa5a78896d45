#include "core/conformal/fold_untangling.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <utility>

#include "core/mesh/vertex_stars.h"

namespace ms {
namespace {

bool folded(const Triangle& tri, const std::vector<Vec3>& f) { return isFoldedOnSphere(f[tri[0]], f[tri[1]], f[tri[2]]); }

// chordalShapeQuality, negative when the triangle is folded.
double signedShapeQuality(const Triangle& tri, const std::vector<Vec3>& f) {
  const double quality = chordalShapeQuality(f[tri[0]], f[tri[1]], f[tri[2]]);
  return folded(tri, f) ? -quality : quality;
}

}  // namespace

double chordalShapeQuality(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double longest = std::max({(b - c).squaredNorm(), (c - a).squaredNorm(), (a - b).squaredNorm()});
  return longest > 0.0 ? (b - a).cross(c - a).norm() / longest : 0.0;
}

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
  // Each triangle's state is evaluated once here and again only when one of its corners moves:
  // a full pass per sweep cost a 611k-vertex map a quarter of its time.
  enum : unsigned char { Good = 0, Degenerate = 1, Folded = 2 };
  const auto stateOf = [&](const Triangle& tri) -> unsigned char {
    if (folded(tri, sphere)) return Folded;
    return signedShapeQuality(tri, sphere) >= options.minShapeQuality ? Good : Degenerate;
  };
  std::vector<unsigned char> state(triangles.size());
  std::vector<int> badTriangles;
  int counts[3] = {0, 0, 0};
  for (size_t t = 0; t < triangles.size(); ++t) {
    state[t] = stateOf(triangles[t]);
    ++counts[state[t]];
    if (state[t] != Good) badTriangles.push_back(static_cast<int>(t));
  }
  result.initialFolds = result.finalFolds = counts[Folded];
  result.initialDegenerate = result.finalDegenerate = counts[Degenerate];
  if (badTriangles.empty()) return result;

  const VertexStars stars = vertexStars(triangles, static_cast<int>(sphere.size()));
  const std::vector<int>& start = stars.start;

  // Folded incident triangles, then the worst signed shape quality around v.
  const auto localState = [&](int v) {
    std::pair<int, double> local{0, std::numeric_limits<double>::infinity()};
    for (int s = start[v]; s < start[v + 1]; ++s) {
      const Triangle& tri = triangles[stars.triangle(s)];
      if (folded(tri, sphere)) ++local.first;
      local.second = std::min(local.second, signedShapeQuality(tri, sphere));
    }
    return local;
  };
  std::vector<int> candidates, moved;
  for (result.sweeps = 0; result.sweeps < options.maxSweeps && !badTriangles.empty(); ++result.sweeps) {
    candidates.clear();
    for (int t : badTriangles) candidates.insert(candidates.end(), triangles[t].begin(), triangles[t].end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    moved.clear();
    for (int v : candidates) {
      const std::pair<int, double> before = localState(v);
      if (before.first == 0 && before.second >= options.minShapeQuality) continue;  // fixed earlier this sweep
      Vec3 mean = Vec3::Zero();
      for (int s = start[v]; s < start[v + 1]; ++s)
        for (int u : triangles[stars.triangle(s)])
          if (u != v) mean += sphere[u];  // each one-ring neighbour twice (two incident triangles)
      if (!(mean.norm() > 0.0)) continue;
      const Vec3 previous = sphere[v];
      sphere[v] = mean.normalized();
      const std::pair<int, double> after = localState(v);
      if (after.first < before.first || (after.first == before.first && after.second > before.second)) {
        moved.push_back(v);
      } else {
        sphere[v] = previous;
      }
    }
    result.movedVertices += static_cast<int>(moved.size());
    // Only the triangles around a moved vertex can have changed state.
    for (int v : moved)
      for (int s = start[v]; s < start[v + 1]; ++s) {
        const int t = stars.triangle(s);
        const unsigned char now = stateOf(triangles[t]);
        if (now == state[t]) continue;
        --counts[state[t]];
        ++counts[now];
        if (state[t] == Good) badTriangles.push_back(t);
        state[t] = now;
      }
    std::sort(badTriangles.begin(), badTriangles.end());
    badTriangles.erase(std::unique(badTriangles.begin(), badTriangles.end()), badTriangles.end());
    badTriangles.erase(std::remove_if(badTriangles.begin(), badTriangles.end(), [&](int t) { return state[t] == Good; }),
                       badTriangles.end());
    result.finalFolds = counts[Folded];
    result.finalDegenerate = counts[Degenerate];
    if (moved.empty()) break;
  }
  return result;
}

}  // namespace ms
