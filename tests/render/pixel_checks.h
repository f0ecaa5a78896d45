#pragma once
// Pixel helpers shared by the render tests: colours as 0-255 triples and their difference.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include "viz/render/color_map.h"
#include "viz/render/scene_view.h"

namespace ms::test {

// The render tests' background: a mid blue, far from the surfaces' colours and the colour maps' ends.
inline const viz::Rgb kBackground{0.2, 0.4, 0.6};

inline std::array<int, 3> bytes(const viz::Rgb& c) {
  return {static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)),
          static_cast<int>(std::lround(c.b * 255))};
}

inline std::array<int, 3> pixel(const viz::RgbImage& image, int x, int y) {
  const auto p = image.at(x, y);
  return {p[0], p[1], p[2]};
}

inline int maxChannelDifference(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

}  // namespace ms::test
