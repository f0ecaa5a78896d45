// morphosphere-texture-generator OUT_DIR: writes the two textures that ship with the program,
// checkerboard.png and graticule.png, from the same deterministic generators the texture view uses
// (viz/views/surface_views.h), so resources/textures/ can always be regenerated bit for bit.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "viz/views/surface_views.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: morphosphere-texture-generator OUT_DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    ms::viz::writeTexturePng(ms::viz::checkerboardTexture(), dir / "checkerboard.png");
    ms::viz::writeTexturePng(ms::viz::graticuleTexture(), dir / "graticule.png");
    std::printf("wrote %s and %s\n", (dir / "checkerboard.png").c_str(), (dir / "graticule.png").c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "morphosphere-texture-generator: %s\n", e.what());
    return 1;
  }
  return 0;
}
