#pragma once
// What a figure export writes: one description shared by the scene and chart views, the GUI's
// export dialog and `morphosphere-cli render`. No VTK type here.
#include <filesystem>

namespace ms::viz {

struct FigureOutput {
  enum class Format { Png, Svg, Pdf, Eps };
  std::filesystem::path path;
  int width = 1600;   // pixels (vector formats: the page size in points)
  int height = 1200;
  Format format = Format::Png;
  bool transparentBackground = false;  // PNG: RGBA with alpha 0 where nothing is drawn
  // Largest side of one rendered tile; 0: the OpenGL limit of this machine. Larger images are
  // rendered in tiles and assembled (set it small to exercise tiling on any machine).
  int maxTileSide = 0;
  // zlib level of the PNG (0-9); -1: 6 for images up to 4 megapixels, 1 above (compression
  // dominates the export time of large figures; level 1 files are about 1.3x larger).
  int pngCompressionLevel = -1;
};

// The largest image side accepted (requests above it get InvalidInputError).
constexpr int kMaxFigureSide = 16384;

// The format named by the path's extension (.png .svg .pdf .eps, any case); throws
// InvalidInputError for another extension.
FigureOutput::Format figureFormatFromPath(const std::filesystem::path& path);

}  // namespace ms::viz
