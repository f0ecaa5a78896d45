#include "app/gui/results/results_scene.h"

#include <cmath>
#include <limits>

#include "core/common/errors.h"
#include "viz/views/figure.h"
#include "viz/views/surface_views.h"
#include "viz/views/view_pose.h"

namespace ms::gui {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Generated once: the graticule is 2048 × 1024 texels.
const viz::TextureImage& graticule() {
  static const viz::TextureImage image = viz::graticuleTexture();
  return image;
}
const viz::TextureImage& checkerboard() {
  static const viz::TextureImage image = viz::checkerboardTexture();
  return image;
}

}  // namespace

struct ResultsScene::Geometry {
  viz::FolderGeometry folder;
};

ResultsScene::ResultsScene(viz::SceneView& view, const ms::ResultsFolder& results)
    : view_(view), results_(results), geometry_(std::make_unique<Geometry>(Geometry{viz::folderGeometry(results)})) {}

// The view's layers are left to the view's owner (clear() or the view's own end).
ResultsScene::~ResultsScene() = default;

std::optional<viz::SceneView::SurfaceId> ResultsScene::surface() const { return morph_ ? morph_->surface() : surface_; }

const std::vector<Vec3>& ResultsScene::positions() const {
  static const std::vector<Vec3> none;
  const auto s = surface();
  return s ? view_.surfaceMesh(*s).vertices : none;
}

std::vector<Vec3> ResultsScene::posed(const std::vector<Vec3>& positions, SceneSurfaceKind kind) const {
  if (kind == SceneSurfaceKind::Remesh) return geometry_->folder.pose.apply(positions);
  std::vector<Vec3> out;
  out.reserve(positions.size());
  for (const Vec3& p : positions) out.push_back(geometry_->folder.sphereToWorld * p);
  return out;
}

void ResultsScene::clear() {
  clearOverlays();
  morph_.reset();
  surface_.reset();
  view_.clear();  // surfaces, lines, arrows and landmarks
}

void ResultsScene::fitCamera(int width, int height, int reservedRight) {
  const std::vector<Vec3>& shown = positions();
  if (shown.empty() || width < 1 || height < 1) return;
  // The figures' default direction (left lateral), framed for this view's shape rather than the
  // bounding sphere: a braincase is long and flat, and a narrow view (the TPS view beside) must
  // still show it whole.
  const viz::CameraDirection direction = viz::cameraDirection(viz::CameraPreset::Left);
  const Vec3 back = direction.direction.normalized();
  const Vec3 up = (direction.up - direction.up.dot(back) * back).normalized();
  const Vec3 right = up.cross(back);  // the screen's x
  Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (const Vec3& v : shown) {
    const Vec3 q(v.dot(right), v.dot(up), v.dot(back));
    low = low.cwiseMin(q);
    high = high.cwiseMax(q);
  }
  const Vec3 mid = (low + high) / 2.0, half = (high - low) / 2.0;
  viz::CameraPose pose = view_.camera();
  const double tanHalf = std::tan(pose.viewAngleDegrees * kPi / 360.0);
  const double usable = std::max(0.4 * width, static_cast<double>(width - reservedRight));
  // 25 % room: the landmark labels stand beside their points, the near side looks larger.
  const double margin = 1.25;
  const double distance = margin * std::max(half.y(), half.x() * height / usable) / tanHalf + half.z();
  // The shape's centre in the middle of the usable part (the reserve on the right stays free), by
  // the window centre, so that turning the camera still turns the shape about its own centre.
  pose.focalPoint = mid.x() * right + mid.y() * up + mid.z() * back;
  pose.position = pose.focalPoint + back * distance;
  pose.viewUp = up;
  pose.windowCentre = Vec2((width - usable) / width, 0.0);
  view_.setCamera(pose);
}

void ResultsScene::showMorph(bool tps, double t, const SceneLayers& layers, bool fitCamera) {
  clear();
  viz::FigureSpec spec;
  spec.view = tps ? viz::ViewKind::Tps : viz::ViewKind::Morph;
  spec.t = t;
  spec.gridSpacingDegrees = layers.gridSpacingDegrees;
  spec.gridFamilies = layers.gridFamilies;
  const viz::CameraPose keep = view_.camera();
  morph_ = std::make_unique<viz::MorphView>(results_, spec);
  morph_->apply(view_);  // surface, grid, landmarks and the figure camera (refined by fitCamera)
  if (!fitCamera) view_.setCamera(keep);
  tps_ = tps;
  t_ = t;
  kind_ = SceneSurfaceKind::Remesh;
  sphere_ = geometry_->folder.sphere.vertices;
  layers_ = layers;
  buildOverlays();
}

void ResultsScene::showSurface(const TriangleMesh& surface, SceneSurfaceKind kind,
                               const std::vector<LabelledPoint>& landmarks, const SceneLayers& layers, bool fitCamera) {
  const viz::CameraPose keep = view_.camera();
  clear();
  kind_ = kind;
  sphere_ = kind == SceneSurfaceKind::Sphere ? surface.vertices : geometry_->folder.sphere.vertices;
  if (sphere_.size() != surface.vertices.size()) {
    throw InvalidInputError("The shape has " + std::to_string(surface.vertices.size()) + " vertices, the level-" +
                            std::to_string(results_.samplingLevel) + " icosphere of the results " +
                            std::to_string(sphere_.size()) + ".");
  }
  TriangleMesh shown = surface;
  shown.vertices = posed(surface.vertices, kind);
  surface_ = view_.addSurface(shown);
  // Lifted off the surface as the figures lift the means' landmarks (viz/views/figure.cpp): a point
  // on the silhouette would otherwise be found behind the surface and lose its label.
  const double lift = 0.006 * boundingBox(shown).diagonal();
  std::vector<LabelledPoint> points = landmarks;
  for (LabelledPoint& p : points) {
    p.position = posed({p.position}, kind).front();
    const double r = p.position.norm();
    if (r > 0.0) p.position *= 1.0 + lift / r;
  }
  viz::showLandmarks(view_, points);
  layers_ = layers;
  buildOverlays();
  if (!fitCamera) view_.setCamera(keep);
}

void ResultsScene::setT(double t) {
  if (!morph_) return;
  t_ = t;
  morph_->setT(view_, t);
  updateOverlays();
}

void ResultsScene::setPositions(const std::vector<Vec3>& positions) {
  if (!surface_) return;
  view_.setSurfacePositions(*surface_, posed(positions, kind_));
  updateOverlays();
}

void ResultsScene::setLayers(const SceneLayers& layers) {
  const bool newGrid = layers.gridSpacingDegrees != layers_.gridSpacingDegrees || layers.gridFamilies != layers_.gridFamilies;
  if (morph_ && newGrid) {
    showMorph(tps_, t_, layers, /*fitCamera=*/false);  // the morph's grid is the MorphView's own
    return;
  }
  layers_ = layers;
  buildOverlays();
}

void ResultsScene::cameraMoved() {
  if (cameraGrid_) cameraGrid_->update(view_);
}

void ResultsScene::clearOverlays() {
  for (viz::SceneView::LayerId layer : overlayLayers_) view_.removeLayer(layer);
  overlayLayers_.clear();
  if (arrows_) view_.removeLayer(*arrows_);
  arrows_.reset();
  if (textured_) view_.removeSurface(*textured_);
  textured_.reset();
  grid_.reset();
  lod_.reset();
  texture_.reset();
  cameraGrid_.reset();
  if (const auto s = surface()) view_.setVisible(*s, true);
}

void ResultsScene::buildOverlays() {
  clearOverlays();
  const auto s = surface();
  if (!s) return;
  viz::SurfaceStyle style;
  style.showEdges = layers_.edges;
  view_.setStyle(*s, style);
  const TriangleMesh mesh = view_.surfaceMesh(*s);  // a copy: the view's storage changes below
  const viz::FolderGeometry& g = geometry_->folder;
  if (morph_) {
    if (const auto grid = morph_->gridLayer()) view_.setLayerVisible(*grid, layers_.grid);
  } else if (layers_.grid) {
    viz::GridViewOptions options;
    options.spacingDegrees = layers_.gridSpacingDegrees;
    options.families = layers_.gridFamilies;
    grid_ = std::make_unique<viz::SphericalGridView>(mesh, sphere_, g.gridFrame, options);
    overlayLayers_.push_back(grid_->apply(view_));
  }
  // The LOD wireframe walks the remesh's own edges: icosphere connectivity only.
  if (layers_.lod && kind_ == SceneSurfaceKind::Remesh && layers_.lodLevel < results_.samplingLevel) {
    viz::LodWireframeOptions options;
    options.level = layers_.lodLevel;
    lod_ = std::make_unique<viz::LodWireframeView>(mesh, options);
    overlayLayers_.push_back(lod_->apply(view_));
  }
  if (layers_.texture == SurfaceTexture::Checkerboard || layers_.texture == SurfaceTexture::Graticule) {
    texture_ = std::make_unique<viz::TextureView>(
        mesh, sphere_, g.gridFrame, layers_.texture == SurfaceTexture::Checkerboard ? checkerboard() : graticule(), style);
    textured_ = texture_->apply(view_);
  } else if (layers_.texture == SurfaceTexture::CameraFixedGrid) {
    cameraGrid_ = std::make_unique<viz::CameraFixedGridView>(mesh, sphere_, g.sphereToWorld, graticule(), style);
    textured_ = cameraGrid_->apply(view_);
    cameraGrid_->update(view_);
  }
  if (textured_) view_.setVisible(*s, false);  // the textured copy (seams split) stands in for it
  if (layers_.arrows && morph_) showArrows();
}

void ResultsScene::showArrows() {
  if (arrows_) view_.removeLayer(*arrows_);
  arrows_.reset();
  const auto s = surface();
  if (!s) return;
  if (tangential_.empty()) {
    tangential_ = geometry_->folder.pose.applyToVectors(readComparison(results_).tangentialDisplacement);
  }
  viz::TangentialArrowOptions options;
  options.sampleLevel = layers_.arrowSampleLevel;
  options.longestRelative = layers_.arrowLongestRelative;
  arrows_ = viz::TangentialArrowsView(view_.surfaceMesh(*s), tangential_, options).apply(view_);
}

void ResultsScene::updateOverlays() {
  const auto s = surface();
  if (!s) return;
  const std::vector<Vec3>& now = view_.surfaceMesh(*s).vertices;
  if (grid_) grid_->update(view_, now);
  if (lod_) lod_->update(view_, now);
  if (texture_) texture_->update(view_, now);
  if (cameraGrid_) cameraGrid_->updatePositions(view_, now);
  if (arrows_) showArrows();  // the arrows sit on the moving surface (rebuilt: a few hundred glyphs)
}

}  // namespace ms::gui
