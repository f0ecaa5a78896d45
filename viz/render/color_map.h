#pragma once
// Colour maps for per-vertex scalar fields. Values are mapped to [0, 1] first, then to colour.
#include <string>

namespace ms::viz {

// Linear RGB in [0, 1].
struct Rgb {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
};

enum class ColorMap {
  // Diverging, for signed fields (differences, residuals): Moreland's "cool to warm",
  // interpolated in his Msh colour space (K. Moreland 2009, "Diverging Color Maps for Scientific
  // Visualization", ISVC, Table/Section 6: endpoints (59,76,192) and (180,4,38)).
  CoolWarm,
  // Sequential, for magnitudes (distortion, distance): matplotlib's viridis, piecewise linear through
  // its nine samples at t = 0, 1/8, ..., 1 (#440154 ... #fde725; van der Walt & Smith 2015).
  Viridis,
};

// The colour of `t` (clamped to [0, 1]) in `map`.
Rgb colorMapAt(ColorMap map, double t);

// "cool-warm" or "viridis".
std::string colorMapName(ColorMap map);

}  // namespace ms::viz
