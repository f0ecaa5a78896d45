#include "core/analysis/unit_volume.h"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "core/common/errors.h"

namespace ms {

double enclosedVolume(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
  // V = 1/6 Σ a·(b×c) over triangles, with a, b, c relative to the centroid to keep terms small.
  Vec3 origin = Vec3::Zero();
  for (const Vec3& p : positions) origin += p;
  if (!positions.empty()) origin /= static_cast<double>(positions.size());
  double volume = 0.0;
  for (const Triangle& t : triangles) {
    const Vec3 a = positions[t[0]] - origin;
    const Vec3 b = positions[t[1]] - origin;
    const Vec3 c = positions[t[2]] - origin;
    volume += a.dot(b.cross(c));
  }
  return volume / 6.0;
}

UnitVolumeScaling unitVolumeScaling(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                                    const std::string& what) {
  UnitVolumeScaling result;
  result.volume = enclosedVolume(positions, triangles);
  if (!std::isfinite(result.volume) || result.volume <= 0.0) {
    throw InvalidInputError("Cannot scale " + what + " to unit volume: its signed enclosed volume is " +
                            std::to_string(result.volume) +
                            "; the remesh must be closed, outward-oriented and non-degenerate.");
  }
  result.scale = 1.0 / std::cbrt(result.volume);
  return result;
}

std::vector<Vec3> scaled(const std::vector<Vec3>& positions, double scale) {
  std::vector<Vec3> out(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) out[i] = positions[i] * scale;
  return out;
}

}  // namespace ms
