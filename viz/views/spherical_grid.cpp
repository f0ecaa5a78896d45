#include "viz/views/spherical_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"

namespace ms::viz {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

// One line's segments while they are collected: endpoints are indices into the shared point list,
// deduplicated per edge so that the two triangles of an edge meet in one point.
struct LineBuilder {
  GridFamilies family = GridFamilies::Theta;
  double valueDegrees = 0.0;
  std::unordered_map<std::uint64_t, int> edgePoint;  // edge -> point index
  std::vector<std::array<int, 2>> segments;
};

// The surface point at parameter t on the edge (corner i -> corner j) of `triangle`.
SurfacePoint edgePoint(int triangle, int i, int j, double t) {
  SurfacePoint p;
  p.triangle = triangle;
  p.barycentric = Eigen::Vector3d::Zero();
  p.barycentric[i] = 1.0 - t;
  p.barycentric[j] = t;
  return p;
}

// Chains segments that share endpoints into polylines: open chains from their ends first, then the
// closed loops (first point repeated at the end). Deterministic: segments are visited in order.
void assemble(const LineBuilder& line, SurfacePolylines& out) {
  std::unordered_map<int, std::array<int, 2>> incident;  // point -> up to two segments (-1 = none)
  for (int s = 0; s < static_cast<int>(line.segments.size()); ++s) {
    for (int end : line.segments[s]) {
      auto [it, inserted] = incident.try_emplace(end, std::array<int, 2>{-1, -1});
      (it->second[0] < 0 ? it->second[0] : it->second[1]) = s;
    }
  }
  std::vector<char> used(line.segments.size(), 0);
  auto walk = [&](int startSegment, int startPoint) {
    std::vector<int> chain{startPoint};
    int segment = startSegment, point = startPoint;
    while (segment >= 0 && !used[segment]) {
      used[segment] = 1;
      const auto& ends = line.segments[segment];
      point = ends[0] == point ? ends[1] : ends[0];
      chain.push_back(point);
      const auto& next = incident.at(point);
      segment = next[0] == segment ? next[1] : next[0];
    }
    out.polylines.push_back(std::move(chain));
    out.family.push_back(line.family);
    out.lineValueDegrees.push_back(line.valueDegrees);
  };
  for (int s = 0; s < static_cast<int>(line.segments.size()); ++s) {
    if (used[s]) continue;
    for (int end : line.segments[s]) {
      const auto& inc = incident.at(end);
      if (inc[1] < 0) {  // an open end
        walk(s, end);
        break;
      }
    }
  }
  for (int s = 0; s < static_cast<int>(line.segments.size()); ++s) {
    if (!used[s]) walk(s, line.segments[s][0]);
  }
}

}  // namespace

GridCoordinates gridCoordinates(const Eigen::Matrix3d& frame, const Vec3& spherePoint) {
  const Vec3 q = frame * spherePoint;
  GridCoordinates c;
  c.theta = std::atan2(std::hypot(q.x(), q.z()), q.y());
  c.phi = std::atan2(q.x(), q.z());
  if (c.phi < 0.0) c.phi += 2.0 * kPi;
  return c;
}

SurfacePolylines extractSphericalGrid(const std::vector<Triangle>& triangles, const std::vector<Vec3>& spherePositions,
                                      const SphericalGridOptions& options) {
  if (!(options.spacingDegrees > 0.0 && options.spacingDegrees <= 90.0)) {
    throw InvalidInputError("Grid spacing must be in (0, 90] degrees, got " + std::to_string(options.spacingDegrees) + ".");
  }
  const int n = static_cast<int>(spherePositions.size());
  std::vector<Vec3> q(spherePositions.size());
  std::vector<double> theta(spherePositions.size());
  for (int v = 0; v < n; ++v) {
    const double length = spherePositions[v].norm();
    if (!(length > 0.0) || !std::isfinite(length)) {
      throw InvalidInputError("Sphere position of vertex " + std::to_string(v) + " is zero or not finite.");
    }
    q[v] = options.frame * (spherePositions[v] / length);
    theta[v] = std::atan2(std::hypot(q[v].x(), q[v].z()), q[v].y());
  }
  for (const Triangle& t : triangles) {
    for (int c : t) {
      if (c < 0 || c >= n) throw InvalidInputError("Triangle corner " + std::to_string(c) + " has no sphere position.");
    }
  }

  const double step = options.spacingDegrees * kPi / 180.0;
  const int thetaLines = static_cast<int>(std::ceil(kPi / step - 1e-9)) - 1;      // c = k·step, 0 < c < π
  const int phiLines = static_cast<int>(std::ceil(2.0 * kPi / step - 1e-9));       // c = k·step, 0 ≤ c < 2π
  const bool wantTheta = options.families != GridFamilies::Phi;
  const bool wantPhi = options.families != GridFamilies::Theta;

  SurfacePolylines out;
  std::vector<LineBuilder> thetaBuilders(wantTheta ? thetaLines : 0), phiBuilders(wantPhi ? phiLines : 0);
  for (int k = 0; k < static_cast<int>(thetaBuilders.size()); ++k) {
    thetaBuilders[k].family = GridFamilies::Theta;
    thetaBuilders[k].valueDegrees = (k + 1) * options.spacingDegrees;
  }
  for (int k = 0; k < static_cast<int>(phiBuilders.size()); ++k) {
    phiBuilders[k].family = GridFamilies::Phi;
    phiBuilders[k].valueDegrees = k * options.spacingDegrees;
  }

  // The point on edge (a, b) of the line, created once per edge (parameter along min -> max corner).
  auto pointOnEdge = [&](LineBuilder& line, int triangle, int i, int j, auto&& parameter) {
    const int a = triangles[triangle][i], b = triangles[triangle][j];
    const auto [it, inserted] = line.edgePoint.try_emplace(edgeKey(a, b), static_cast<int>(out.points.size()));
    if (inserted) {
      const bool forward = a < b;
      const double t = forward ? parameter(a, b) : parameter(b, a);
      out.points.push_back(edgePoint(triangle, forward ? i : j, forward ? j : i, t));
    }
    return it->second;
  };

  for (int f = 0; f < static_cast<int>(triangles.size()); ++f) {
    const Triangle& tri = triangles[f];
    if (wantTheta) {
      const double lo = std::min({theta[tri[0]], theta[tri[1]], theta[tri[2]]});
      const double hi = std::max({theta[tri[0]], theta[tri[1]], theta[tri[2]]});
      for (int k = std::max(0, static_cast<int>(std::floor(lo / step)) - 1); k < thetaLines; ++k) {
        const double c = (k + 1) * step;
        if (c > hi) break;
        const double cosC = std::cos(c);
        // θ <= c  <=>  cos θ >= cos c; solve cos θ(t) = cos c on the chord by bisection (monotone
        // enough on one edge; the end classes differ, so a root lies between).
        auto parameter = [&](int a, int b) {
          double t0 = 0.0, t1 = 1.0;
          const bool aInside = q[a].y() >= cosC;
          for (int it = 0; it < 48; ++it) {
            const double t = 0.5 * (t0 + t1);
            const Vec3 p = (1.0 - t) * q[a] + t * q[b];
            const bool inside = p.y() >= cosC * p.norm();
            (inside == aInside ? t0 : t1) = t;
          }
          return 0.5 * (t0 + t1);
        };
        int ends[2], count = 0;
        for (int i = 0; i < 3 && count < 2; ++i) {
          const int j = (i + 1) % 3;
          if ((q[tri[i]].y() >= cosC) != (q[tri[j]].y() >= cosC)) {
            ends[count++] = pointOnEdge(thetaBuilders[k], f, i, j, parameter);
          }
        }
        if (count == 2) thetaBuilders[k].segments.push_back({ends[0], ends[1]});
      }
    }
    if (wantPhi) {
      for (int k = 0; k < phiLines; ++k) {
        const double c = k * step;
        const Vec3 normal(std::cos(c), 0.0, -std::sin(c));  // the meridian plane n_c · q = 0
        const Vec3 side(std::sin(c), 0.0, std::cos(c));     // its half d_c · q > 0
        double g[3];
        for (int i = 0; i < 3; ++i) g[i] = normal.dot(q[tri[i]]);
        if ((g[0] >= 0.0) == (g[1] >= 0.0) && (g[1] >= 0.0) == (g[2] >= 0.0)) continue;
        auto parameter = [&](int a, int b) {
          const double ga = normal.dot(q[a]), gb = normal.dot(q[b]);
          return std::clamp(ga / (ga - gb), 0.0, 1.0);
        };
        int ends[2], count = 0;
        double sideValue[2];
        int edgeI[2], edgeJ[2];
        for (int i = 0; i < 3 && count < 2; ++i) {
          const int j = (i + 1) % 3;
          if ((g[i] >= 0.0) == (g[j] >= 0.0)) continue;
          const double t = std::clamp(g[i] / (g[i] - g[j]), 0.0, 1.0);
          sideValue[count] = side.dot((1.0 - t) * q[tri[i]] + t * q[tri[j]]);
          edgeI[count] = i;
          edgeJ[count] = j;
          ++count;
        }
        if (count != 2) continue;
        if (sideValue[0] <= 0.0 && sideValue[1] <= 0.0) continue;  // the opposite meridian φ = c + π
        for (int e = 0; e < 2; ++e) ends[e] = pointOnEdge(phiBuilders[k], f, edgeI[e], edgeJ[e], parameter);
        if (sideValue[0] > 0.0 && sideValue[1] > 0.0) {
          phiBuilders[k].segments.push_back({ends[0], ends[1]});
          continue;
        }
        // The pole axis crosses this triangle: the meridian ends where d_c · q = 0 on the segment
        // (q there is parallel to ±y, the same pole point for every meridian).
        const int keep = sideValue[0] > 0.0 ? 0 : 1;
        const double s = sideValue[keep] / (sideValue[keep] - sideValue[1 - keep]);
        SurfacePoint pole;
        pole.triangle = f;
        // The two edge points may be stored with another triangle's corners; re-express them here.
        auto localWeights = [&](int e) {
          const SurfacePoint& p = out.points[ends[e]];
          Eigen::Vector3d w = Eigen::Vector3d::Zero();
          const Triangle& owner = triangles[p.triangle];
          for (int c2 = 0; c2 < 3; ++c2) {
            for (int c1 = 0; c1 < 3; ++c1) {
              if (owner[c2] == tri[c1]) w[c1] += p.barycentric[c2];
            }
          }
          return w;
        };
        pole.barycentric = (1.0 - s) * localWeights(keep) + s * localWeights(1 - keep);
        const int poleIndex = static_cast<int>(out.points.size());
        out.points.push_back(pole);
        phiBuilders[k].segments.push_back({ends[keep], poleIndex});
      }
    }
  }
  for (const LineBuilder& line : thetaBuilders) assemble(line, out);
  for (const LineBuilder& line : phiBuilders) assemble(line, out);
  return out;
}

std::vector<Vec3> evaluatePolylinePoints(const SurfacePolylines& lines, const std::vector<Triangle>& triangles,
                                         const std::vector<Vec3>& vertices, const std::vector<Vec3>& vertexNormals,
                                         double lift) {
  std::vector<Vec3> out(lines.points.size());
  for (std::size_t i = 0; i < lines.points.size(); ++i) {
    const SurfacePoint& p = lines.points[i];
    const Triangle& t = triangles[p.triangle];
    const Eigen::Vector3d& w = p.barycentric;
    const Vec3 position = w[0] * vertices[t[0]] + w[1] * vertices[t[1]] + w[2] * vertices[t[2]];
    const Vec3 normal = w[0] * vertexNormals[t[0]] + w[1] * vertexNormals[t[1]] + w[2] * vertexNormals[t[2]];
    const double length = normal.norm();
    out[i] = length > 0.0 ? Vec3(position + (lift / length) * normal) : position;
  }
  return out;
}

int icosphereLevelOf(std::size_t triangleCount) {
  std::size_t count = 20;
  for (int level = 0; level <= 10; ++level, count *= 4) {
    if (count == triangleCount) return level;
  }
  return -1;
}

std::vector<std::vector<int>> icosphereCoarseEdges(const std::vector<Triangle>& triangles, int coarseLevel) {
  const int level = icosphereLevelOf(triangles.size());
  if (level < 0) {
    throw InvalidInputError("The surface has " + std::to_string(triangles.size()) +
                            " triangles, not an icosphere connectivity (20 x 4^L); a level-of-detail wireframe needs a remesh.");
  }
  if (coarseLevel < 0 || coarseLevel >= level) {
    throw InvalidInputError("Level-of-detail wireframe level " + std::to_string(coarseLevel) + " must be in 0.." +
                            std::to_string(level - 1) + " for this level-" + std::to_string(level) + " surface.");
  }
  // Triangles of every level from the finest down, and each level's edge midpoints (coarse face f =
  // (a,b,c) of level l has children 4f..4f+3 of level l+1, the first (a,ab,ca), the second (ab,b,bc)).
  std::vector<std::vector<Triangle>> levels(level + 1);
  std::vector<std::unordered_map<std::uint64_t, int>> midpoint(level + 1);
  levels[level] = triangles;
  for (int l = level - 1; l >= coarseLevel; --l) {
    const std::vector<Triangle>& fine = levels[l + 1];
    std::optional<std::vector<Triangle>> coarse = coarserSubdivisionTriangles(fine);
    if (!coarse) {
      throw InvalidInputError("The surface's triangles are not in icosphere subdivision order; a level-of-detail "
                              "wireframe needs a remesh.");
    }
    for (std::size_t f = 0; f < coarse->size(); ++f) {
      const Triangle& t = (*coarse)[f];
      midpoint[l][edgeKey(t[0], t[1])] = fine[4 * f][1];
      midpoint[l][edgeKey(t[1], t[2])] = fine[4 * f + 1][2];
      midpoint[l][edgeKey(t[2], t[0])] = fine[4 * f][2];
    }
    levels[l] = std::move(*coarse);
  }
  std::vector<std::vector<int>> paths;
  for (const Triangle& t : levels[coarseLevel]) {
    for (int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      if (a > b) continue;  // each undirected edge once (closed, consistently oriented)
      std::vector<int> path{a, b};
      for (int l = coarseLevel; l < level; ++l) {
        std::vector<int> refined{path.front()};
        for (std::size_t k = 0; k + 1 < path.size(); ++k) {
          const auto it = midpoint[l].find(edgeKey(path[k], path[k + 1]));
          if (it == midpoint[l].end()) throw InvalidInputError("An icosphere edge has no midpoint; not a remesh connectivity.");
          refined.push_back(it->second);
          refined.push_back(path[k + 1]);
        }
        path = std::move(refined);
      }
      paths.push_back(std::move(path));
    }
  }
  return paths;
}

}  // namespace ms::viz
