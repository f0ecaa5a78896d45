#pragma once
// The line overlays of a results surface, built by viz/views (the same objects as `render`): the
// spherical coordinate grid carried by the consistent parameterization, and the wireframe of a
// coarser icosphere level (LOD). Both follow the surface through a morph (update in place).
#include <memory>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "viz/render/scene_view.h"

namespace ms::viz {
class SphericalGridView;
class LodWireframeView;
}  // namespace ms::viz

namespace ms::gui {

struct OverlayOptions {
  bool grid = false;
  double gridSpacingDegrees = 15.0;
  bool lod = false;
  int lodLevel = 3;
};

class ResultsOverlays {
public:
  ResultsOverlays();
  ~ResultsOverlays();
  // (Re)builds the overlays on `surface` (icosphere connectivity of `samplingLevel`) as asked.
  void show(viz::SceneView& view, const TriangleMesh& surface, int samplingLevel, const OverlayOptions& options);
  // The surface moved (same connectivity): the lines follow in place.
  void update(viz::SceneView& view, const std::vector<Vec3>& positions);
  void clear(viz::SceneView& view);

private:
  std::unique_ptr<viz::SphericalGridView> grid_;
  std::unique_ptr<viz::LodWireframeView> lod_;
  std::vector<viz::SceneView::LayerId> layers_;
};

}  // namespace ms::gui
