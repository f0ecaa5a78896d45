#pragma once
// Internal to viz/render: the file half of a figure export, shared by SceneView and ChartView.
// Every file is written atomically (a temporary in the target's folder, renamed over the target).
#include <cstdint>
#include <string>
#include <vector>

#include "viz/render/figure_output.h"

class vtkRenderWindow;

namespace ms::viz::detail {

// Throws InvalidInputError naming the size unless both sides are in [1, kMaxFigureSide].
void requireFigureSize(int width, int height);

// Encodes width x height pixels of `channels` (3: RGB, 4: RGBA) bytes as PNG at out.path.
// Throws FileError when it cannot be written.
// encodeSeconds / writeSeconds (optional) receive the time of the compression and of the write.
void writePng(const FigureOutput& out, std::vector<std::uint8_t>& pixels, int channels, bool bottomRowFirst,
              double* encodeSeconds = nullptr, double* writeSeconds = nullptr);

// PNG bytes of width x height pixels (bottom row first) at a zlib level (0-9).
std::string encodePng(int width, int height, std::vector<std::uint8_t>& pixels, int channels, int level);

// SVG, PDF or EPS of what `window` shows (just rendered at out's size), text as text, through GL2PS.
// GL2PS (VTK's OpenGL2 exporter) rasterizes 3D props, and its SVG writer cannot embed that raster
// (Debian's gl2ps has no PNG support): `svgUnderlayPng`, the scene drawn without its text, is then
// embedded as the SVG's bottom image so surfaces and lines are not silently lost.
void writeVectorFigure(const FigureOutput& out, vtkRenderWindow& window, const std::string* svgUnderlayPng = nullptr);

}  // namespace ms::viz::detail
