#include "tests/packaging/colormap_tables.h"

#include <cmath>
#include <cstdio>

#include "viz/render/color_map.h"

namespace ms::test {

std::vector<ColorMapTable> colorMapTables() {
  std::vector<ColorMapTable> tables;
  // Every value of viz::ColorMap: the enumerators run from 0 without gaps, and colorMapName names
  // each of them ("unknown" past the last), so a new map gets its table without a change here.
  for (int k = 0;; ++k) {
    const auto map = static_cast<viz::ColorMap>(k);
    if (viz::colorMapName(map) == "unknown") break;
    ColorMapTable table{viz::colorMapName(map) + ".csv", "t,r,g,b,r8,g8,b8\n"};
    for (int i = 0; i < 256; ++i) {
      const double t = i / 255.0;
      const viz::Rgb c = viz::colorMapAt(map, t);
      auto byte = [](double v) { return static_cast<int>(std::lround(v * 255.0)); };
      char row[128];
      std::snprintf(row, sizeof row, "%.6f,%.6f,%.6f,%.6f,%d,%d,%d\n", t, c.r, c.g, c.b, byte(c.r), byte(c.g), byte(c.b));
      table.csv += row;
    }
    tables.push_back(std::move(table));
  }
  return tables;
}

}  // namespace ms::test
