#pragma once
// Internal to viz/render: the scene as persistent layers (VTK data objects that are updated in
// place), and the props of one renderer built from them. Each render window (the attached one, the
// offscreen one) has its own RendererProps: actors and mappers are per OpenGL context, the data
// objects are shared, so an in-place update costs one upload per window and never a rebuilt prop.
#include <vtkActor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/triangle_bvh.h"
#include "core/mesh/vertex_clustering.h"
#include "viz/render/line_ribbons.h"
#include "viz/render/scene_view.h"

class vtkDoubleArray;
class vtkFloatArray;
class vtkImageData;
class vtkLookupTable;
class vtkPolyData;
class vtkProp;
class vtkTextActor;
class vtkTextMapper;

namespace ms::viz::detail {

// Version counters: a RendererProps rebuilds a layer's props only when its version changed
// (structure or style); data written in place only marks the VTK objects modified.
// A morph drawn by the vertex shader (SceneView::setSurfaceMorph, setLineMorph): the VTK points
// wrap `start`, an extra attribute array wraps `end` (and `endNormals` for surfaces).
struct GpuMorph {
  std::vector<Vec3> start;
  std::vector<Vec3> end;
  std::vector<Vec3> endNormals;
  double t = 0.0;
  // Label occlusion during a morph is tested against both endpoints (trees built once each): a
  // label is hidden when the surface hides its landmark at both ends, so a frame never rebuilds a
  // tree; pick() stays exact (the layer's own tree at the current t).
  mutable std::unique_ptr<TriangleBvh> startBvh;
  mutable std::unique_ptr<TriangleBvh> endBvh;
};

// Drawn instead of a large surface while the camera moves or a morph animates
// (SceneView::setInteracting, setAnimating). Two kinds:
// - a coarser subdivision level of the surface's own triangles (an icosphere remesh: level 7 drawn
//   as level 6): polyData shares the surface's points and point data (positions, normals, scalars,
//   texture coordinates, a GPU morph's ends), so it follows every change of them and is drawn with
//   the surface's own shaders; nothing to build but the coarse triangles;
// - otherwise the surface vertex-clustered (core/mesh/vertex_clustering.h), with its normals and
//   scalars averaged per cluster, built on the first such frame and dropped with the positions.
struct SurfaceStandIn {
  bool sharesSurfaceArrays = false;  // the subdivision kind
  ClusteredMesh clustered;           // the clustered kind
  std::vector<Vec3> normals;         // the clustered kind: wrapped by the normals array
  vtkSmartPointer<vtkPolyData> polyData;
  vtkMTimeType scalarsTime = 0;    // the clustered kind: of the surface's scalars it last averaged
  vtkMTimeType pointDataTime = 0;  // the subdivision kind: of the surface's point data it last shared
  int clusterTarget = 0;           // the triangle count it was made for
};

// Which surfaces get a stand-in while the camera moves, and its size (SceneView::setInteractionStandIns):
// a subdivision surface from half of minimumTriangles on (its stand-in costs no build), any other
// from minimumTriangles.
struct StandInOptions {
  int minimumTriangles = 400000;
  int triangles = 120000;
};

struct SurfaceLayer {
  TriangleMesh mesh;          // the VTK points array wraps mesh.vertices' storage (no second copy),
                              // or morph->start during a GPU morph (mesh.vertices: the CPU positions at t)
  std::vector<Vec3> normals;  // wrapped by the normals array
  vtkSmartPointer<vtkPolyData> polyData;
  vtkSmartPointer<vtkLookupTable> lookup;  // shared by every mapper and the scalar bar; its range is the colour range
  SurfaceStyle style;
  std::optional<ScalarColoring> coloring;  // values live in the VTK array only
  vtkSmartPointer<vtkImageData> texture;   // null: no texture
  vtkSmartPointer<vtkFloatArray> textureCoordinates;
  bool visible = true;
  unsigned version = 1;
  // The picking tree, built on first use, and the bounding box, computed on first use or by a morph
  // frame's interpolation; both dropped when positions change (positionsChanged).
  mutable std::unique_ptr<TriangleBvh> bvh;
  mutable std::optional<BoundingBox> box;
  std::unique_ptr<GpuMorph> morph;
  std::optional<Eigen::Matrix3d> sphericalFrame;  // set: the texture is looked up per fragment (gpu_shaders.h)
  // +1: closed and consistently oriented outwards (back faces are culled when opaque), -1: the
  // same inwards (front faces culled), 0: anything else (nothing culled). Culling halves what Mesa's
  // llvmpipe rasterizes for a closed surface and changes no pixel.
  int closedOrientation = 0;
  // The trees the label occlusion test uses: the layer's own, or during a GPU morph the two
  // endpoints'.
  std::vector<const TriangleBvh*> occluderTrees() const;
  const TriangleBvh& pickTree() const;
  const BoundingBox& bounds() const;
  // The stand-in drawn while the camera moves, brought up to date; null for a surface below the
  // thresholds of `options`, or a clustered one for a surface with a morph or a texture (those are
  // drawn whole unless their triangles are a subdivision).
  const SurfaceStandIn* standIn(const StandInOptions& options) const;
  mutable std::unique_ptr<SurfaceStandIn> standInCache;           // the clustered kind
  mutable std::unique_ptr<SurfaceStandIn> subdivisionStandInCache;  // kept through position changes
  mutable bool notSubdivision = false;                             // found once: the triangles are no subdivision
  void positionsChanged() {
    bvh.reset();
    box.reset();
    standInCache.reset();
  }
};

struct LineLayer {
  std::vector<Vec3> points;  // wrapped by the VTK points array (morph->start during a GPU morph)
  std::unique_ptr<GpuMorph> morph;
  vtkSmartPointer<vtkPolyData> polyData;  // the polylines, drawn as VTK's tubes
  LineRibbons ribbons;                    // the same lines drawn flat (line_ribbons.h)
  LineStyle style;
  bool visible = true;
  unsigned version = 1;
};

struct ArrowLayer {
  vtkSmartPointer<vtkPolyData> polyData;  // points: origins; point data "vectors"
  ArrowStyle style;
  bool visible = true;
  unsigned version = 1;
};

struct SceneContent {
  std::map<int, SurfaceLayer> surfaces;  // ordered by id: deterministic drawing order
  std::map<int, LineLayer> lines;
  std::map<int, ArrowLayer> arrows;
  std::vector<Landmark> landmarks;
  LandmarkStyle landmarkStyle;
  unsigned landmarkVersion = 1;           // labels, states, style: the landmark props rebuilt
  unsigned landmarkPositionsVersion = 1;  // positions only: the props moved (a morph frame, a drag)
  unsigned scalarBarVersion = 1;  // which surface has a bar, its title
  std::string message;            // a line in the middle of the view (SceneView::setMessage)
  unsigned messageVersion = 1;
  StandInOptions standIns;
  Rgb background{0.32, 0.34, 0.43};
  std::optional<Rgb> backgroundTop;
};

// Builds the persistent data of a surface in place (the layer must not move afterwards: the VTK
// arrays wrap its vectors). Throws InvalidInputError when a triangle index is out of range.
void initializeSurface(SurfaceLayer& layer, TriangleMesh mesh);
// New positions (same count): points and normals rewritten, the picking tree dropped; ends a GPU morph.
void updateSurfacePositions(SurfaceLayer& layer, const std::vector<Vec3>& positions);
// GPU morphs: start (the current positions) to end; the CPU positions follow t.
void startSurfaceMorph(SurfaceLayer& layer, const std::vector<Vec3>& end);
void setSurfaceMorphParameter(SurfaceLayer& layer, double t);
void startLineMorph(LineLayer& layer, const std::vector<Vec3>& end);
void setLineMorphParameter(LineLayer& layer, double t);
void endLineMorph(LineLayer& layer);

void initializeLines(LineLayer& layer, const LineSet& lines);
void updateArrows(ArrowLayer& layer, const std::vector<Vec3>& origins, const std::vector<Vec3>& vectors);

// 256 colours sampled from colorMapAt, spanning [minimum, maximum].
vtkSmartPointer<vtkLookupTable> lookupTable(ColorMap map, double minimum, double maximum);

// Bounds of the visible surfaces, lines, arrows and the landmarks; nullopt when the scene is empty.
std::optional<BoundingBox> sceneBounds(const SceneContent& content);

// Whether the scene shows a scalar bar (a visible surface coloured by a field that asks for one).
bool showsScalarBar(const SceneContent& content);
// The left edge, in pixels from the image's left, of the scalar bar's box (tick labels and bar) in
// an image of this size: the bar and its fonts are sized from the height, its right end from the width.
double scalarBarLeftPixels(int width, int height);
// The pixels on the right the scalar bar's box and its gap to the scene take (0 without a bar).
double scalarBarReservedPixels(const SceneContent& content, int width, int height);
// The fraction of the width on the right that a fit keeps free of the scene (0 when the scene,
// centred, already clears the scalar bar; never more than half the width).
double scalarBarReservation(const SceneContent& content, int width, int height);

// Text drawn over `content`'s background: dark on light backgrounds, light on dark ones.
Rgb textColorFor(const SceneContent& content);

// The text of a landmark's label prop (a 2D actor drawing a text mapper); nullptr for other props.
vtkTextMapper* landmarkLabel(vtkProp* prop);

// The props of one renderer. sync() adds, removes and rebuilds only what changed; adaptToImage()
// sets the sizes that follow the image (fonts, line widths) before a render at that size.
class RendererProps {
public:
  explicit RendererProps(vtkRenderer& renderer);
  ~RendererProps();
  RendererProps(const RendererProps&) = delete;
  RendererProps& operator=(const RendererProps&) = delete;

  // Adds, removes and rebuilds what changed; pushes the shader parameters (morph t, texture frame).
  void sync(const SceneContent& content);
  void adaptToImage(const SceneContent& content, int width, int height);
  // Places the 2D overlays (scalar bar, its title) of a fullWidth x fullHeight image for the tile
  // whose lower-left pixel is (x0, y0) (the whole image: 0, 0, fullWidth, fullHeight).
  // Puts each landmark's label beside its anchor (pixels of the full image, origin bottom-left;
  // nullopt: hidden, e.g. the landmark is behind a surface), for the tile at (x0, y0).
  // A label goes above right of its anchor, or above left / below where that would cross the edge of
  // the fullWidth x fullHeight image or cover a label placed before, so no label is clipped.
  void placeLabels(const SceneContent& content, const std::vector<std::optional<Vec2>>& anchors, int fullWidth,
                   int fullHeight, int x0, int y0);
  // Shows or hides every text (landmark labels, scalar bar title and tick labels).
  void setTextVisible(bool visible);
  void placeOverlays(int fullWidth, int fullHeight, int x0, int y0, int tileWidth, int tileHeight);
  // Draws each large surface as its stand-in (moving: true) or whole (false); returns the
  // triangles of the visible surfaces as they will be drawn.
  std::size_t drawStandIns(const SceneContent& content, bool moving);

private:
  struct Built {
    unsigned version = 0;
    std::vector<vtkSmartPointer<vtkProp>> props;
  };
  void replace(Built& built, std::vector<vtkSmartPointer<vtkProp>> props, unsigned version);
  void removeAll(Built& built);
  template <typename Layers, typename Make>
  void syncLayers(std::map<int, Built>& built, const Layers& layers, Make make);

  vtkRenderer& renderer_;
  std::map<int, Built> surfaces_;
  struct StandInActor {
    vtkSmartPointer<vtkActor> actor;
    // Held, so that a rebuilt surface or stand-in is never mistaken for these at the same address.
    vtkSmartPointer<vtkActor> surfaceActor;  // the whole surface's actor whose property it copies
    vtkSmartPointer<vtkPolyData> polyData;   // the stand-in it draws
  };
  std::map<int, StandInActor> standIns_;
  std::map<int, Built> lines_;
  std::map<int, Built> arrows_;
  Built landmarks_;
  unsigned landmarkPositionsKey_ = 0;  // content.landmarkPositionsVersion they were placed for
  void placeLandmarks(const SceneContent& content);
  Built scalarBar_;
  Built message_;
  unsigned scalarBarKey_ = 0;  // content.scalarBarVersion it was built for
  bool lightsAdded_ = false;
  int labelOffset_ = 8;
  std::vector<std::pair<vtkActor*, double>> ribbonWidths_;  // line ribbons' widths in pixels (adaptToImage)
  std::vector<bool> labelShown_;  // per label actor, from the last placeLabels
  std::optional<std::pair<Vec2, Vec2>> barBox_;  // the scalar bar's box in the full image (placeOverlays)
  // Measuring the scalar bar's title costs milliseconds and is needed every frame, so extents are
  // kept by what decides them (text, font, size, DPI).
  std::pair<double, double> textExtent(vtkTextActor& text);
  std::map<std::string, std::pair<double, double>> textExtents_;
  // A landmark label's extent in pixels at its current font (its mapper's text, background included).
  std::pair<double, double> labelExtent(vtkTextMapper& text) const;
  std::size_t labelCount(vtkProp* label) const;  // of the scalar bar's labels at the current image size
};

}  // namespace ms::viz::detail
