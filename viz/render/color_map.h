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
  // Diverging, the method paper's normal-displacement colours (Specht et al. 2007, Fig. 6c):
  // green (inward, t = 0) - light grey (no change) - red (outward, t = 1); endpoints are ColorBrewer
  // RdYlGn's #1a9850 and #d73027 (Harrower & Brewer 2003), linear through #f2f2f2.
  GreenRed,
  // Diverging, the method paper's growth colours (Fig. 6d): purple (contraction, t = 0) - light grey -
  // yellow (expansion, t = 1); endpoints ColorBrewer PuOr's #542788 and Dark2's yellow #e6ab02,
  // linear through #f2f2f2.
  PurpleYellow,
  // Diverging and colour-blind safe (distinguishable with deuteranopia and protanopia): ColorBrewer
  // blue #2166ac (ColorBrewer RdBu) - #f2f2f2 - orange #e08214 (ColorBrewer PuOr), linear.
  BlueOrange,
};

// The colour of `t` (clamped to [0, 1]) in `map`.
Rgb colorMapAt(ColorMap map, double t);

// "cool-warm", "viridis", "green-red", "purple-yellow" or "blue-orange".
std::string colorMapName(ColorMap map);

}  // namespace ms::viz
