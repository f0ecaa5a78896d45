#pragma once
// The surface views of the method's visual half (Specht, Lebrun & Zollikofer 2007, sec. 4), each a
// small object with typed options that adds its layers to a SceneView (apply) and rewrites them in
// place (update) when the surface moves, e.g. in a morph. Geometry comes in posed world coordinates
// (view_pose.h); the sphere positions are the surface's sphere image (for a remesh: the icosphere).
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/results/results_folder.h"
#include "viz/render/scene_view.h"
#include "viz/views/sphere_texture_mapping.h"
#include "viz/views/spherical_grid.h"

namespace ms::viz {

// Lift of lines and arrow origins off the surface, as a fraction of the bounding-box diagonal: small
// enough to look attached at any zoom, large enough that no triangle of a level-7 remesh covers them.
constexpr double kDefaultLiftRelative = 0.0015;

struct GridViewOptions {
  double spacingDegrees = 10.0;
  GridFamilies families = GridFamilies::Both;
  Rgb color{0.12, 0.12, 0.14};
  double width = 1.6;  // pixels at a 1000-pixel-high image (the engine scales with the image)
  double liftRelative = kDefaultLiftRelative;
};

// The spherical coordinate grid on a surface; it follows the surface through update().
class SphericalGridView {
public:
  // frame: sphere -> grid coordinates (gridFrame in view_pose.h). Throws InvalidInputError as
  // extractSphericalGrid, or when the sphere and the surface differ in vertex count.
  SphericalGridView(const TriangleMesh& surface, const std::vector<Vec3>& spherePositions, const Eigen::Matrix3d& frame,
                    const GridViewOptions& options = {});
  SceneView::LayerId apply(SceneView& view);
  void update(SceneView& view, const std::vector<Vec3>& vertices);  // same connectivity, in place
  const SurfacePolylines& lines() const { return lines_; }
  // The lifted 3D line points for these vertex positions (what apply/update draw).
  std::vector<Vec3> linePoints(const std::vector<Vec3>& vertices) const;

private:
  std::vector<Triangle> triangles_;
  std::vector<Vec3> vertices_;
  SurfacePolylines lines_;
  GridViewOptions options_;
  double lift_ = 0.0;
  std::optional<SceneView::LayerId> layer_;
};

struct LodWireframeOptions {
  int level = 3;  // the coarse icosphere level whose edges are drawn
  Rgb color{0.10, 0.10, 0.12};
  double width = 1.4;
  double liftRelative = kDefaultLiftRelative;
};

// The edges of a coarser icosphere level drawn on a remesh (paths of its own edges).
class LodWireframeView {
public:
  LodWireframeView(const TriangleMesh& remesh, const LodWireframeOptions& options = {});
  SceneView::LayerId apply(SceneView& view);
  void update(SceneView& view, const std::vector<Vec3>& vertices);

private:
  std::vector<Vec3> points(const std::vector<Vec3>& vertices) const;
  TriangleMesh mesh_;
  std::vector<int> usedVertices_;           // line point i = lifted vertex usedVertices_[i]
  std::vector<std::vector<int>> polylines_;  // indices into usedVertices_
  LodWireframeOptions options_;
  double lift_ = 0.0;
  std::optional<SceneView::LayerId> layer_;
};

// The two textures that ship with the program (deterministic, generated here; the PNGs in
// resources/textures/ are written from these by morphosphere-texture-generator).
// Rows top first (row 0 = v = 0 = the north pole θ = 0).
TextureImage checkerboardTexture(int width = 1024, int height = 512, int squaresAround = 36);
TextureImage graticuleTexture(int width = 2048, int height = 1024, double spacingDegrees = 10.0);
// Writes an RGBA texture as PNG (atomically).
void writeTexturePng(const TextureImage& image, const std::filesystem::path& path);

// An image on the surface with u = φ/2π, v = θ/π; the seam vertices are split (no smeared band).
class TextureView {
public:
  TextureView(const TriangleMesh& surface, const std::vector<Vec3>& spherePositions, const Eigen::Matrix3d& frame,
              TextureImage image, const SurfaceStyle& style = {});
  SceneView::SurfaceId apply(SceneView& view);
  void update(SceneView& view, const std::vector<Vec3>& vertices);
  const SeamSplitSurface& split() const { return split_; }

private:
  SeamSplitSurface split_;
  std::vector<Vec3> vertices_;
  TextureImage image_;
  SurfaceStyle style_;
  std::optional<SceneView::SurfaceId> surface_;
};

// The camera-fixed grid ("slide projector"): every frame the texture coordinates follow the
// object's rotation relative to the camera, so the grid's poles stay at the top and bottom of the
// screen and its 0-meridian faces the viewer. sphereToWorld carries the sphere image into the
// world (posed) frame: pose.rotation · sphereToSurfaceRotation.
class CameraFixedGridView {
public:
  CameraFixedGridView(const TriangleMesh& surface, const std::vector<Vec3>& spherePositions,
                      const Eigen::Matrix3d& sphereToWorld, TextureImage image, const SurfaceStyle& style = {});
  SceneView::SurfaceId apply(SceneView& view);
  // Reads view.cameraRotation() and rewrites the texture coordinates in place.
  void update(SceneView& view);
  void updatePositions(SceneView& view, const std::vector<Vec3>& vertices);
  // The grid frame for a camera rotation (rows: camera right, up, back in world coordinates).
  Eigen::Matrix3d frameFor(const Eigen::Matrix3d& cameraRotation) const { return cameraRotation * sphereToWorld_; }
  // The same coordinates per vertex on the CPU (unshared triangles; a reference for the shader).
  const CameraFixedTextureCoordinates& coordinates() const { return coordinates_; }

private:
  CameraFixedTextureCoordinates coordinates_;
  std::vector<Triangle> triangles_;
  std::vector<Vec3> vertices_;
  std::vector<Vec3> spherePositions_;
  Eigen::Matrix3d sphereToWorld_;
  TextureImage image_;
  SurfaceStyle style_;
  std::optional<SceneView::SurfaceId> surface_;
};

// A signed per-vertex field on a surface with a diverging map and a symmetric range [-m, m].
struct DivergingFieldOptions {
  std::string title;                // scalar bar title
  std::string units;                // e.g. "unit-volume lengths"
  ColorMap map = ColorMap::GreenRed;
  std::optional<double> maxAbs;     // default: max |value|
};

// Normal displacement (sign: outward > 0, red by default; inward green) on the reference surface.
DivergingFieldOptions normalDisplacementColoring(ColorMap map = ColorMap::GreenRed);
// Local growth log(A_i/A_R) (expansion > 0: yellow; contraction: purple).
DivergingFieldOptions growthColoring(ColorMap map = ColorMap::PurpleYellow);

// The surface with the field; returns its id.
SceneView::SurfaceId addDivergingField(SceneView& view, const TriangleMesh& surface, const std::vector<double>& values,
                                       const DivergingFieldOptions& options, const SurfaceStyle& style = {});

struct TangentialArrowOptions {
  // Arrows at the vertices of this icosphere level (an even subsample of the semilandmarks: the
  // first vertices of a remesh); for a surface that is not a remesh, every n-th vertex with n chosen
  // to give as many arrows.
  int sampleLevel = 3;
  // Length scale: the longest arrow is this fraction of the bounding-box diagonal (the scale factor
  // actually used is reported by scale()).
  double longestRelative = 0.07;
  std::optional<double> scale;  // fixed scale instead (world length per unit of displacement)
  Rgb color{0.08, 0.08, 0.10};
};

// Tangential displacement as arrows lying on the surface: origins lifted off the surface by the
// arrow's head radius (so the glyph is never inside it), vectors tangential (as the field is).
class TangentialArrowsView {
public:
  TangentialArrowsView(const TriangleMesh& surface, const std::vector<Vec3>& tangential,
                       const TangentialArrowOptions& options = {});
  SceneView::LayerId apply(SceneView& view);
  double scale() const { return scale_; }
  const std::vector<Vec3>& origins() const { return origins_; }
  const std::vector<Vec3>& vectors() const { return vectors_; }
  const std::vector<int>& sampledVertices() const { return sampled_; }

private:
  std::vector<int> sampled_;
  std::vector<Vec3> origins_, vectors_;
  double scale_ = 1.0;
  TangentialArrowOptions options_;
};

// Landmarks as labelled spheres.
void showLandmarks(SceneView& view, const std::vector<LabelledPoint>& landmarks, const LandmarkStyle& style = {});

}  // namespace ms::viz
