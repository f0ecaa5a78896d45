#pragma once
// Reading a PNG into the facade's RGBA image (textures, baselines); writing goes through the
// figure export.
#include <filesystem>

#include "viz/render/scene_view.h"

namespace ms::viz {

// Any 8-bit PNG (grey, grey+alpha, RGB, RGBA) as RGBA, rows top first. Throws FileError naming the
// file when it is missing, not a PNG, or not 8-bit.
TextureImage readPngImage(const std::filesystem::path& path);

}  // namespace ms::viz
