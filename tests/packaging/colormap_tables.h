#pragma once
// The colour-map tables shipped in resources/colormaps/, generated from viz's colorMapAt.
#include <string>
#include <vector>

namespace ms::test {

struct ColorMapTable {
  std::string fileName;  // e.g. "viridis.csv"
  std::string csv;       // header t,r,g,b,r8,g8,b8 then 256 rows, t = i/255
};

// One table per colour map of viz/render/color_map.h.
std::vector<ColorMapTable> colorMapTables();

}  // namespace ms::test
