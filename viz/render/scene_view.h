#pragma once
// SceneView: the one rendering facade of MorphoSphere. It shows triangle surfaces (optionally
// colour-mapped by a per-vertex scalar), landmark spheres with labels and a scalar bar, renders
// into a native window handed over by the GUI, and renders offscreen for figures and tests.
// No VTK type appears here: the GUI includes this header and nothing of VTK.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "viz/render/color_map.h"

namespace ms::viz {

struct SurfaceStyle {
  Rgb color{0.89, 0.85, 0.78};  // a bone tone, readable on light and dark backgrounds
  double opacity = 1.0;
  bool lit = true;         // false: unshaded flat colours (exact colour-map colours in the image)
  bool showEdges = false;  // draw the triangle edges over the surface
};

struct ScalarColoring {
  std::string name;            // title of the scalar bar
  std::vector<double> values;  // one per vertex of the surface
  ColorMap map = ColorMap::Viridis;
  std::optional<double> minimum;  // default: smallest value
  std::optional<double> maximum;  // default: largest value
  bool symmetricAroundZero = false;  // range [-m, m], m = max |value| (diverging maps of signed fields)
  bool showScalarBar = true;
};

struct Landmark {
  std::string label;
  Vec3 position = Vec3::Zero();
};

struct LandmarkStyle {
  Rgb color{0.80, 0.16, 0.14};
  double radiusRelative = 0.012;  // sphere radius as a fraction of the scene's bounding-box diagonal
  bool showLabels = true;
};

// Camera placements looking at the scene centre from the named side (+X: camera on the +X axis).
enum class StandardView { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ, Isometric };

enum class MouseButton { Left, Middle, Right };

struct KeyModifiers {
  bool shift = false;
  bool control = false;
};

// 8-bit RGB pixels, row-major, top row first.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // 3 * width * height
  std::array<std::uint8_t, 3> at(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return {pixels[i], pixels[i + 1], pixels[i + 2]};
  }
};

// Empty when an OpenGL window can be opened here (an X display is reachable), else the reason.
std::string renderingUnavailableReason();

class SceneView {
public:
  using SurfaceId = int;

  SceneView();
  ~SceneView();
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  // --- scene content -------------------------------------------------------------------------
  // Throws InvalidInputError when a triangle refers to a vertex that does not exist.
  SurfaceId addSurface(const TriangleMesh& mesh, const SurfaceStyle& style = {});
  // Throws InvalidInputError when the value count differs from the surface's vertex count.
  void setScalars(SurfaceId surface, const ScalarColoring& coloring);
  void clearScalars(SurfaceId surface);
  void setStyle(SurfaceId surface, const SurfaceStyle& style);
  void setVisible(SurfaceId surface, bool visible);
  void removeSurface(SurfaceId surface);
  void clear();  // surfaces and landmarks
  int surfaceCount() const;
  void setLandmarks(const std::vector<Landmark>& landmarks, const LandmarkStyle& style = {});

  // A small X/Y/Z triad in the lower-left corner (off by default).
  void setOrientationAxesVisible(bool visible);

  // Solid background, or a vertical gradient from `bottom` to `top`.
  void setBackground(const Rgb& bottom, const std::optional<Rgb>& top = std::nullopt);

  // --- camera ----------------------------------------------------------------------------------
  void resetCamera();  // whole scene in view, keeps the viewing direction
  void setStandardView(StandardView view);

  // Mouse interaction in window pixels, origin top-left (as Qt reports them). Left drag rotates
  // (shift+left or middle pans, control+left or right zooms); wheel steps > 0 zoom in.
  void mousePress(MouseButton button, int x, int y, KeyModifiers modifiers = {});
  void mouseMove(int x, int y);
  void mouseRelease(MouseButton button, int x, int y);
  void wheel(double steps);

  // --- on-screen rendering ------------------------------------------------------------------
  // Renders into an existing native window (X11 Window id); the caller keeps the window alive
  // until detachFromWindow() or destruction, and reports size changes in device pixels.
  void attachToNativeWindow(std::uintptr_t windowId, int width, int height);
  void resizeWindow(int width, int height);
  void detachFromWindow();
  bool isAttached() const;
  void render();  // no-op when not attached; returns once the X server has the frame

  // --- offscreen rendering ---------------------------------------------------------------------
  // The same scene and camera at the given size. Throws ms::Error when no display is reachable.
  RgbImage renderImage(int width, int height) const;
  // Writes a PNG of the given size (atomically). Throws FileError when it cannot be written.
  void exportPng(const std::filesystem::path& path, int width, int height) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ms::viz
