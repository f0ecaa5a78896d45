#include "app/gui/results/results_overlays.h"

#include "core/mesh/icosphere.h"
#include "viz/views/surface_views.h"
#include "viz/views/view_pose.h"

namespace ms::gui {

ResultsOverlays::ResultsOverlays() = default;
ResultsOverlays::~ResultsOverlays() = default;

void ResultsOverlays::clear(viz::SceneView& view) {
  for (viz::SceneView::LayerId layer : layers_) view.removeLayer(layer);
  layers_.clear();
  grid_.reset();
  lod_.reset();
}

void ResultsOverlays::show(viz::SceneView& view, const TriangleMesh& surface, int samplingLevel,
                           const OverlayOptions& options) {
  clear(view);
  if (options.grid) {
    // The remesh's sphere image is the icosphere itself; the grid frame turns it into the surface's
    // own orientation (view_pose.h), with the shown surface left where it is (identity pose).
    const std::vector<Vec3> sphere = makeIcosphere(samplingLevel).vertices;
    const Eigen::Matrix3d frame = viz::gridFrame(viz::Pose{}, viz::sphereToSurfaceRotation(sphere, surface.vertices));
    viz::GridViewOptions gridOptions;
    gridOptions.spacingDegrees = options.gridSpacingDegrees;
    grid_ = std::make_unique<viz::SphericalGridView>(surface, sphere, frame, gridOptions);
    layers_.push_back(grid_->apply(view));
  }
  if (options.lod && options.lodLevel < samplingLevel) {
    viz::LodWireframeOptions lodOptions;
    lodOptions.level = options.lodLevel;
    lod_ = std::make_unique<viz::LodWireframeView>(surface, lodOptions);
    layers_.push_back(lod_->apply(view));
  }
}

void ResultsOverlays::update(viz::SceneView& view, const std::vector<Vec3>& positions) {
  if (grid_) grid_->update(view, positions);
  if (lod_) lod_->update(view, positions);
}

}  // namespace ms::gui
