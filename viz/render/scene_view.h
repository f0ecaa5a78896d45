#pragma once
// SceneView: the one rendering facade of MorphoSphere. It shows layers — triangle surfaces
// (optionally colour-mapped by a per-vertex scalar or textured), landmark glyphs with labels, line
// sets, arrow glyphs and a labelled scalar bar — renders into a native window handed over by the
// GUI, and renders offscreen for figures and tests. Layers keep their VTK data objects: new
// positions, scalars, ranges or texture coordinates are written in place and cost one upload and
// one render, never a rebuilt prop. Picking is an exact CPU ray cast (core TriangleBvh::firstHit).
// No VTK type appears here: the GUI includes this header and nothing of VTK. See docs/visualization.md.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <utility>

#include "core/mesh/surface_point.h"
#include "core/mesh/triangle_mesh.h"
#include "viz/render/color_map.h"
#include "viz/render/figure_output.h"

namespace ms::viz {

struct SurfaceStyle {
  Rgb color{0.89, 0.85, 0.78};  // a bone tone, readable on light and dark backgrounds
  double opacity = 1.0;
  bool lit = true;         // false: unshaded flat colours (exact colour-map colours in the image)
  bool showEdges = false;  // draw the triangle edges over the surface
};

struct ScalarColoring {
  std::string name;            // title of the scalar bar
  std::string units;           // shown after the name: "Normal displacement (mm)"; empty: none
  std::vector<double> values;  // one per vertex of the surface
  ColorMap map = ColorMap::Viridis;
  std::optional<double> minimum;  // default: smallest value
  std::optional<double> maximum;  // default: largest value
  bool symmetricAroundZero = false;  // range [-m, m], m = max |value| (diverging maps of signed fields)
  bool showScalarBar = true;
};

// Placed: confirmed by the user. Proposed: suggested (e.g. transferred from a template), drawn in
// another colour as a hollow ring, until confirmed.
enum class LandmarkState { Placed, Proposed };

struct Landmark {
  std::string label;
  Vec3 position = Vec3::Zero();
  LandmarkState state = LandmarkState::Placed;
  bool current = false;  // highlighted: larger, in `currentColor`
};

struct LandmarkStyle {
  Rgb color{0.80, 0.16, 0.14};          // placed
  Rgb proposedColor{0.10, 0.55, 0.95};  // proposed (blue: distinct from red for colour-blind readers too)
  Rgb currentColor{1.00, 0.80, 0.05};   // the current landmark
  double radiusRelative = 0.012;  // sphere radius as a fraction of the scene's bounding-box diagonal
  double currentScale = 1.6;      // the current landmark's radius relative to the others
  bool showLabels = true;
  // Label height as a fraction of the image height (at least 12 px), so labels stay readable at
  // any figure size.
  double labelHeightRelative = 0.022;
};

// Polylines through `points`: each entry of `polylines` lists point indices in drawing order.
struct LineSet {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> polylines;
};

struct LineStyle {
  Rgb color{0.1, 0.1, 0.1};
  double width = 2.0;           // pixels at a 1000-pixel-high image; scaled with the image height
  bool renderAsTubes = false;   // shaded tubes (impostors) instead of flat lines
  double opacity = 1.0;
};

// One arrow per origin, of length scale * |vector|, pointing along the vector. The caller lifts
// origins off a surface when the arrows should lie on it.
struct ArrowStyle {
  Rgb color{0.1, 0.1, 0.1};
  double scale = 1.0;
  double shaftRadiusRelative = 0.035;  // radii and head length relative to the arrow's length
  double tipRadiusRelative = 0.10;
  double tipLengthRelative = 0.30;
};

// 8-bit RGBA texels, row-major, the first row is v = 0 (the bottom of the image in VTK's sense).
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // 4 * width * height
};

// The image twice side by side (u in [0, 1/2) the first copy). SceneView's textures clamp at the
// edge (no repeat): coordinates that run past u = 1 (a seam-split surface) read the second copy with
// u halved, and the spherical texture's per-fragment u reads where both bilinear neighbours exist.
TextureImage periodicInU(const TextureImage& image);

struct CameraPose {
  Vec3 position = Vec3(0, 0, 1);
  Vec3 focalPoint = Vec3::Zero();
  Vec3 viewUp = Vec3(0, 1, 0);
  double viewAngleDegrees = 30.0;  // vertical
  // The focal point is drawn at normalized device coordinates -windowCentre (0: the middle). A fit
  // moves it left of the middle when the scalar bar's box would otherwise cover the scene.
  Vec2 windowCentre = Vec2::Zero();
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

// Where the time of the last offscreen render or export went (wall clock, seconds).
struct RenderTimings {
  double renderSeconds = 0.0;    // syncing the layers and rendering (first render: context + upload)
  double readBackSeconds = 0.0;  // pixels from OpenGL (and tile assembly)
  double encodeSeconds = 0.0;    // PNG compression, or the vector exporter
  double writeSeconds = 0.0;     // the atomic file write
  int tiles = 1;
};

// Empty when an OpenGL window can be opened here (an X display is reachable), else the reason.
std::string renderingUnavailableReason();

namespace detail {
struct SurfaceLayer;
}

// A surface made ready for a view without one: its normals, VTK arrays, orientation check and pick
// tree, and for a surface of SceneView's default stand-in size its stand-in. Nothing here touches
// a window, so it can be made on any thread (the job that read the mesh): adding it to a view then
// leaves the window's thread only the upload and the frame. Adding it moves its content into the
// view (empty() afterwards). Throws InvalidInputError as SceneView::addSurface does.
class PreparedSurface {
public:
  explicit PreparedSurface(TriangleMesh mesh);
  PreparedSurface(PreparedSurface&&) noexcept;
  PreparedSurface& operator=(PreparedSurface&&) noexcept;
  ~PreparedSurface();
  bool empty() const { return layer_ == nullptr; }

private:
  friend class SceneView;
  PreparedSurface() = default;
  std::unique_ptr<detail::SurfaceLayer> layer_;
};

class SceneView {
public:
  using SurfaceId = int;
  using LayerId = int;  // line and arrow layers; ids never collide with surface ids

  struct SurfacePick {
    SurfaceId surface = 0;
    SurfacePoint point;            // exact triangle + barycentric weights (never snapped to a vertex)
    Vec3 position = Vec3::Zero();  // the world point: the barycentric combination of the corners
  };

  SceneView();
  ~SceneView();
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  // --- scene content -------------------------------------------------------------------------
  // Throws InvalidInputError when a triangle refers to a vertex that does not exist.
  SurfaceId addSurface(const TriangleMesh& mesh, const SurfaceStyle& style = {});
  // The same from a prepared surface, which is left empty; throws InvalidInputError for an empty one.
  SurfaceId addSurface(PreparedSurface&& surface, const SurfaceStyle& style = {});
  // Throws InvalidInputError when the value count differs from the surface's vertex count.
  void setScalars(SurfaceId surface, const ScalarColoring& coloring);
  // New vertex positions, same count (morph frames): points and normals are rewritten in place.
  // Throws InvalidInputError for another count.
  void setSurfacePositions(SurfaceId surface, const std::vector<Vec3>& positions);
  // The colour range of the surface's scalars (and its scalar bar); low < high, both finite.
  void setScalarRange(SurfaceId surface, double low, double high);
  void clearScalars(SurfaceId surface);
  // An RGBA image on the surface with one (u, v) per vertex; replaces the scalar colouring while
  // set. setTextureCoordinates rewrites the coordinates in place (e.g. a camera-fixed grid).
  void setTexture(SurfaceId surface, const TextureImage& image, const std::vector<Vec2>& uvPerVertex);
  void setTextureCoordinates(SurfaceId surface, const std::vector<Vec2>& uvPerVertex);
  void clearTexture(SurfaceId surface);
  // A texture addressed per fragment by spherical coordinates: each vertex carries its sphere
  // direction s, and every fragment computes q = F·s/|s| (F = `frame`, sphere -> grid coordinates),
  // φ = atan2(q_x, q_z) in [0, 2π), θ = angle(q, +y), and samples u = φ/2π, v = θ/π (v = 0 the
  // image's first row). φ is found per fragment, so there is no seam band wherever the seam lies,
  // and setSphericalTextureFrame only changes F (a uniform: nothing is uploaded), e.g. the
  // camera-fixed grid's A·F. Replaces the scalar colouring while set; clearTexture removes it.
  // Throws InvalidInputError for a count other than the vertex count or a zero/non-finite direction.
  void setSphericalTexture(SurfaceId surface, const TextureImage& image, const std::vector<Vec3>& sphereDirections,
                           const Eigen::Matrix3d& frame);
  void setSphericalTextureFrame(SurfaceId surface, const Eigen::Matrix3d& frame);
  // A morph drawn by the vertex shader: the surface's current positions and normals are its start,
  // `end` (same count) its end, uploaded once; setSurfaceMorphT(t) then draws (1 − t)·start + t·end
  // with the normalized lerp of the two endpoints' normals, and a frame uploads nothing (one uniform).
  // The CPU positions (surfaceMesh, pick, bounds) follow t. setSurfacePositions ends the morph.
  // Throws InvalidInputError for another count or a non-finite position, t outside [0, 1].
  void setSurfaceMorph(SurfaceId surface, const std::vector<Vec3>& end);
  void setSurfaceMorphT(SurfaceId surface, double t);
  const TriangleMesh& surfaceMesh(SurfaceId surface) const;
  void setStyle(SurfaceId surface, const SurfaceStyle& style);
  void setVisible(SurfaceId surface, bool visible);
  void removeSurface(SurfaceId surface);
  // The surface out of the view with all it holds (normals, VTK arrays, colouring, the pick tree
  // and stand-in once built), to be added again later without preparing it anew; throws
  // InvalidInputError for an unknown id.
  PreparedSurface takeSurface(SurfaceId surface);
  bool hasSurface(SurfaceId surface) const;
  void clear();  // surfaces, lines, arrows, landmarks and the message
  int surfaceCount() const;
  void setLandmarks(const std::vector<Landmark>& landmarks, const LandmarkStyle& style = {});

  // Lines drawn over surfaces without z-fighting (depth offset towards the camera).
  // Throws InvalidInputError for an index out of range or a polyline of fewer than 2 points.
  LayerId addLines(const LineSet& lines, const LineStyle& style = {});
  void setLinePoints(LayerId layer, const std::vector<Vec3>& points);  // same count, in place (ends a morph)
  // The line set's morph, drawn by the vertex shader like setSurfaceMorph: the current points are
  // the start, `end` (same count) the end; setLineMorphT(t) draws (1 − t)·start + t·end.
  void setLineMorph(LayerId layer, const std::vector<Vec3>& end);
  void setLineMorphT(LayerId layer, double t);
  void setLineStyle(LayerId layer, const LineStyle& style);
  // Throws InvalidInputError when the counts differ or a value is not finite.
  LayerId addArrows(const std::vector<Vec3>& origins, const std::vector<Vec3>& vectors, const ArrowStyle& style = {});
  void setArrows(LayerId layer, const std::vector<Vec3>& origins, const std::vector<Vec3>& vectors);
  void setLayerVisible(LayerId layer, bool visible);
  void removeLayer(LayerId layer);

  // A small X/Y/Z triad in the lower-left corner (off by default).
  void setOrientationAxesVisible(bool visible);

  // A line of text in the middle of the view, in the background's text colour (e.g. while its
  // surface is being prepared); empty: none. clear() removes it.
  void setMessage(const std::string& message);
  // Solid background, or a vertical gradient from `bottom` to `top`.
  void setBackground(const Rgb& bottom, const std::optional<Rgb>& top = std::nullopt);

  // --- moving the camera over a large surface, animating a morph ------------------------------
  // While the camera moves (a drag, from mousePress to mouseRelease, or between setInteracting(true)
  // and setInteracting(false), e.g. around a burst of wheel steps) or a morph animates (between
  // setAnimating(true) and setAnimating(false): a morph playing or its slider dragged), each large
  // surface is drawn as a stand-in of about `triangles` (setInteractionStandIns), so the view keeps
  // up with the mouse or the morph; the first frame after draws it whole again:
  // - a surface whose triangles are an icosphere subdivision (a remesh: level 7, 327,680
  //   triangles) from half of `minimumTriangles` on: its coarsest level of at most `triangles`
  //   (level 6 by default), on its own vertices, so it follows a GPU morph, a texture and a colour
  //   map as the whole surface does, with no build;
  // - any other surface from `minimumTriangles` on: vertex-clustered (built on the first such
  //   frame); a morphing or textured one of these is drawn whole.
  // Picking and projections always use the whole surface; figures (exportFigure, exportPng,
  // renderRgba) are always whole.
  void setInteracting(bool interacting);
  void setAnimating(bool animating);
  bool interacting() const;  // the camera moves or a morph animates
  void setInteractionStandIns(int minimumTriangles, int triangles);
  // Triangles of the surfaces the last frame drew (render() or renderImage), stand-ins counted as
  // drawn.
  std::size_t lastDrawnSurfaceTriangles() const;

  // --- camera ----------------------------------------------------------------------------------
  void resetCamera();  // whole scene in view, keeps the viewing direction
  void setStandardView(StandardView view);
  CameraPose camera() const;
  void setCamera(const CameraPose& pose);
  // Camera at centre + d * direction looking at the scene centre, `up` (made orthogonal) upwards,
  // the whole scene in view. Throws InvalidInputError for a zero direction or up parallel to it.
  void setCameraFitting(const Vec3& direction, const Vec3& up);
  // The device pixels on the right of the viewport that the scalar bar's box and its gap to the
  // scene take (0 without a bar): what the fits above keep free when the scene would reach there,
  // for a caller that frames the scene itself.
  double scalarBarReservedPixels() const;
  // Rows: the camera's right, up and back (towards the viewer) axes in world coordinates, so
  // cameraRotation() * p gives p in camera axes.
  Eigen::Matrix3d cameraRotation() const;

  // --- picking and display <-> world ---------------------------------------------------------
  // Coordinates are LOGICAL pixels, origin top-left, continuous (pixel (i, j) spans [i, i+1) x
  // [j, j+1)), as Qt reports them. The viewport is resizeWindow's (or setViewportSize's) size in
  // DEVICE pixels; logical = device / devicePixelRatio. No window is needed.
  void setDevicePixelRatio(double ratio);  // > 0; default 1
  void setViewportSize(int width, int height);  // device pixels, for use without an attached window
  // The front-most visible surface point under (x, y): an exact ray cast through a triangle tree
  // per surface, built on first use and rebuilt lazily after setSurfacePositions.
  std::optional<SurfacePick> pick(double x, double y) const;
  // Logical pixel of a world point; nullopt behind the camera.
  std::optional<Vec2> worldToDisplay(const Vec3& point) const;
  // The viewing ray through (x, y): origin (on the camera's near side) and unit direction.
  std::pair<Vec3, Vec3> displayToWorldRay(double x, double y) const;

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
  // RGBA (alpha 0 where only background shows when transparentBackground), row-major, top row first.
  std::vector<std::uint8_t> renderRgba(int width, int height, bool transparentBackground, int maxTileSide = 0) const;
  // Writes a PNG of the given size (atomically). Throws FileError when it cannot be written.
  void exportPng(const std::filesystem::path& path, int width, int height) const;
  // The figure as out.format at exactly out.width x out.height (see figure_export.h). Throws
  // InvalidInputError for a size outside [1, kMaxFigureSide], FileError when it cannot be written
  // (no partial file is left), ms::Error when no display is reachable.
  void exportFigure(const FigureOutput& out) const;
  RenderTimings lastRenderTimings() const;
  // The largest tile side OpenGL renders here (min of the renderbuffer and viewport limits).
  int maximumTileSide() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ms::viz
