#include "viz/views/sphere_texture_mapping.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "viz/views/spherical_grid.h"

namespace ms::viz {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPoleSine = 1e-9;  // sin θ below this: the corner is at a pole

std::vector<Vec3> unitPositions(const std::vector<Triangle>& triangles, const std::vector<Vec3>& spherePositions) {
  std::vector<Vec3> unit(spherePositions.size());
  for (std::size_t v = 0; v < spherePositions.size(); ++v) {
    const double length = spherePositions[v].norm();
    if (!(length > 0.0) || !std::isfinite(length)) {
      throw InvalidInputError("Sphere position of vertex " + std::to_string(v) + " is zero or not finite.");
    }
    unit[v] = spherePositions[v] / length;
  }
  for (const Triangle& t : triangles) {
    for (int c : t) {
      if (c < 0 || c >= static_cast<int>(unit.size())) {
        throw InvalidInputError("Triangle corner " + std::to_string(c) + " has no sphere position.");
      }
    }
  }
  return unit;
}

// Unwraps the u of one triangle in place: the cyclic shift (corners below the chosen smallest move
// to u + 1) with the smallest u span, so no triangle interpolates across the seam; pole corners take
// the mean of the others. Returns which corners changed.
template <class Scalar>
std::array<bool, 3> unwrapTriangle(std::array<Scalar, 3>& u, const std::array<bool, 3>& atPole) {
  std::array<bool, 3> shifted{false, false, false};
  int best = -1;
  Scalar bestSpan = 2;
  for (int i = 0; i < 3; ++i) {
    if (atPole[i]) continue;
    Scalar hi = u[i];
    for (int j = 0; j < 3; ++j) {
      if (!atPole[j]) hi = std::max(hi, u[j] < u[i] ? u[j] + 1 : u[j]);
    }
    if (hi - u[i] < bestSpan) {
      bestSpan = hi - u[i];
      best = i;
    }
  }
  if (best >= 0) {
    const Scalar lo = u[best];
    for (int j = 0; j < 3; ++j) {
      if (!atPole[j] && u[j] < lo) {
        u[j] += 1;
        shifted[j] = true;
      }
    }
  }
  int others = 0;
  Scalar sum = 0;
  for (int i = 0; i < 3; ++i) {
    if (!atPole[i]) {
      sum += u[i];
      ++others;
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (atPole[i]) {
      u[i] = others > 0 ? sum / Scalar(others) : Scalar(0.5);
      shifted[i] = true;
    }
  }
  return shifted;
}

// atan2 for float with a polynomial for atan on [0, 1] (Abramowitz & Stegun 4.4.49, |ε| <= 1e-5).
inline float fastAtan2(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float big = std::max(ax, ay), small = std::min(ax, ay);
  if (big == 0.0f) return 0.0f;
  const float a = small / big, s = a * a;
  float r = a * (0.9998660f + s * (-0.3302995f + s * (0.1801410f + s * (-0.0851330f + s * 0.0208351f))));
  if (ay > ax) r = 1.57079632679f - r;
  if (x < 0.0f) r = 3.14159265359f - r;
  return y < 0.0f ? -r : r;
}

}  // namespace

SeamSplitSurface splitAtSeam(const std::vector<Triangle>& triangles, const std::vector<Vec3>& spherePositions,
                             const Eigen::Matrix3d& frame) {
  const std::vector<Vec3> unit = unitPositions(triangles, spherePositions);
  SeamSplitSurface out;
  const int n = static_cast<int>(unit.size());
  out.sourceVertex.resize(n);
  out.uv.resize(n);
  std::vector<bool> atPole(n);
  for (int v = 0; v < n; ++v) {
    const GridCoordinates c = gridCoordinates(frame, unit[v]);
    out.sourceVertex[v] = v;
    out.uv[v] = Vec2(c.phi / (2.0 * kPi), c.theta / kPi);
    atPole[v] = std::sin(c.theta) < kPoleSine;
  }
  // A shifted corner becomes a new vertex, shared by every triangle that needs the same copy
  // (seam copies: one per vertex; pole copies: one per triangle, their u differs).
  std::map<int, int> seamCopy;
  out.triangles = triangles;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const Triangle& t = triangles[f];
    std::array<double, 3> u{out.uv[t[0]].x(), out.uv[t[1]].x(), out.uv[t[2]].x()};
    const std::array<bool, 3> pole{atPole[t[0]], atPole[t[1]], atPole[t[2]]};
    const std::array<bool, 3> shifted = unwrapTriangle(u, pole);
    for (int i = 0; i < 3; ++i) {
      if (!shifted[i]) continue;
      const int v = t[i];
      int copy;
      if (!pole[i]) {
        const auto [it, inserted] = seamCopy.try_emplace(v, static_cast<int>(out.sourceVertex.size()));
        copy = it->second;
        if (!inserted) {
          out.triangles[f][i] = copy;
          continue;
        }
      } else {
        copy = static_cast<int>(out.sourceVertex.size());
      }
      out.sourceVertex.push_back(v);
      out.uv.emplace_back(u[i], out.uv[v].y());
      out.triangles[f][i] = copy;
    }
  }
  return out;
}

std::vector<Vec3> splitPositions(const SeamSplitSurface& split, const std::vector<Vec3>& positions) {
  std::vector<Vec3> out(split.sourceVertex.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = positions.at(static_cast<std::size_t>(split.sourceVertex[k]));
  return out;
}

CameraFixedTextureCoordinates::CameraFixedTextureCoordinates(const std::vector<Triangle>& triangles,
                                                             const std::vector<Vec3>& spherePositions)
    : triangles_(triangles) {
  const std::vector<Vec3> unit = unitPositions(triangles, spherePositions);
  unitSphere_.resize(unit.size());
  for (std::size_t v = 0; v < unit.size(); ++v) unitSphere_[v] = unit[v].cast<float>();
}

std::vector<Triangle> CameraFixedTextureCoordinates::unsharedTriangles() const {
  std::vector<Triangle> out(triangles_.size());
  for (std::size_t f = 0; f < out.size(); ++f) {
    const int base = static_cast<int>(3 * f);
    out[f] = {base, base + 1, base + 2};
  }
  return out;
}

std::vector<Vec3> CameraFixedTextureCoordinates::unsharedPositions(const std::vector<Vec3>& positions) const {
  std::vector<Vec3> out(3 * triangles_.size());
  for (std::size_t f = 0; f < triangles_.size(); ++f) {
    for (int i = 0; i < 3; ++i) out[3 * f + i] = positions.at(static_cast<std::size_t>(triangles_[f][i]));
  }
  return out;
}

void CameraFixedTextureCoordinates::update(const Eigen::Matrix3d& frame, std::vector<Vec2>& uv) const {
  const Eigen::Matrix3f m = frame.cast<float>();
  vertexUv_.resize(unitSphere_.size());
  uv.resize(3 * triangles_.size());
  constexpr float kInvTwoPi = 0.159154943f, kInvPi = 0.318309886f;
  const int threads = hardwareThreadCount();
  // Every element is written by one chunk only: the result does not depend on the thread count.
  // A pole corner (φ undefined) is flagged by u = -1 (u itself is always >= 0).
  parallelForChunks(static_cast<std::int64_t>(unitSphere_.size()), threads, [&](std::int64_t begin, std::int64_t end, std::int64_t) {
    for (std::int64_t v = begin; v < end; ++v) {
      const Eigen::Vector3f q = m * unitSphere_[static_cast<std::size_t>(v)];
      const float r = std::sqrt(q.x() * q.x() + q.z() * q.z());
      float phi = fastAtan2(q.x(), q.z());
      if (phi < 0.0f) phi += 6.28318530718f;
      vertexUv_[static_cast<std::size_t>(v)] = Eigen::Vector2f(r < 1e-6f ? -1.0f : phi * kInvTwoPi, fastAtan2(r, q.y()) * kInvPi);
    }
  }, 16384);
  parallelForChunks(static_cast<std::int64_t>(triangles_.size()), threads, [&](std::int64_t begin, std::int64_t end, std::int64_t) {
    for (std::int64_t f = begin; f < end; ++f) {
      const Triangle& t = triangles_[static_cast<std::size_t>(f)];
      const Eigen::Vector2f& a = vertexUv_[t[0]];
      const Eigen::Vector2f& b = vertexUv_[t[1]];
      const Eigen::Vector2f& c = vertexUv_[t[2]];
      std::array<float, 3> u{a.x(), b.x(), c.x()};
      const float lo = std::min({u[0], u[1], u[2]}), hi = std::max({u[0], u[1], u[2]});
      if (lo < 0.0f || hi - lo > 0.5f) {  // at a pole or across the seam: unwrap (rare)
        const std::array<bool, 3> pole{u[0] < 0.0f, u[1] < 0.0f, u[2] < 0.0f};
        unwrapTriangle(u, pole);
      }
      Vec2* out = &uv[3 * static_cast<std::size_t>(f)];
      out[0] = Vec2(u[0], a.y());
      out[1] = Vec2(u[1], b.y());
      out[2] = Vec2(u[2], c.y());
    }
  }, 32768);
}

}  // namespace ms::viz
