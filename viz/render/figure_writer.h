#pragma once
// Internal to viz/render: the file half of a figure export, shared by SceneView and ChartView.
// Every file is written atomically (a temporary in the target's folder, renamed over the target).
#include <cstdint>
#include <vector>

#include "viz/render/figure_output.h"

class vtkRenderWindow;

namespace ms::viz::detail {

// Encodes width x height pixels of `channels` (3: RGB, 4: RGBA) bytes as PNG at out.path.
// Throws FileError when it cannot be written.
void writePng(const FigureOutput& out, std::vector<std::uint8_t>& pixels, int channels, bool bottomRowFirst);

// SVG, PDF or EPS of what `window` shows (just rendered at out's size), text as text, through GL2PS.
void writeVectorFigure(const FigureOutput& out, vtkRenderWindow& window);

}  // namespace ms::viz::detail
