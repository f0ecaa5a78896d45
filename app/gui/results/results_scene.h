#pragma once
// The 3D scene of one results view, built from viz/views — the objects `morphosphere-cli render`
// draws with, so the window and the figures share one code path (no second renderer): the group
// morph is a viz::MorphView (consistent, or the landmark TPS), every other shape of the folder a
// surface in the same canonical pose (viz::folderGeometry), and on either the overlays the panel
// switches on: spherical grid, LOD wireframe, texture, camera-fixed grid, tangential arrows.
// Qt-free; no VTK type.
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/results/results_folder.h"
#include "viz/render/scene_view.h"
#include "viz/views/spherical_grid.h"

namespace ms::viz {
class MorphView;
class SphericalGridView;
class LodWireframeView;
class TextureView;
class CameraFixedGridView;
}  // namespace ms::viz

namespace ms::gui {

enum class SurfaceTexture { None, Checkerboard, Graticule, CameraFixedGrid };

struct SceneLayers {
  bool grid = true;
  double gridSpacingDegrees = 15.0;
  viz::GridFamilies gridFamilies = viz::GridFamilies::Both;
  bool lod = false;
  int lodLevel = 3;
  SurfaceTexture texture = SurfaceTexture::None;
  bool arrows = false;                 // the comparison's tangential displacement (group morph only)
  int arrowSampleLevel = 3;            // density: an arrow at each vertex of this icosphere level
  double arrowLongestRelative = 0.07;  // scale: the longest arrow / the bounding-box diagonal
  bool edges = false;
};

// Which frame a shape's positions are in: a remesh-connected shape of the analysis (the aligned,
// unit-volume space; posed by the folder's pose) or a specimen's sphere map (turned into the posed
// frame by the sphere-to-surface rotation, so its grid sits as on the surfaces).
enum class SceneSurfaceKind { Remesh, Sphere };

class ResultsScene {
public:
  // Reads the folder's pose and sphere image (throws as viz::folderGeometry).
  ResultsScene(viz::SceneView& view, const ms::ResultsFolder& results);
  ~ResultsScene();
  ResultsScene(const ResultsScene&) = delete;
  ResultsScene& operator=(const ResultsScene&) = delete;

  // The group morph at t through viz::MorphView (tps: the landmark-only TPS morph). The camera is
  // kept unless fitCamera (then call fitCamera once the view has its size).
  void showMorph(bool tps, double t, const SceneLayers& layers, bool fitCamera);
  // Another shape, positions in its own frame (kind); landmarks in the same frame; camera as above.
  void showSurface(const TriangleMesh& surface, SceneSurfaceKind kind, const std::vector<LabelledPoint>& landmarks,
                   const SceneLayers& layers, bool fitCamera);
  void setT(double t);                                   // the morph, in place
  void setPositions(const std::vector<Vec3>& positions);  // the surface, in place (same frame as shown)
  // Overlays rebuilt as asked (the morph itself when its grid's spacing or families change).
  void setLayers(const SceneLayers& layers);
  void cameraMoved();  // the camera-fixed grid follows the camera
  // The figures' default view direction, the shape framed in a view of width × height logical
  // pixels with `reservedRight` pixels on the right left free (for the scalar bar).
  void fitCamera(int width, int height, int reservedRight);
  void clear();

  bool showsMorph() const { return morph_ != nullptr; }
  // The shape's surface (for colour fields), nullopt when nothing is shown.
  std::optional<viz::SceneView::SurfaceId> surface() const;
  const std::vector<Vec3>& positions() const;  // as rendered (posed)
  std::vector<Vec3> posed(const std::vector<Vec3>& positions, SceneSurfaceKind kind) const;

private:
  void clearOverlays();
  void buildOverlays();
  void updateOverlays();
  void showArrows();

  viz::SceneView& view_;
  ms::ResultsFolder results_;
  struct Geometry;
  std::unique_ptr<Geometry> geometry_;
  SceneLayers layers_;
  // The shape: a morph, or a surface of its own.
  std::unique_ptr<viz::MorphView> morph_;
  bool tps_ = false;
  double t_ = 0.0;
  std::optional<viz::SceneView::SurfaceId> surface_;
  SceneSurfaceKind kind_ = SceneSurfaceKind::Remesh;
  std::vector<Vec3> sphere_;  // the shape's sphere image (grid and texture coordinates)
  // Overlays.
  std::unique_ptr<viz::SphericalGridView> grid_;
  std::unique_ptr<viz::LodWireframeView> lod_;
  std::unique_ptr<viz::TextureView> texture_;
  std::unique_ptr<viz::CameraFixedGridView> cameraGrid_;
  std::vector<Vec3> tangential_;  // posed, per vertex (morph only)
  std::vector<viz::SceneView::LayerId> overlayLayers_;
  std::optional<viz::SceneView::LayerId> arrows_;
  std::optional<viz::SceneView::SurfaceId> textured_;
};

}  // namespace ms::gui
