#pragma once
// The interface between morphosphere-cli and its rendering module (libmorphosphere-render.so, built
// from app/cli/render_module/), which the CLI dlopen()s only for `render`, so that no other command
// loads VTK and OpenGL at start-up (as app/cli/vtk_formats_abi.h does for the VTK formats).
// Both sides are compiled from this header in the same build; version and layout sizes reject a
// module from another build.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "viz/views/figure.h"

namespace ms::cli {

inline constexpr std::uint32_t kRenderAbiVersion = 1;
inline constexpr const char* kRenderEntrySymbol = "morphosphere_render";

struct RenderRequest {
  enum class Mode { Figure, PaperSet, MorphFrames };
  Mode mode = Mode::Figure;
  std::filesystem::path results;
  std::filesystem::path out;  // a file (Figure) or a folder (PaperSet, MorphFrames)
  viz::FigureSpec spec;
  int width = 1600;
  int height = 1200;
  bool transparent = false;
  int frames = 0;
};

struct RenderTable {
  std::uint32_t abiVersion = 0;
  std::size_t tableSize = 0;
  std::size_t requestSize = 0;
  std::size_t specSize = 0;
  // Empty when OpenGL rendering is possible here, else why not.
  std::string (*unavailableReason)() = nullptr;
  // Renders what the request asks and returns the files written. Throws the ms:: errors of
  // viz/views/figure.h (InvalidInputError for bad input, FileError when it cannot be written).
  std::vector<std::filesystem::path> (*render)(const RenderRequest& request) = nullptr;
};

constexpr RenderTable renderLayout() {
  RenderTable t;
  t.abiVersion = kRenderAbiVersion;
  t.tableSize = sizeof(RenderTable);
  t.requestSize = sizeof(RenderRequest);
  t.specSize = sizeof(viz::FigureSpec);
  return t;
}

constexpr bool sameLayout(const RenderTable& module) {
  constexpr RenderTable here = renderLayout();
  return module.abiVersion == here.abiVersion && module.tableSize == here.tableSize &&
         module.requestSize == here.requestSize && module.specSize == here.specSize;
}

using RenderEntry = const RenderTable* (*)();

}  // namespace ms::cli
