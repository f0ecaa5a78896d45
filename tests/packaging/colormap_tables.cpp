#include "tests/packaging/colormap_tables.h"

#include <cmath>
#include <cstdio>

#include "viz/render/color_map.h"

namespace ms::test {

std::vector<ColorMapTable> colorMapTables() {
  std::vector<ColorMapTable> tables;
  // Every value of viz::ColorMap; a new map gets its table by being added here.
  for (viz::ColorMap map : {viz::ColorMap::CoolWarm, viz::ColorMap::Viridis}) {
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
